// Newton-Euler and composite-rigid-body algorithms with every quantity in its
// own link's frame (Featherstone's usual form). The library's algorithms work
// in the world frame, which is faster for a generic loop; here each link's
// inertia and joint axis stay constants, which is what lets `eom codegen`
// fold a robot's zeros and ones away. Tested against the world-frame ones.
#pragma once

#include <type_traits>
#include <vector>

#include "eom/model/model.hpp"
#include "eom/spatial/body_inertia.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom::local {

/// Parent-to-child transform: E rotates parent coordinates into child ones,
/// r is the child's origin in parent coordinates.
template <typename S>
struct LinkTransform {
  Mat3<S> E;
  Vec3<S> r;
};

/// A motion at the parent's origin in parent coordinates, seen at the child's.
template <typename S>
Vec6<S> motion_to_child(const LinkTransform<S>& X, const Vec6<S>& m) {
  const Vec3<S> w = m.template tail<3>();
  Vec6<S> out;
  out.template head<3>() = X.E * Vec3<S>(m.template head<3>() - X.r.cross(w));
  out.template tail<3>() = X.E * w;
  return out;
}

/// A force at the child's origin in child coordinates, seen at the parent's.
template <typename S>
Vec6<S> force_to_parent(const LinkTransform<S>& X, const Vec6<S>& f) {
  Vec6<S> out;
  out.template head<3>() = X.E.transpose() * Vec3<S>(f.template head<3>());
  out.template tail<3>() = X.E.transpose() * Vec3<S>(f.template tail<3>()) + X.r.cross(Vec3<S>(out.template head<3>()));
  return out;
}

/// A child's inertia about the parent's origin, in parent coordinates.
template <typename S>
BodyInertia<S> inertia_to_parent(const LinkTransform<S>& X, const BodyInertia<S>& I) {
  BodyInertia<S> out;
  const Vec3<S> h = X.E.transpose() * I.first_moment;
  const Mat3<S> rx = skew(X.r), hx = skew(h);
  out.mass = I.mass;
  out.first_moment = h + I.mass * X.r;
  out.rotational = X.E.transpose() * I.rotational * X.E - I.mass * rx * rx - rx * hx - hx * rx;
  return out;
}

/// Link i's spatial inertia about its origin, in its frame. A scalar type may
/// provide its own `link_spatial_inertia(model, i)` (found by argument-
/// dependent lookup), as the recursive form does to keep m, m c and the
/// inertia about the origin as symbols without dividing by m.
template <typename S>
BodyInertia<S> link_spatial_inertia(const ModelTpl<S>& model, int i) {
  return BodyInertia<S>::from_com(model.link_mass[i], model.link_com[i], model.link_inertia[i]);
}

/// Link i's transform from its parent at configuration q.
template <typename S>
LinkTransform<S> link_transform(const ModelTpl<S>& model, int i, const VecX<S>& q) {
  const Transform<S>& P = model.joint_placement[i];
  Mat3<S> R = P.R;
  Vec3<S> p = P.p;
  const int k = model.joint_q_index[i];
  switch (model.joint_type[i]) {
    case JointType::kRevolute: R = P.R * axis_angle_rotation<S>(model.joint_axis[i], q[k]); break;
    case JointType::kPrismatic: p = P.p + P.R * (model.joint_axis[i] * q[k]); break;
    case JointType::kFree:
      R = P.R * quaternion_rotation<S>(q[k + 3], q[k + 4], q[k + 5], q[k + 6]);
      p = P.p + P.R * Vec3<S>(q[k], q[k + 1], q[k + 2]);
      break;
    case JointType::kFixed: break;
  }
  return {R.transpose(), p};
}

/// Column c of the joint's motion subspace, in the link frame.
template <typename S>
Vec6<S> joint_axis_column(const ModelTpl<S>& model, int i, int c) {
  Vec6<S> s = Vec6<S>::Zero();
  switch (model.joint_type[i]) {
    case JointType::kRevolute: s.template tail<3>() = model.joint_axis[i]; break;
    case JointType::kPrismatic: s.template head<3>() = model.joint_axis[i]; break;
    case JointType::kFree: s[c] = S(1); break;
    case JointType::kFixed: break;
  }
  return s;
}

/// Recursive Newton-Euler: tau = D a + C v + G (a == nullptr: a = 0;
/// gravity false: no G).
template <typename S>
VecX<S> inverse_dynamics(const ModelTpl<S>& model, const VecX<S>& q, const VecX<S>& v,
                         const VecX<std::type_identity_t<S>>* a,
                         bool gravity) {
  const std::size_t n = static_cast<std::size_t>(model.nlink);
  std::vector<LinkTransform<S>> X(n);
  std::vector<Vec6<S>> vel(n), acc(n), f(n);
  Vec6<S> a_world = Vec6<S>::Zero();
  if (gravity) a_world.template head<3>() = -model.gravity;
  for (int i = 0; i < model.nlink; ++i) {
    X[i] = link_transform(model, i, q);
    const int parent = model.link_parent[i];
    vel[i] = parent >= 0 ? motion_to_child(X[i], vel[parent]) : Vec6<S>(Vec6<S>::Zero());
    acc[i] = motion_to_child(X[i], parent >= 0 ? acc[parent] : a_world);
    Vec6<S> vJ = Vec6<S>::Zero(), aJ = Vec6<S>::Zero();
    const int v0 = model.joint_v_index[i];
    for (int c = 0; c < joint_nv(model.joint_type[i]); ++c) {
      const Vec6<S> s = joint_axis_column(model, i, c);
      vJ += s * v[v0 + c];
      if (a != nullptr) aJ += s * (*a)[v0 + c];
    }
    vel[i] += vJ;
    acc[i] += aJ + motion_cross<S>(vel[i], vJ);
    const BodyInertia<S> I = link_spatial_inertia(model, i);
    f[i] = I.apply(acc[i]) + force_cross<S>(vel[i], I.apply(vel[i]));
  }
  VecX<S> tau(model.nv);
  for (int i = model.nlink - 1; i >= 0; --i) {
    const int v0 = model.joint_v_index[i];
    for (int c = 0; c < joint_nv(model.joint_type[i]); ++c) tau[v0 + c] = joint_axis_column(model, i, c).dot(f[i]);
    if (model.link_parent[i] >= 0) f[model.link_parent[i]] += force_to_parent(X[i], f[i]);
  }
  return tau;
}

/// Composite rigid bodies: the mass matrix D(q).
template <typename S>
MatX<S> mass_matrix(const ModelTpl<S>& model, const VecX<S>& q) {
  const std::size_t n = static_cast<std::size_t>(model.nlink);
  std::vector<LinkTransform<S>> X(n);
  std::vector<BodyInertia<S>> Ic(n);
  for (int i = 0; i < model.nlink; ++i) {
    X[i] = link_transform(model, i, q);
    Ic[i] = link_spatial_inertia(model, i);
  }
  for (int i = model.nlink - 1; i >= 0; --i) {
    if (model.link_parent[i] >= 0) Ic[model.link_parent[i]] += inertia_to_parent(X[i], Ic[i]);
  }
  MatX<S> D = MatX<S>::Zero(model.nv, model.nv);
  for (int i = 0; i < model.nlink; ++i) {
    const int vi = model.joint_v_index[i];
    for (int c = 0; c < joint_nv(model.joint_type[i]); ++c) {
      // F: the force that moving joint column c alone takes, carried up the tree
      Vec6<S> F = Ic[i].apply(joint_axis_column(model, i, c));
      for (int c2 = 0; c2 <= c; ++c2) {
        D(vi + c2, vi + c) = joint_axis_column(model, i, c2).dot(F);
        D(vi + c, vi + c2) = D(vi + c2, vi + c);
      }
      for (int j = i; model.link_parent[j] >= 0;) {
        F = force_to_parent(X[j], F);
        j = model.link_parent[j];
        const int vj = model.joint_v_index[j];
        for (int c2 = 0; c2 < joint_nv(model.joint_type[j]); ++c2) {
          D(vj + c2, vi + c) = joint_axis_column(model, j, c2).dot(F);
          D(vi + c, vj + c2) = D(vj + c2, vi + c);
        }
      }
    }
  }
  return D;
}

}  // namespace eom::local
