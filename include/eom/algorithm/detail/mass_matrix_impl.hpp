// Template bodies of mass_matrix.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {

namespace detail {

// A momentum F = (f, n) about the world origin, as the six velocities of a free
// joint whose link is at (R, p) see it: (R^T f, R^T (n - p x f)). Those velocities
// are the link's own twist, so their rows of D are F in the link frame.
template <typename Scalar>
Vec6<Scalar> momentum_in_link_frame(const Mat3<Scalar>& R, const Vec3<Scalar>& p, const Vec6<Scalar>& F) {
  const Vec3<Scalar> f = F.template head<3>();
  const Vec3<Scalar> n = F.template tail<3>() - p.cross(f);
  Vec6<Scalar> out;
  out.template head<3>().noalias() = R.transpose() * f;
  out.template tail<3>().noalias() = R.transpose() * n;
  return out;
}

// The composite-rigid-body pass, on kinematics already computed.
// roots_at_rest: on forward_kinematics<Scalar, true>'s root-frame scratch,
// where a free root's six axes are the unit twists (its subtree in its own
// frame), so its six rows of a column below it are the column's momentum F
// itself. Otherwise on the world-frame kinematics, where those rows are F in
// the root link's frame (momentum_in_link_frame) and its own block its
// composite inertia there
template <typename Scalar, bool roots_at_rest = false>
void composite_rigid_body(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const std::vector<BodyInertia<Scalar>>& link_I = roots_at_rest ? data.link_I_R : data.link_I_W;
  std::vector<BodyInertia<Scalar>>& composite_I = roots_at_rest ? data.composite_I_R : data.composite_I_W;
  const Mat6X<Scalar>& S = roots_at_rest ? data.joint_S_R : data.joint_S_W;
  // without a free root, the plain pass (the free roots' branches cost a
  // two-link arm 8%)
  bool free_root = false;
  for (int i = 0; i < model.nlink; ++i) {
    free_root = free_root || (model.link_parent[i] < 0 && model.joint_type[i] == JointType::kFree);
  }
  // backward pass: accumulate composite inertia into parent
  for (int i = model.nlink - 1; i >= 0; --i) composite_I[i] = link_I[i];
  for (int i = model.nlink - 1; i > 0; --i) {
    const int parent = model.link_parent[i];
    if (parent >= 0) composite_I[parent] += composite_I[i];
  }
  // D_jk = S_j^T Ic_i S_k for velocity k of link i and every velocity j at or
  // above it (velocity_parent walks up the tree); only those entries are
  // non-zero, and every one of them is written
  // (the columns are read in place: copying each into a Vec6 first costs 15%)
  for (int i = 0; i < model.nlink; ++i) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    if (free_root && model.link_parent[i] < 0 && model.joint_type[i] == JointType::kFree) {
      // a free root's own block: its composite inertia in its own frame
      if constexpr (roots_at_rest) {
        data.D.template block<6, 6>(v0, v0) = composite_I[i].matrix();
      } else {
        data.D.template block<6, 6>(v0, v0) = composite_I[i].in_frame(data.link_R_WL[i], data.link_p_WL[i]).matrix();
      }
      continue;
    }
    // the free root above link i (the same for each of its velocities), or -1
    const int root_v = free_root && n > 0 ? data.velocity_free_root[v0] : -1;
    for (int k = v0; k < v0 + n; ++k) {
      const Vec6<Scalar> F = composite_I[i].apply(S.data() + 6 * k);
      data.D(k, k) = dot6(S.data() + 6 * k, F);
      // (two loops, not one with both tests: measured, the one loop made the
      // plain pass's inlined copy slower, the double pendulum 77 -> 120 ns)
      int j = data.velocity_parent[k];
      if (root_v < 0) {
        for (; j >= 0; j = data.velocity_parent[j]) {
          data.D(j, k) = dot6(S.data() + 6 * j, F);
          data.D(k, j) = data.D(j, k);
        }
      } else {  // up to the free root, an ancestor of k
        for (; j != root_v; j = data.velocity_parent[j]) {
          data.D(j, k) = dot6(S.data() + 6 * j, F);
          data.D(k, j) = data.D(j, k);
        }
        // its six velocities, j - 5 .. j
        if constexpr (roots_at_rest) {
          data.D.col(k).template segment<6>(j - 5) = F;
        } else {
          const int root = data.link_free_root[i];
          data.D.col(k).template segment<6>(j - 5) =
              momentum_in_link_frame<Scalar>(data.link_R_WL[root], data.link_p_WL[root], F);
        }
        data.D.row(k).template segment<6>(j - 5) = data.D.col(k).template segment<6>(j - 5).transpose();
      }
    }
  }
}

}  // namespace detail

template <typename Scalar>
const MatX<Scalar>& compute_mass_matrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                        const VecRef<Scalar>& q) {
  detail::check_size("compute_mass_matrix", "q", q.size(), "nq", model.nq);
  if constexpr (std::is_same_v<Scalar, double>) {
    // numbers: in the world frame, so that every pose the call leaves in data
    // is the world's (what forward kinematics gives)
    compute_forward_kinematics(model, data, q);
    detail::composite_rigid_body<Scalar, false>(model, data);
  } else {
    // closed forms: D does not depend on the root joints (a rigid motion of a
    // whole subtree keeps its kinetic energy's metric), so they are held at
    // zero and their coordinates never enter D's expressions
    detail::forward_kinematics<Scalar, true>(model, data, q);
    detail::composite_rigid_body<Scalar, true>(model, data);
  }
  return data.D;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_MASS_MATRIX(S) template const MatX<S>& compute_mass_matrix(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
