// Contacts and the relabel map added to a built model: what model files'
// `contacts:` and `relabel:` and the command line's --contact become.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "eom/model/model.hpp"

namespace eom {

/// Adds a contact point. `link` names a link or a named frame (a link that
/// lump_fixed_links merged into its parent); `point` is in that frame (m).
/// A kPlanarPoint contact needs a planar model moving in the x-y plane.
/// Throws ArgumentError for a repeated or unknown name (with the nearest one),
/// a point that is not finite, a frame on the world, or a non-planar model.
/// Data made before the call must be made again.
void add_contact(Model& model, const std::string& name, const std::string& link, const Vec3<double>& point,
                 ContactType type);

/// One coordinate of a relabel map: the new value of `coordinate` as an
/// affine combination of the old coordinates (q1: q2 has {q2: 1}).
struct RelabelEntry {
  std::string coordinate;
  std::vector<std::pair<std::string, double>> coefficients;
  double offset = 0;
};

/// Sets model.relabel from its entries; coordinates not listed keep their
/// value. Throws ArgumentError for an unknown or repeated coordinate, a free
/// joint's coordinate, or a map that is not a bijection (saying which new
/// coordinates depend on the others).
void set_relabel(Model& model, const std::vector<RelabelEntry>& entries);

/// Why the model does not move in the x-y plane, or "" when it does: every
/// revolute axis along the world's z (either sense) and every prismatic one
/// in the world's x-y plane, both seen at q = 0 (so link frames may be
/// turned, as a URDF robot moving in its own x-z plane is by a planar base).
std::string planar_problem(const Model& model);

}  // namespace eom
