// Errors in user input (model files, command-line values), located where the
// user can find them.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace eom {

/// Where in the user's input something is: a file and a 1-based line, or a
/// command-line option (file = "--q", line = 0).
struct SourceLocation {
  std::string file;
  int line = 0;

  /// "file:line" or "file" when there is no line.
  std::string str() const;
};

/// Bad input. what() is one line, "file:line: message", ready for stderr.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// The candidate nearest to `word` by edit distance, or "" if none is close
/// enough to be a plausible typo.
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for the nearest candidate, or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace eom
