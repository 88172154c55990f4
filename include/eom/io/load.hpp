// Loading a robot for numeric use in one call: the options a controller
// needs (floating base, fixed-link lumping, strictness) and the warnings.
#pragma once

#include <string>
#include <vector>

#include "eom/io/model_description.hpp"
#include "eom/model/model.hpp"

namespace eom {

struct LoadOptions {
  /// A free-flyer joint replaces the root link's weld to the world
  /// (q: x y z qx qy qz qw first; v: linear and angular velocity, base frame).
  bool floating_base = false;
  /// Merge links welded by fixed joints into their moving parent (same
  /// dynamics, fewer links, faster); every original link stays a named frame.
  bool lump_fixed_links = true;
  /// Refuse degenerate inertias (URDF placeholders) instead of warning.
  bool strict = false;
  /// Model-file parameters to change (YAML model files only).
  ParameterValues parameters;
};

/// Reads and builds a URDF robot; part of the numeric library (eom::dynamics).
/// Reader and builder warnings are appended to `warnings`, one line each.
/// Throws InputError ("file:line: ...") on bad input.
Model load_urdf(const std::string& path, const LoadOptions& options = {}, std::vector<std::string>* warnings = nullptr);

/// The same for a description read elsewhere.
Model load_description(ModelDescription description, const LoadOptions& options = {},
                       std::vector<std::string>* warnings = nullptr);

}  // namespace eom
