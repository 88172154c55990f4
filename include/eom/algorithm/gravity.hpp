// The gravity vector G(q) = dU/dq.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Gravity vector G(q) = dU/dq (N or N m per coordinate).
///
/// \param[in] q  generalized coordinates (dim model.nq)
/// \return data.G (nv)
template <typename Scalar>
const VecX<Scalar>& compute_gravity(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                    const VecRef<Scalar>& q);

extern template const VecX<double>& compute_gravity(const Model&, Data&, const VecRef<double>&);

}  // namespace eom
