// Fuzzes the URDF reader and the model builder.
#include "eom/eom.hpp"
#include "eom/io/urdf.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<std::string> warnings;
    const eom::Model model = eom::build_model(eom::read_model_urdf_string(text, "fuzz.urdf", &warnings), {}, &warnings);
    eom::Data d(model);
    eom::compute_mass_matrix(model, d, Eigen::VectorXd::Zero(model.nq));
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
