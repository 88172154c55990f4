// Argument checks at the API boundary: they name the function, the argument
// and both sizes, so a caller sees what is wrong without a debugger.
#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace eom {

/// Thrown when an argument does not fit the model (wrong size, bad index).
struct ArgumentError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

namespace detail {

[[noreturn]] void throw_size_error(const char* function, const char* argument, Eigen::Index size,
                                   const char* model_size_name, int model_size);

// the comparison inline, the message out of line: every algorithm checks on
// every call, and the message's strings kept the check from inlining (a
// noreturn call is cold to the compiler)
inline void check_size(const char* function, const char* argument, Eigen::Index size,
                       const char* model_size_name, int model_size) {
  if (size != model_size) throw_size_error(function, argument, size, model_size_name, model_size);
}

inline void check_link(const char* function, int link, int nlink) {
  if (link < 0 || link >= nlink) {
    throw ArgumentError(std::string(function) + ": link index " + std::to_string(link) +
                        " is out of range, model.nlink is " + std::to_string(nlink));
  }
}

}  // namespace detail
}  // namespace eom
