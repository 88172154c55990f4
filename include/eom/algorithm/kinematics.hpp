// Forward kinematics: link poses, centres of mass, joint axes and velocities.
#pragma once

#include <type_traits>

#include "eom/model/data.hpp"
#include "eom/model/model.hpp"

namespace eom {

namespace detail {
// std::type_identity (C++20), spelt out: these headers are C++17
template <typename S>
struct identity {
  using type = S;
};
}  // namespace detail

// Vector arguments: any Eigen vector expression of the model's scalar, no copy.
// The identity keeps the scalar deduced from the Model alone.
template <typename S>
using VecRef = Eigen::Ref<const VecX<typename detail::identity<S>::type>>;

/// Places every link for configuration q.
///
/// \param[in] q  generalized coordinates (dim model.nq)
/// Fills data.link_R_WL, link_p_WL, link_com_W, joint_S_W, link_I_W and P
/// (the bodies' centres of mass as columns, m).
template <typename Scalar>
void compute_forward_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                const VecRef<Scalar>& q);

/// Forward kinematics plus every link's spatial velocity.
///
/// \param[in] q   generalized coordinates (dim model.nq)
/// \param[in] qd  generalized velocities (dim model.nv)
/// Also fills data.link_v_W, link_com_vel_W, joint_dS_W and Pdot (m/s).
template <typename Scalar>
void compute_velocities(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                        const VecRef<Scalar>& q, const VecRef<Scalar>& qd);

extern template void compute_forward_kinematics(const Model&, Data&, const VecRef<double>&);
extern template void compute_velocities(const Model&, Data&, const VecRef<double>&,
                                        const VecRef<double>&);

}  // namespace eom
