#include "eom/core/check.hpp"

namespace eom::detail {

void throw_size_error(const char* function, const char* argument, Eigen::Index size, const char* model_size_name,
                      int model_size) {
  throw ArgumentError(std::string(function) + ": " + argument + " has " + std::to_string(size) + " entries, model." +
                      model_size_name + " is " + std::to_string(model_size));
}

}  // namespace eom::detail
