// Template bodies of coriolis.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {
namespace detail {

// After compute_velocities: per link, B(I, v) (spatial/coriolis_factor.hpp),
// then subtree sums of I and B into composite_I_W and composite_B_W (the
// Coriolis matrix's and the dynamics derivatives' common part)
template <typename Scalar>
void subtree_inertia_and_coriolis_factor(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  for (int i = 0; i < model.nlink; ++i) {
    data.composite_I_W[i] = data.link_I_W[i];
    data.composite_B_W[i] = CoriolisFactor<Scalar>::of(data.link_I_W[i], data.link_v_W[i]);
  }
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent < 0) continue;
    data.composite_I_W[parent] += data.composite_I_W[i];
    data.composite_B_W[parent] += data.composite_B_W[i];
  }
}

}  // namespace detail

template <typename Scalar>
const MatX<Scalar>& compute_coriolis_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, const VecRef<Scalar>& qd) {
  compute_velocities(model, data, q, qd);
  detail::subtree_inertia_and_coriolis_factor(model, data);
  // for velocity k of link i and each velocity j above it (only subtree(i) moves both):
  //   C_jk = S_j . (Ic_i dS_k + Bc_i S_k),  C_kj = (Ic_i S_k) . dS_j + (Bc_i^T S_k) . S_j
  for (int i = 0; i < model.nlink; ++i) {
    const BodyInertia<Scalar>& Ic = data.composite_I_W[i];
    const CoriolisFactor<Scalar>& Bc = data.composite_B_W[i];
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> S = data.joint_S_W.col(k);
      const Vec6<Scalar> down = Ic.apply(data.joint_dS_W.col(k)) + Bc.apply(S);
      const Vec6<Scalar> IcS = Ic.apply(S);
      const Vec6<Scalar> BcS = Bc.apply_transpose(S);
      data.C(k, k) = S.dot(down);
      for (int j = data.velocity_parent[k]; j >= 0; j = data.velocity_parent[j]) {
        data.C(j, k) = data.joint_S_W.col(j).dot(down);
        data.C(k, j) = IcS.dot(data.joint_dS_W.col(j)) + BcS.dot(data.joint_S_W.col(j));
      }
    }
  }
  return data.C;
}

template <typename Scalar>
const VecX<Scalar>& compute_coriolis_vector(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, const VecRef<Scalar>& qd) {
  detail::rnea_pass<Scalar>(model, data, q, qd, nullptr, false, data.Cqd);
  return data.Cqd;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_CORIOLIS(S)                                                                  \
  template const MatX<S>& compute_coriolis_matrix(const ModelTpl<S>&, DataTpl<S>&,         \
                                                  const VecRef<S>&, const VecRef<S>&);     \
  template const VecX<S>& compute_coriolis_vector(const ModelTpl<S>&, DataTpl<S>&,         \
                                                  const VecRef<S>&, const VecRef<S>&);
