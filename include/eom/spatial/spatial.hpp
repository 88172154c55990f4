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

/// a . b for six contiguous numbers a (a column of a 6 x n matrix, read in place).
template <typename S>
S dot6(const S* a, const Vec6<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
}

/// m1 x m2: the rate of change of motion m2 moving with velocity m1,
/// (w1 x v2 + v1 x w2, w1 x w2). Entry by entry, as BodyInertia::apply.
template <typename S>
Vec6<S> motion_cross(const Vec6<S>& m1, const Vec6<S>& m2) {
  Vec6<S> out;
  out[0] = m1[4] * m2[2] - m1[5] * m2[1] + m1[1] * m2[5] - m1[2] * m2[4];
  out[1] = m1[5] * m2[0] - m1[3] * m2[2] + m1[2] * m2[3] - m1[0] * m2[5];
  out[2] = m1[3] * m2[1] - m1[4] * m2[0] + m1[0] * m2[4] - m1[1] * m2[3];
  out[3] = m1[4] * m2[5] - m1[5] * m2[4];
  out[4] = m1[5] * m2[3] - m1[3] * m2[5];
  out[5] = m1[3] * m2[4] - m1[4] * m2[3];
  return out;
}

/// m x* f: the rate of change of force f moving with velocity m,
/// (w x f, w x n + v x f).
template <typename S>
Vec6<S> force_cross(const Vec6<S>& m, const Vec6<S>& f) {
  Vec6<S> out;
  out[0] = m[4] * f[2] - m[5] * f[1];
  out[1] = m[5] * f[0] - m[3] * f[2];
  out[2] = m[3] * f[1] - m[4] * f[0];
  out[3] = m[4] * f[5] - m[5] * f[4] + m[1] * f[2] - m[2] * f[1];
  out[4] = m[5] * f[3] - m[3] * f[5] + m[2] * f[0] - m[0] * f[2];
  out[5] = m[3] * f[4] - m[4] * f[3] + m[0] * f[1] - m[1] * f[0];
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
