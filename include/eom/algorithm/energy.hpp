// Kinetic and potential energy.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Kinetic energy T = 1/2 sum_i v_i^T I_i v_i (J), stored in data.T.
///
/// \param[in] q   generalized coordinates (dim model.nq)
/// \param[in] qd  generalized velocities (dim model.nv)
template <typename Scalar>
const Scalar& compute_kinetic_energy(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                     const VecRef<Scalar>& q, const VecRef<Scalar>& qd);

/// Potential energy U = -sum_i m_i g^T c_i (J), zero at the world origin,
/// stored in data.U.
template <typename Scalar>
const Scalar& compute_potential_energy(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                       const VecRef<Scalar>& q);

extern template const double& compute_kinetic_energy(const Model&, Data&, const VecRef<double>&,
                                                     const VecRef<double>&);
extern template const double& compute_potential_energy(const Model&, Data&,
                                                       const VecRef<double>&);

}  // namespace eom
