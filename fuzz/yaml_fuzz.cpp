// Fuzzes the YAML model reader and the model builder.
#include "eom/eom.hpp"
#include "eom/io/build_model.hpp"
#include "eom/io/yaml.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const eom::Model model = eom::build_model(eom::read_model_yaml_string(text, "fuzz.yaml"));
    eom::Data d(model);
    eom::compute_mass_matrix(model, d, Eigen::VectorXd::Zero(model.nq));
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
