// Spatial (6D) algebra in one frame, vectors stacked [linear; angular].
//
// A motion m = (v, w) is a twist measured at the frame's origin; a force
// f = (f, n) is a wrench with its moment n taken about that origin.
// Featherstone, Rigid Body Dynamics Algorithms (2008), ch. 2, with the
// halves swapped to Pinocchio's order.
#pragma once

#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// m1 x m2: the rate of change of motion m2 moving with velocity m1.
template <typename S>
Vec6<S> motion_cross(const Vec6<S>& m1, const Vec6<S>& m2) {
  Vec6<S> out;
  const Vec3<S> v1 = m1.template head<3>(), w1 = m1.template tail<3>();
  const Vec3<S> v2 = m2.template head<3>(), w2 = m2.template tail<3>();
  out.template head<3>() = w1.cross(v2) + v1.cross(w2);
  out.template tail<3>() = w1.cross(w2);
  return out;
}

/// m x* f: the rate of change of force f moving with velocity m.
template <typename S>
Vec6<S> force_cross(const Vec6<S>& m, const Vec6<S>& f) {
  Vec6<S> out;
  const Vec3<S> v = m.template head<3>(), w = m.template tail<3>();
  const Vec3<S> fl = f.template head<3>(), n = f.template tail<3>();
  out.template head<3>() = w.cross(fl);
  out.template tail<3>() = w.cross(n) + v.cross(fl);
  return out;
}

/// The 6x6 matrix of m x (motion cross product).
template <typename S>
Mat6<S> motion_cross_matrix(const Vec6<S>& m) {
  Mat6<S> out = Mat6<S>::Zero();
  const Mat3<S> w = skew<S>(m.template tail<3>());
  out.template topLeftCorner<3, 3>() = w;
  out.template topRightCorner<3, 3>() = skew<S>(m.template head<3>());
  out.template bottomRightCorner<3, 3>() = w;
  return out;
}

/// The 6x6 matrix of m x* (force cross product), equal to -(m x)^T.
template <typename S>
Mat6<S> force_cross_matrix(const Vec6<S>& m) {
  Mat6<S> out = Mat6<S>::Zero();
  const Mat3<S> w = skew<S>(m.template tail<3>());
  out.template topLeftCorner<3, 3>() = w;
  out.template bottomLeftCorner<3, 3>() = skew<S>(m.template head<3>());
  out.template bottomRightCorner<3, 3>() = w;
  return out;
}

/// The 6x6 matrix of the map m -> m x* f for a fixed force f (Echeandia and
/// Wensing's "x-bar-star" operator); it is skew-symmetric.
template <typename S>
Mat6<S> force_cross_bar_matrix(const Vec6<S>& f) {
  Mat6<S> out = Mat6<S>::Zero();
  const Mat3<S> fl = skew<S>(f.template head<3>());
  out.template topRightCorner<3, 3>() = -fl;
  out.template bottomLeftCorner<3, 3>() = -fl;
  out.template bottomRightCorner<3, 3>() = -skew<S>(f.template tail<3>());
  return out;
}

/// Spatial inertia about the frame's origin of a body of mass m whose centre of
/// mass is c and whose rotational inertia about c is I_c (all in that frame).
template <typename S>
Mat6<S> spatial_inertia(const S& m, const Vec3<S>& c, const Mat3<S>& I_c) {
  Mat6<S> out;
  const Mat3<S> cx = skew(c);
  out.template topLeftCorner<3, 3>() = m * Mat3<S>::Identity();
  out.template topRightCorner<3, 3>() = -m * cx;
  out.template bottomLeftCorner<3, 3>() = m * cx;
  out.template bottomRightCorner<3, 3>() = I_c - m * cx * cx;
  return out;
}

}  // namespace eom
