// Writing results: to stdout, or to a file that appears whole or not at all.
#pragma once

#include <string>

namespace eom::cli {

/// Writes `text` to `path` ("" or "-" means stdout). A file is written to a
/// temporary beside it and renamed, so a failure leaves no partial file.
void write_output(const std::string& path, const std::string& text);

}  // namespace eom::cli
