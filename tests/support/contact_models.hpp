// Models with contacts for the tests of constrained dynamics, impacts and
// their partials: random trees with two point contacts, solo12 on its feet.
#pragma once

#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"

namespace eom::test {

/// A random tree (floating for even `trial`) of 3 + trial links with point
/// contacts "c0" and "c1" at random points of two random links; `distinct`
/// says whether the two links differ (else the pair is rank-deficient).
struct TreeWithContacts {
  Model model;
  bool distinct = false;
  std::string name;
};
inline TreeWithContacts random_tree_with_contacts(std::mt19937& rng, int trial) {
  TreeWithContacts out;
  out.model = trial % 2 == 0 ? random_floating_model(rng, 3 + trial) : random_model(rng, 3 + trial);
  out.name = "tree of " + std::to_string(out.model.nlink) + (trial % 2 == 0 ? " floating" : " fixed");
  if (out.model.nv == 0) return out;
  std::uniform_int_distribution<int> pick(0, out.model.nlink - 1);
  const int a = pick(rng), b = pick(rng);
  add_contact(out.model, "c0", out.model.link_name[a], random_vector(rng, 3, 0.5), ContactType::kPoint);
  add_contact(out.model, "c1", out.model.link_name[b], random_vector(rng, 3, 0.5), ContactType::kPoint);
  out.distinct = a != b;
  return out;
}

/// Floating solo12 with a point contact at each foot (FL_FOOT, FR_FOOT,
/// HL_FOOT, HR_FOOT), or nothing when ../shared/robots is absent.
inline std::optional<Model> solo12_on_its_feet() {
  if (!std::filesystem::exists(robots_dir() + "/solo12.urdf")) return std::nullopt;
  LoadOptions options;
  options.floating_base = true;
  Model model = load_urdf(robots_dir() + "/solo12.urdf", options);
  for (const char* foot : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}) {
    add_contact(model, foot, foot, Eigen::Vector3d::Zero(), ContactType::kPoint);
  }
  return model;
}

}  // namespace eom::test
