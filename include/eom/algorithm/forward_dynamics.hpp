// Forward dynamics: accelerations from inputs.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Forward dynamics qdd = D^-1 (B u - C qd - G), through a Cholesky
/// factorization of D (D is symmetric positive definite).
///
/// \param[in] q   generalized coordinates (dim model.nq)
/// \param[in] qd  generalized velocities (dim model.nv)
/// \param[in] u   inputs (dim model.nu), mapped through model.input_matrix
/// \return data.qdd (nv). Also leaves D in data.D and its factor in data.D_cholesky.
const VecX<double>& compute_forward_dynamics(const Model& model, Data& data,
                                             const VecRef<double>& q, const VecRef<double>& qd,
                                             const VecRef<double>& u);

/// Forward dynamics with generalized forces tau in place of B u.
const VecX<double>& compute_forward_dynamics_tau(const Model& model, Data& data,
                                                 const VecRef<double>& q,
                                                 const VecRef<double>& qd,
                                                 const VecRef<double>& tau);

}  // namespace eom
