// Fuzzes the URDF reader and the model builder, then the floating base,
// lumping and the dynamics on whatever model comes out.
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/io/urdf.hpp"
#include "fuzz_target.hpp"

namespace {

void evaluate(const eom::Model& model) {
  const eom::Model lumped = eom::lump_fixed_links(model);
  eom::Data d(lumped);
  const Eigen::VectorXd q = eom::neutral_configuration(lumped);
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(lumped.nv);
  eom::compute_mass_matrix(lumped, d, q);
  eom::compute_inverse_dynamics(lumped, d, q, v, v);
  try {
    eom::compute_forward_dynamics_tau(lumped, d, q, v, v);  // a massless subtree has no forward dynamics
  } catch (const eom::ArgumentError&) {
  }
  eom::integrate(lumped, q, v, 0.1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<std::string> warnings;
    eom::ModelSpec spec = eom::read_model_urdf_string(text, "fuzz.urdf", &warnings);
    evaluate(eom::build_model(spec, {}, &warnings));
    eom::add_floating_base(spec);
    evaluate(eom::build_model(spec, {}, &warnings));
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
