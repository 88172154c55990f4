// Named frames (Model::frame_*): where lump_fixed_links keeps the links it
// merged, for kinematics queries.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// The pose X_WF of frame `frame` in the world, after compute_forward_kinematics.
Transform<double> frame_pose(const Model& model, const Data& data, int frame);

/// The Jacobian of the frame's origin (rows 0-2, m/s) and of its angular
/// velocity (rows 3-5, rad/s), both in W; zero for a frame on the world.
/// Runs forward kinematics. \return data.J (6 x nv)
const Mat6X<double>& compute_frame_jacobian(const Model& model, Data& data, const VecRef<double>& q, int frame);

}  // namespace eom
