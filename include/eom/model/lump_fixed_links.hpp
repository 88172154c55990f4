// Fewer links, same dynamics: every link welded to its parent by a fixed joint
// is merged into it (lumped inertia), as Pinocchio's and MuJoCo's importers do.
#pragma once

#include "eom/model/model.hpp"

namespace eom {

/// The same robot with each fixed-joint link merged into the nearest link
/// above it that moves (or into the world, where its mass stops mattering).
/// Coordinates, velocities, inputs and gravity are unchanged, so D, C, G,
/// inverse and forward dynamics are equal; the algorithms just visit fewer
/// links (icub: 55 links -> 30). Every original link stays reachable as a
/// frame (frame_name, frame_link, frame_placement; algorithm/frames.hpp).
Model lump_fixed_links(const Model& model);

}  // namespace eom
