// Fuzzes the YAML model reader and the model builder.
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/files/yaml.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const eom::Model model = eom::build_model(eom::read_model_yaml_string(text, "fuzz.yaml"));
    eom::Data d(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq, 0.3), qd = Eigen::VectorXd::Constant(model.nv, 0.2);
    eom::compute_mass_matrix(model, d, q);
    if (model.ncontact > 0) {
      eom::ContactSet all;
      for (int c = 0; c < model.ncontact; ++c) all.insert(c);
      try {
        eom::compute_reset(model, d, q, qd, all);
      } catch (const eom::ArgumentError&) {  // a singular D or redundant contacts: said so, not a crash
      }
    }
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
