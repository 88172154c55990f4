// Rotations and rigid transforms: skew matrices, axis-angle, roll-pitch-yaw.
#pragma once

#include <cmath>
#include <type_traits>

#include "eom/spatial/types.hpp"

namespace eom {

/// The skew-symmetric matrix [a]x with [a]x b = a x b.
template <typename S>
Mat3<S> skew(const Vec3<S>& a) {
  Mat3<S> m;
  m << S(0), -a(2), a(1),
       a(2), S(0), -a(0),
       -a(1), a(0), S(0);
  return m;
}

/// Rotation about the unit vector `axis` by the angle of cosine c and sine s (Rodrigues' formula).
template <typename S>
Mat3<S> axis_angle_rotation(const Vec3<S>& axis, const S& c, const S& s) {
  return c * Mat3<S>::Identity() + (S(1) - c) * axis * axis.transpose() + s * skew(axis);
}

/// The same, by angle `theta` (rad).
template <typename S>
Mat3<S> axis_angle_rotation(const Vec3<S>& axis, const S& theta) {
  using std::cos;
  using std::sin;
  return axis_angle_rotation(axis, S(cos(theta)), S(sin(theta)));
}

/// 0, 1, 2 for the axis +x, +y, +z; 3, 4, 5 for -x, -y, -z; -1 for any other
/// (and for scalars that are not numbers, whose axes are not compared).
/// Components within 1e-15 count as exact: exporters write cos(pi/2) as
/// 6.12e-17 (iCub's "0 -1 6.12323e-17"), a tilt below double round-off.
template <typename S>
int unit_axis(const Vec3<S>& axis) {
  if constexpr (std::is_arithmetic_v<S>) {
    constexpr S kRoundOff = S(1e-15);
    using std::abs;
    for (int a = 0; a < 3; ++a) {
      if (!(abs(axis[(a + 1) % 3]) <= kRoundOff && abs(axis[(a + 2) % 3]) <= kRoundOff)) continue;
      if (abs(axis[a] - S(1)) <= kRoundOff) return a;
      if (abs(axis[a] + S(1)) <= kRoundOff) return a + 3;
    }
  }
  return -1;
}

/// out = R * (rotation about unit axis `unit`, as unit_axis numbers it, by the
/// angle of cosine co and sine sn): the axis column is kept and the other two
/// turn (12 products instead of Rodrigues' matrix and a 3x3 product).
template <typename S>
void rotate_about_unit_axis(const Mat3<S>& R, int unit, const S& co, const S& sn, Mat3<S>& out) {
  const int a = unit % 3, b = (a + 1) % 3, c = (a + 2) % 3;
  const S si = unit < 3 ? sn : S(-sn);
  out.col(a) = R.col(a);
  out.col(b) = co * R.col(b) + si * R.col(c);
  out.col(c) = co * R.col(c) - si * R.col(b);
}

/// R I R^T for a symmetric I, computing the upper triangle once.
template <typename S>
Mat3<S> rotate_symmetric(const Mat3<S>& R, const Mat3<S>& I) {
  Mat3<S> RI;
  RI.noalias() = R * I;
  Mat3<S> out;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r <= c; ++r) {
      out(r, c) = RI.row(r).dot(R.row(c));
      out(c, r) = out(r, c);
    }
  }
  return out;
}

/// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
template <typename S>
Mat3<S> rpy_rotation(const S& roll, const S& pitch, const S& yaw) {
  using std::cos;
  using std::sin;
  const S cr = cos(roll), sr = sin(roll);
  const S cp = cos(pitch), sp = sin(pitch);
  const S cy = cos(yaw), sy = sin(yaw);
  Mat3<S> r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp, cp * sr, cp * cr;
  return r;
}

/// The rotation of the quaternion (x, y, z, w), w the scalar part. Numeric
/// scalars divide by |q|^2, so any non-zero quaternion gives a rotation;
/// symbolic ones assume |q| = 1.
template <typename S>
Mat3<S> quaternion_rotation(const S& x, const S& y, const S& z, const S& w) {
  S s = S(2);
  if constexpr (std::is_floating_point_v<S>) s = S(2) / (x * x + y * y + z * z + w * w);
  const S xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const S xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const S wx = s * w * x, wy = s * w * y, wz = s * w * z;
  Mat3<S> r;
  r << S(1) - yy - zz, xy - wz, xz + wy,
       xy + wz, S(1) - xx - zz, yz - wx,
       xz - wy, yz + wx, S(1) - xx - yy;
  return r;
}

/// A rigid transform X_AB: B's orientation R_AB and origin p_AB, both in A.
template <typename S>
struct Transform {
  Mat3<S> R = Mat3<S>::Identity();  // rotates B-coordinates into A
  Vec3<S> p = Vec3<S>::Zero();      // B's origin, in A

  /// X_AC = X_AB * X_BC.
  Transform operator*(const Transform& X_BC) const { return {R * X_BC.R, R * X_BC.p + p}; }
  /// A point given in B, expressed in A.
  Vec3<S> act(const Vec3<S>& p_B) const { return R * p_B + p; }

  template <typename T>
  Transform<T> cast() const {
    return {R.template cast<T>(), p.template cast<T>()};
  }
};

}  // namespace eom
