// Model files by their extension (.yaml, .yml, .urdf): read into a spec for
// the closed forms, or built into a numeric model.
#pragma once

#include <string>
#include <vector>

#include "eom/io/load.hpp"
#include "eom/symbolic/build_model.hpp"

namespace eom {

/// Reads and builds a model file (.yaml, .yml or .urdf) for numeric use:
/// floating base, lumping of fixed links (on by default; every link stays a
/// frame), strictness and parameter values as `options` say; warnings are
/// appended to `warnings`.
Model load_model(const std::string& path, const LoadOptions& options = {}, std::vector<std::string>* warnings = nullptr);

/// The model exactly as the file has it (no lumping), with parameter values.
Model load_model(const std::string& path, const ParameterValues& overrides);

/// Reads a model file into its spec (by extension: .yaml, .yml or .urdf);
/// reader warnings (URDF) go to `warnings`.
ModelSpec read_model_spec(const std::string& path, std::vector<std::string>* warnings = nullptr,
                          const ExactOptions& exact = {});

}  // namespace eom
