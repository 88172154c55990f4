// URDF robot descriptions (urdfdom), read into numbers: part of the numeric
// library, no computer algebra needed.
#pragma once

#include <string>
#include <vector>

#include "eom/io/model_description.hpp"

namespace eom {

/// Reads a URDF file. Revolute and continuous joints become revolute,
/// prismatic stay prismatic, fixed stay fixed links (kept as frames), floating
/// joints become free joints. Each movable joint's coordinate is named after
/// the joint and is actuated. Links without <inertial> are massless, as the
/// URDF specification says. A root link named "world" stands for the world.
/// Inertial origins (xyz and rpy) are applied: the tensor is rotated into the
/// link frame. Mimic tags are ignored with a warning (the joint stays an
/// independent coordinate); planar joints are refused. Warnings are appended
/// to `warnings`, one line each. Throws InputError ("file:line: ...") for
/// malformed XML, missing links, cycles, bad numbers, <mass> without a
/// value, a joint that is its own parent, inverted limits, repeated elements.
ModelDescription read_urdf(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// The same, from text in memory; `file` names it in messages.
ModelDescription read_urdf_string(const std::string& text, const std::string& file,
                                  std::vector<std::string>* warnings = nullptr);

}  // namespace eom
