// Template bodies of derivatives.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/coriolis_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

namespace detail {

// The sweep behind the inverse dynamics' partials: qdd == nullptr is qdd = 0;
// gravity false drops it (then dtau_dq holds the partials of C qd);
// velocities_done: compute_velocities already ran at (q, qd).
template <typename Scalar>
void inverse_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                  const VecRef<Scalar>& qd, const VecRef<Scalar>* qdd, bool gravity,
                                  bool velocities_done = false) {
  // v, a (with gravity), and in link_f_W the force each joint transmits
  rnea_pass<Scalar>(model, data, q, qd, qdd, gravity, data.tau, velocities_done);
  Vec6<Scalar> a_world = Vec6<Scalar>::Zero();
  if (gravity) a_world.template head<3>() = -model.gravity;
  const Vec6<Scalar> v_world = Vec6<Scalar>::Zero();
  // subtree inertias and Coriolis factors B (as compute_coriolis_matrix); psi and dpsi of each velocity
  subtree_inertia_and_coriolis_factor(model, data);
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    const Vec6<Scalar>& vp = parent >= 0 ? data.link_v_W[parent] : v_world;
    const Vec6<Scalar>& ap = parent >= 0 ? data.link_a_W[parent] : a_world;
    const int v0 = model.joint_v_index[i];
    for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
      const Vec6<Scalar> S = data.joint_S_W.col(k);
      const Vec6<Scalar> psi = motion_cross<Scalar>(vp, S);
      data.joint_psi_W.col(k) = psi;
      data.joint_dpsi_W.col(k) = motion_cross<Scalar>(ap, S) + motion_cross<Scalar>(vp, psi);
    }
  }
  // for each velocity k (link i) and each velocity j above it: the subtree of i is the deeper one
  for (int i = 0; i < model.nlink; ++i) {
    const BodyInertia<Scalar>& Ic = data.composite_I_W[i];
    const CoriolisFactor<Scalar>& Bc = data.composite_B_W[i];  // 2 B is d/dv of v x* I v
    const Vec6<Scalar>& F = data.link_f_W[i];
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> S = data.joint_S_W.col(k);
      const Vec6<Scalar> psi = data.joint_psi_W.col(k), dpsi = data.joint_dpsi_W.col(k);
      const Vec6<Scalar> y = Ic.apply(dpsi) + Scalar(2) * Bc.apply(psi);                                 // d F_i / d q_k
      const Vec6<Scalar> z = y + force_cross<Scalar>(S, F);                               // ... seen from above i
      const Vec6<Scalar> u = Ic.apply(psi + data.joint_dS_W.col(k)) + Scalar(2) * Bc.apply(S);         // d F_i / d qd_k
      const Vec6<Scalar> alpha = Ic.apply(S), beta = Scalar(2) * Bc.apply_transpose(S);
      data.dtau_dq(k, k) = S.dot(y);
      data.dtau_dv(k, k) = S.dot(u);
      for (int j = data.velocity_parent[k]; j >= 0; j = data.velocity_parent[j]) {
        const Vec6<Scalar> Sj = data.joint_S_W.col(j);
        const bool same_joint = j >= v0 && j < v0 + n;
        data.dtau_dq(j, k) = Sj.dot(same_joint ? y : z);
        data.dtau_dq(k, j) = alpha.dot(data.joint_dpsi_W.col(j)) + beta.dot(data.joint_psi_W.col(j));
        data.dtau_dv(j, k) = Sj.dot(u);
        data.dtau_dv(k, j) = alpha.dot(data.joint_psi_W.col(j) + data.joint_dS_W.col(j)) + beta.dot(Sj);
      }
    }
  }
}

}  // namespace detail

template <typename Scalar>
void compute_inverse_dynamics_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                          const VecRef<Scalar>& qd, const VecRef<Scalar>& qdd) {
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, qd, &qdd, true);
}

template <typename Scalar>
void compute_gravity_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q) {
  data.scratch_v.setZero();
  const VecRef<Scalar> zero(data.scratch_v);
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, zero, nullptr, true);
}

template <typename Scalar>
void compute_coriolis_vector_derivatives(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                         const VecRef<Scalar>& qd) {
  detail::inverse_dynamics_derivatives<Scalar>(model, data, q, qd, nullptr, false);
}

}  // namespace eom

// Explicit instantiation for a scalar S.
#define EOM_INSTANTIATE_DERIVATIVES(S)                                                                            \
  template void compute_inverse_dynamics_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,           \
                                                     const VecRef<S>&, const VecRef<S>&);                         \
  template void compute_gravity_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);                   \
  template void compute_coriolis_vector_derivatives(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, const VecRef<S>&);
