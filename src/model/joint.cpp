#include "eom/model/joint.hpp"

namespace eom {

std::string_view joint_type_name(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFree: return "free";
  }
  return "unknown";
}

std::optional<JointType> joint_type_from_name(std::string_view name) {
  for (JointType t : {JointType::kFixed, JointType::kRevolute, JointType::kPrismatic, JointType::kFree}) {
    if (joint_type_name(t) == name) return t;
  }
  return std::nullopt;
}

}  // namespace eom
