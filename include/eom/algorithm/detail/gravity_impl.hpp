// Template bodies of gravity.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/gravity.hpp"

namespace eom {

template <typename Scalar>
const VecX<Scalar>& compute_gravity(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                    const VecRef<Scalar>& q) {
  compute_forward_kinematics(model, data, q);
  // backward pass: mass and first moment of mass of every subtree
  for (int i = 0; i < model.nlink; ++i) {
    data.subtree_mass[i] = model.link_mass[i];
    data.subtree_mass_com[i] = model.link_mass[i] * data.link_com_W[i];
  }
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent < 0) continue;
    data.subtree_mass[parent] += data.subtree_mass[i];
    data.subtree_mass_com[parent] += data.subtree_mass_com[i];
  }
  // G_k = -S_k . (gravity wrench on the subtree about the world origin)
  for (int i = 0; i < model.nlink; ++i) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    if (n == 0) continue;
    const Vec3<Scalar> force = data.subtree_mass[i] * model.gravity;
    const Vec3<Scalar> moment = data.subtree_mass_com[i].cross(model.gravity);
    for (int k = v0; k < v0 + n; ++k) {
      data.G[k] = -(data.joint_S_W.col(k).template head<3>().dot(force) +
                    data.joint_S_W.col(k).template tail<3>().dot(moment));
    }
  }
  return data.G;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_GRAVITY(S) template const VecX<S>& compute_gravity(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
