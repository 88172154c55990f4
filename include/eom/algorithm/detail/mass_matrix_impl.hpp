// Template bodies of mass_matrix.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/mass_matrix.hpp"

namespace eom {

template <typename Scalar>
const MatX<Scalar>& compute_mass_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                        const VecRef<Scalar>& q) {
  compute_forward_kinematics(model, data, q);
  // backward pass: accumulate composite inertia into parent
  for (int i = model.nlink - 1; i >= 0; --i) {
    data.composite_I_W[i] = data.link_I_W[i];
  }
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent >= 0) data.composite_I_W[parent] += data.composite_I_W[i];
  }
  // D_kj = S_k^T Ic_i S_j for joint k on link i and every joint j at or above it
  data.D.setZero();
  for (int i = 0; i < model.nlink; ++i) {
    const int k = model.joint_q_index[i];
    if (k < 0) continue;
    const Vec6<Scalar> F = data.composite_I_W[i] * data.joint_S_W[i];
    data.D(k, k) = data.joint_S_W[i].dot(F);
    for (int j = model.link_parent[i]; j >= 0; j = model.link_parent[j]) {
      const int kj = model.joint_q_index[j];
      if (kj < 0) continue;
      data.D(kj, k) = data.joint_S_W[j].dot(F);
      data.D(k, kj) = data.D(kj, k);
    }
  }
  return data.D;
}

}  // namespace eom
