// Joint kinds of a kinematic tree.
#pragma once

#include <optional>
#include <string_view>

namespace eom {

enum class JointType {
  kFixed,      // welds the link to its parent; no coordinate
  kRevolute,   // rotation by q (rad) about the joint axis, right-hand rule
  kPrismatic,  // translation by q (m) along the joint axis
  kFree,       // 6-dof free flyer: q = (x y z, quaternion qx qy qz qw) of the link in its
               // parent, v = (linear, angular velocity) in the link frame (Pinocchio's)
};

/// The number of generalized coordinates a joint of this type adds.
constexpr int joint_nq(JointType type) {
  return type == JointType::kFixed ? 0 : type == JointType::kFree ? 7 : 1;
}
/// The number of generalized velocities a joint of this type adds.
constexpr int joint_nv(JointType type) {
  return type == JointType::kFixed ? 0 : type == JointType::kFree ? 6 : 1;
}

/// The joint type's name as it is written in model files.
std::string_view joint_type_name(JointType type);
/// The joint type of a model-file name, or nothing if the name is unknown.
std::optional<JointType> joint_type_from_name(std::string_view name);

}  // namespace eom
