// The inertial-parameter regressor: inverse dynamics is linear in the bodies'
// inertial parameters, tau = Y(q, qd, qdd) pi.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Number of columns of the regressor: 10 per body (model.body_link).
template <typename Scalar>
int regressor_columns(const ModelTpl<Scalar>& model) {
  return 10 * static_cast<int>(model.body_link.size());
}

/// The inertial parameters pi of every body, 10 each, in model.body_link
/// order: m, m cx, m cy, m cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, with c the centre
/// of mass and I the rotational inertia about the link origin, both in the
/// link frame. Writes into pi (resized).
template <typename Scalar>
void inertial_parameters(const ModelTpl<Scalar>& model, VecX<Scalar>& pi);

/// Fills Y (nv x regressor_columns(model), resized if needed) with
/// tau = Y pi, by one Newton-Euler sweep per body and parameter
/// (Atkeson, An and Hollerbach 1986; Khalil and Dombre 2002, ch. 12).
///
/// \param[in] q    generalized coordinates (dim model.nq)
/// \param[in] qd   generalized velocities (dim model.nv)
/// \param[in] qdd  generalized accelerations (dim model.nv)
template <typename Scalar>
void compute_regressor(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const VecRef<Scalar>& q, const VecRef<Scalar>& qd,
                       const VecRef<Scalar>& qdd, MatX<Scalar>& Y);

}  // namespace eom
