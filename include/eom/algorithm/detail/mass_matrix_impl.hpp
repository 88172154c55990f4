// Template bodies of mass_matrix.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

namespace detail {

// The composite-rigid-body pass, on kinematics already computed.
// roots_at_rest: by forward_kinematics<Scalar, true>, where a free root's six
// axes are the unit twists (its subtree in its own frame), so its six rows of
// a column below it are the column's momentum F itself
template <typename Scalar, bool roots_at_rest = false>
void composite_rigid_body(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  if constexpr (roots_at_rest) {
    // without a free root, the plain pass (the free roots' branches cost a
    // two-link arm 8%)
    bool free_root = false;
    for (int i = 0; i < model.nlink; ++i) {
      free_root = free_root || (model.link_parent[i] < 0 && model.joint_type[i] == JointType::kFree);
    }
    if (!free_root) return composite_rigid_body<Scalar, false>(model, data);
  }
  // backward pass: accumulate composite inertia into parent
  for (int i = model.nlink - 1; i >= 0; --i) {
    data.composite_I_W[i] = data.link_I_W[i];
  }
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent >= 0) data.composite_I_W[parent] += data.composite_I_W[i];
  }
  // D_jk = S_j^T Ic_i S_k for velocity k of link i and every velocity j at or
  // above it (velocity_parent walks up the tree); only those entries are
  // non-zero, and every one of them is written
  // (the columns are read in place: copying each into a Vec6 first costs 15%)
  for (int i = 0; i < model.nlink; ++i) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    if (roots_at_rest && model.link_parent[i] < 0 && model.joint_type[i] == JointType::kFree) {
      // a free root's own block, its axes the unit twists: its composite inertia
      data.D.template block<6, 6>(v0, v0) = data.composite_I_W[i].matrix();
      continue;
    }
    // the free root above link i (the same for each of its velocities), or -1
    const int free_root = roots_at_rest && n > 0 ? data.velocity_free_root[v0] : -1;
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> F = data.composite_I_W[i].apply(data.joint_S_W.data() + 6 * k);
      data.D(k, k) = dot6(data.joint_S_W.data() + 6 * k, F);
      // (two loops, not one with both tests: measured, the one loop made the
      // plain pass's inlined copy slower, the double pendulum 77 -> 120 ns)
      int j = data.velocity_parent[k];
      if (free_root < 0) {
        for (; j >= 0; j = data.velocity_parent[j]) {
          data.D(j, k) = dot6(data.joint_S_W.data() + 6 * j, F);
          data.D(k, j) = data.D(j, k);
        }
      } else {  // up to the free root, an ancestor of k
        for (; j != free_root; j = data.velocity_parent[j]) {
          data.D(j, k) = dot6(data.joint_S_W.data() + 6 * j, F);
          data.D(k, j) = data.D(j, k);
        }
        // its six velocities, j - 5 .. j
        data.D.col(k).template segment<6>(j - 5) = F;
        data.D.row(k).template segment<6>(j - 5) = F.transpose();
      }
    }
  }
}

}  // namespace detail

template <typename Scalar>
const MatX<Scalar>& compute_mass_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                        const VecRef<Scalar>& q) {
  detail::check_size("compute_mass_matrix", "q", q.size(), "nq", model.nq);
  // D does not depend on the root joints (a rigid motion of a whole subtree
  // keeps its kinetic energy's metric): they are skipped, held at zero
  detail::forward_kinematics<Scalar, true>(model, data, q);
  detail::composite_rigid_body<Scalar, true>(model, data);
  return data.D;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_MASS_MATRIX(S) template const MatX<S>& compute_mass_matrix(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
