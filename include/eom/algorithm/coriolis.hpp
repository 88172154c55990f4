// Velocity terms: the Coriolis matrix C(q, qd) and the vector C(q, qd) qd.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// The Coriolis matrix of Christoffel symbols of the first kind,
///   C_kj = 1/2 sum_i (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qd_i,
/// the unique choice for which Ddot - 2C is skew-symmetric and C_kj is linear
/// in qd with symmetric Christoffel symbols. Computed analytically as
///   C = sum_b J_b^T (I_b Jdot_b + B(I_b, v_b) J_b),
///   B(I, v) = 1/2 (v x* I - I v x + (I v) xbar*),
/// after Echeandia and Wensing, "Numerical methods to compute the Coriolis
/// matrix and Christoffel symbols for rigid-body systems", J. Comput. Nonlinear
/// Dynam. 16(9), 2021, with subtree sums in place of the per-body sum.
///
/// \param[in] q   generalized coordinates (dim model.nq)
/// \param[in] qd  generalized velocities (dim model.nv)
/// \return data.C (nv x nv)
template <typename Scalar>
const MatX<Scalar>& compute_coriolis_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, const VecRef<Scalar>& qd);

/// The velocity product C(q, qd) qd, by recursive Newton-Euler with no gravity
/// and no acceleration (cheaper than forming C).
///
/// \return data.Cqd (nv)
template <typename Scalar>
const VecX<Scalar>& compute_coriolis_vector(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, const VecRef<Scalar>& qd);

extern template const MatX<double>& compute_coriolis_matrix(const Model&, Data&,
                                                            const VecRef<double>&,
                                                            const VecRef<double>&);
extern template const VecX<double>& compute_coriolis_vector(const Model&, Data&,
                                                            const VecRef<double>&,
                                                            const VecRef<double>&);

}  // namespace eom
