// Fuzzes the compiled-system reader (.eomc): whatever it accepts must run.
#include "compiled_case.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    eom::fuzz::run_compiled_case(std::string(reinterpret_cast<const char*>(data), size));
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
