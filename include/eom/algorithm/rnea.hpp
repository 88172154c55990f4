// Inverse dynamics by the recursive Newton-Euler algorithm.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Inverse dynamics tau = D(q) qdd + C(q, qd) qd + G(q), by recursive
/// Newton-Euler (Featherstone 2008, sec. 5.3) in world coordinates.
///
/// \param[in] q    generalized coordinates (dim model.nq)
/// \param[in] qd   generalized velocities (dim model.nv)
/// \param[in] qdd  generalized accelerations (dim model.nv)
/// \return data.tau (nv): the generalized forces, N or N m
template <typename Scalar>
const VecX<Scalar>& compute_inverse_dynamics(const ModelTpl<Scalar>& model,
                                             DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                             const VecRef<Scalar>& qd, const VecRef<Scalar>& qdd);

extern template const VecX<double>& compute_inverse_dynamics(const Model&, Data&,
                                                             const VecRef<double>&,
                                                             const VecRef<double>&,
                                                             const VecRef<double>&);

}  // namespace eom
