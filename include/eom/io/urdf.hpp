// URDF robot descriptions (urdfdom), read into the same ModelSpec as YAML
// model files, so every command takes them.
#pragma once

#include <string>
#include <vector>

#include "eom/io/model_spec.hpp"

namespace eom {

/// Reads a URDF file. Revolute and continuous joints become revolute,
/// prismatic stay prismatic, fixed stay fixed links (kept as frames). Each
/// movable joint's coordinate is named after the joint and is actuated.
/// Links without <inertial> (or with zero mass) are massless, as the URDF
/// specification says. A root link named "world" stands for the world.
/// Inertial origins (xyz and rpy) are applied: the tensor is rotated into
/// the link frame. Mimic tags are ignored with a warning (the joint stays an
/// independent coordinate). Floating and planar joints are refused.
/// Warnings are appended to `warnings`, one line each. Throws InputError
/// ("file:line: ...") for malformed XML, missing links, cycles, bad numbers.
ModelSpec read_model_urdf(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// The same, from text in memory; `file` names it in messages.
ModelSpec read_model_urdf_string(const std::string& text, const std::string& file,
                                 std::vector<std::string>* warnings = nullptr);

}  // namespace eom
