// Template bodies of jacobian.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/jacobian.hpp"

namespace eom {

template <typename Scalar>
const Mat6X<Scalar>& compute_point_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, int link,
                                            const Vec3<Scalar>& p_L) {
  detail::check_link("compute_point_jacobian", link, model.nlink);
  compute_forward_kinematics(model, data, q);
  const Vec3<Scalar> p_W = data.link_p_WL[link] + data.link_R_WL[link] * p_L;
  data.J.setZero();
  // column k is joint k's twist, moved from the world origin to the point
  for (int i = link; i >= 0; i = model.link_parent[i]) {
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
      const Vec6<Scalar> S = data.joint_S_W.col(k);
      data.J.col(k).template head<3>() = S.template head<3>() + S.template tail<3>().cross(p_W);
      data.J.col(k).template tail<3>() = S.template tail<3>();
    }
  }
  return data.J;
}

template <typename Scalar>
const Mat6X<Scalar>& compute_com_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                          const VecRef<Scalar>& q, int link) {
  detail::check_link("compute_com_jacobian", link, model.nlink);
  return compute_point_jacobian(model, data, q, link, model.link_com[link]);
}

template <typename Scalar>
const Mat6X<Scalar>& compute_link_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                           const VecRef<Scalar>& q, int link) {
  return compute_point_jacobian<Scalar>(model, data, q, link, Vec3<Scalar>::Zero());
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_JACOBIAN(S)                                                                      \
  template const Mat6X<S>& compute_point_jacobian(const ModelTpl<S>&, DataTpl<S>&,            \
                                                  const VecRef<S>&, int, const Vec3<S>&);     \
  template const Mat6X<S>& compute_com_jacobian(const ModelTpl<S>&, DataTpl<S>&,              \
                                                const VecRef<S>&, int);                       \
  template const Mat6X<S>& compute_link_jacobian(const ModelTpl<S>&, DataTpl<S>&,             \
                                                 const VecRef<S>&, int);
