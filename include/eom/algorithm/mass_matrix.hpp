// The mass (inertia) matrix D(q), by the composite-rigid-body algorithm.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Mass matrix D(q), symmetric positive definite, with T = 1/2 qd^T D qd.
/// Featherstone (2008) sec. 6.2, in world coordinates.
///
/// D does not depend on where a root's subtree is (the joints on the world,
/// a free joint's included: a rigid motion of a whole subtree leaves its kinetic
/// energy's metric unchanged), so the root joints are held at zero and each
/// root's subtree is computed in that root link's own frame: the link poses
/// and joint axes this leaves in data are relative to their root link at rest,
/// not the world. Call compute_forward_kinematics for the world's (frame_pose
/// needs it).
///
/// \param[in] q  generalized coordinates (dim model.nq)
/// \return data.D (nv x nv); both triangles are filled
template <typename Scalar>
const MatX<Scalar>& compute_mass_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                        const VecRef<Scalar>& q);

extern template const MatX<double>& compute_mass_matrix(const Model&, Data&,
                                                        const VecRef<double>&);

}  // namespace eom
