// Internal: the free-flyer joint replacing the root's weld to the world, for
// ModelSpec (expressions) and ModelDescription (numbers) alike.
#pragma once

#include <string>
#include <vector>

#include "eom/core/error.hpp"
#include "eom/model/joint.hpp"

namespace eom::detail {

template <typename Spec>
void add_floating_base(Spec& spec, const std::string& prefix) {
  std::vector<decltype(&spec.links.front())> roots;
  for (auto& link : spec.links) {
    if (link.parent == "world") roots.push_back(&link);
  }
  if (roots.size() != 1) {
    std::string names;
    for (const auto* r : roots) names += (names.empty() ? "" : ", ") + r->name;
    throw InputError({spec.file, 0}, "a floating base needs exactly one link attached to the world; this model has " +
                                         std::to_string(roots.size()) + (names.empty() ? "" : " (" + names + ")"));
  }
  auto& root = *roots.front();
  if (root.joint_type != JointType::kFixed) {
    throw InputError(root.joint_where, "link '" + root.name + "' hangs from the world by a " +
                                           std::string(joint_type_name(root.joint_type)) +
                                           " joint; a floating base replaces a fixed one");
  }
  for (const auto& link : spec.links) {
    if (!link.coordinate.empty() && link.coordinate.rfind(prefix + "_", 0) == 0) {
      throw InputError(link.joint_where, "coordinate '" + link.coordinate + "' clashes with the floating base's '" +
                                             prefix + "_...' coordinates");
    }
  }
  root.joint_type = JointType::kFree;
  root.coordinate = prefix;
}

}  // namespace eom::detail
