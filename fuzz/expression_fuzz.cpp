// Fuzzes the expression parser and evaluator (model-file values, --q values).
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const GiNaC::symbol x("x");
    const GiNaC::ex e = eom::parse_expression(text, {{"x", x}});
    eom::expression_value_at(e, x == 2);  // exact substitution, as derive does
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
