// Forward dynamics: accelerations from inputs.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Forward dynamics qdd = D^-1 (B u - C qd - G) by the articulated-body
/// algorithm in world coordinates: O(n), without forming D.
///
/// \param[in] q   generalized coordinates (dim model.nq)
/// \param[in] qd  generalized velocities (dim model.nv)
/// \param[in] u   inputs (dim model.nu), mapped through model.input_matrix
/// \return data.qdd (nv). Throws ArgumentError when D is not positive definite.
const VecX<double>& compute_forward_dynamics(const Model& model, Data& data,
                                             const VecRef<double>& q, const VecRef<double>& qd,
                                             const VecRef<double>& u);

/// Forward dynamics with generalized forces tau in place of B u.
const VecX<double>& compute_forward_dynamics_tau(const Model& model, Data& data,
                                                 const VecRef<double>& q,
                                                 const VecRef<double>& qd,
                                                 const VecRef<double>& tau);

/// Factors data.D (from compute_mass_matrix) into data.D_factor: D = L^T
/// diag L along the tree (Featherstone's LTDL, RBDA sec. 6.5). L keeps D's
/// sparsity, so the cost is the sum of squared depths, not nv^3 / 3.
void factor_mass_matrix(const Model& model, Data& data);
/// Solves D x = b in place with the factor of factor_mass_matrix.
void solve_mass_matrix(const Model& model, const Data& data, VecX<double>& b);

}  // namespace eom
