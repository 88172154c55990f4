// The mass (inertia) matrix D(q), by the composite-rigid-body algorithm.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Mass matrix D(q), symmetric positive definite, with T = 1/2 qd^T D qd.
/// Featherstone (2008) sec. 6.2, in world coordinates.
///
/// It leaves the world-frame kinematics in data exactly as
/// compute_forward_kinematics does (link poses, joint axes, inertias), so that
/// poses read after it are the world's. A free root's velocities are its
/// link's twist: their rows are the momenta in its link frame. (Symbolic
/// scalars instead hold the root joints at zero, in the root-frame scratch
/// link_R_RL ..., so that no root coordinate enters D's expressions.)
///
/// \param[in] q  generalized coordinates (dim model.nq)
/// \return data.D (nv x nv); both triangles are filled
template <typename Scalar>
const MatX<Scalar>& compute_mass_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                        const VecRef<Scalar>& q);

extern template const MatX<double>& compute_mass_matrix(const Model&, Data&,
                                                        const VecRef<double>&);

}  // namespace eom
