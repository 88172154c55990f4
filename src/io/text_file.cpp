#include "eom/io/text_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "eom/core/error.hpp"

namespace eom {
namespace {

// Length of the UTF-8 sequence starting at text[i], or 0 if it is invalid
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) n = 3;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

}  // namespace

bool has_extension(std::string_view path, std::string_view extension) {
  return path.size() >= extension.size() && path.substr(path.size() - extension.size()) == extension;
}

bool is_valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

void check_text(std::string_view text, const std::string& file) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '\n') ++line;
    if (text[i] == '\0') throw InputError({file, line}, "contains a NUL byte: this is not a text file");
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[i]));
      throw InputError({file, line}, std::string("invalid UTF-8 (byte ") + hex + "); save the file as UTF-8");
    }
    i += n;
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw InputError({path, 0}, "cannot open the " + what + ": " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) throw InputError({path, 0}, "is a directory, not a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0}, "cannot open the " + what);
  // read at most one byte past the limit: a device like /dev/zero never ends
  std::string text;
  char buffer[1 << 16];
  while (in && text.size() <= kMaxInputFileBytes) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError({path, 0}, "cannot read the " + what);
  if (text.size() > kMaxInputFileBytes) {
    throw InputError({path, 0}, "the " + what + " is too large (more than " +
                                    std::to_string(kMaxInputFileBytes >> 20) + " MiB)");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError({path, 0}, "the " + what + " is empty");
  check_text(text, path);
  return text;
}

}  // namespace eom
