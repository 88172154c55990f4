// The contact terms shared by the impact map's and the constrained dynamics'
// partials (src/algorithm/contact_derivatives.cpp). Perturbing q along
// tangent k moves every link at or below k's joint by the twist S_k: points
// by s_k(p) = S_k,lin + S_k,ang x p, motion axes there by S_k x S_j; axes
// above stay. Each function handles one contact c and writes its rows only.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {
namespace detail {

/// R(j, k) += d(J^T lambda)_j / d q_k for contact c's rows of `lambda` (a
/// force or an impulse, ncontact_row) held.
void add_contact_force_partials(const Model& model, Data& data, int c, const VecX<double>& lambda, MatX<double>& R);

/// d(J u)/dq of contact c's rows into data.contact_dJu_dq (u held).
void contact_velocity_partials(const Model& model, Data& data, int c, const VecRef<double>& u);

/// The partials of contact c's rows' acceleration J qdd + dJ/dt qd (qd, qdd
/// held) into data.contact_da_dq and contact_da_dv, and d(J qd)/dq into
/// data.contact_dJu_dq. After compute_contact_kinematics at (q, qd).
void contact_acceleration_partials(const Model& model, Data& data, int c, const VecRef<double>& qd,
                                   const VecRef<double>& qdd);

}  // namespace detail
}  // namespace eom
