// Writing results: every command's outputs appear whole, and all of them or
// none. Commands stage what they write; main commits it once the command has
// succeeded, so a failure after one output leaves no file behind.
#pragma once

#include <string>

namespace eom::cli {

/// Stages `text` for `path` ("" or "-" means stdout).
void write_output(const std::string& path, const std::string& text);

/// Writes every staged output: each file to a temporary beside it, then all
/// renamed into place, then stdout. If any file cannot be written, none is
/// left (temporaries removed) and InputError names it.
void commit_outputs();

/// A message for stderr once the outputs are committed ("plot written to ...").
void report_after_commit(const std::string& message);

}  // namespace eom::cli
