// Reading the user's text files safely: whole files of bounded size, checked
// to be text (UTF-8, no NUL bytes) before any parser sees them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace eom {

/// The largest input file eom reads: 64 MiB. The biggest published robot
/// descriptions are a few MiB; anything larger (or a device such as
/// /dev/zero) is refused before it can exhaust memory.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// Reads the file at `path` (`what` names it in messages: "model file").
/// Throws InputError "path: ..." when it is missing, a directory, unreadable,
/// larger than kMaxInputFileBytes, or not text (see check_text).
std::string read_text_file(const std::string& path, const std::string& what = "model file");

/// Throws InputError "file:line: ..." at the first byte that is not valid
/// UTF-8 or is a NUL byte.
void check_text(std::string_view text, const std::string& file);

/// Whether `path` ends with `extension` (".urdf").
bool has_extension(std::string_view path, std::string_view extension);

/// Whether `text` is valid UTF-8 (for names that reach JSON output).
bool is_valid_utf8(std::string_view text);

}  // namespace eom
