// The body Coriolis factor B(I, v) of Echeandia and Wensing (2021) in the
// compact form it always has (12 numbers instead of a 6x6 matrix): what the
// Coriolis matrix and the dynamics' derivatives multiply and add per link.
#pragma once

#include "eom/spatial/body_inertia.hpp"
#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// B(I, v) = 1/2 (v x* I - I v x + (I v) xbar*), the factor with
/// d/dt (I v) = I a + B v and B + B^T = d/dt I. With I = [[m 1, -[h]x], [[h]x, I_O]]
/// and v = (u, w) written out, its left column of blocks is zero and
///   B = [[0, -[p]x], [0, Q]],   p = m u - h x w (the linear momentum),
///   Q = (h.u) 1 - (h u^T + u h^T)/2 + ([w]x I_O - I_O [w]x)/2 - [n]x/2,  n = h x u + I_O w.
/// Sums of factors (subtrees) keep the form, so p and Q are all there is.
template <typename S>
struct CoriolisFactor {
  Vec3<S> momentum = Vec3<S>::Zero();  // p
  Mat3<S> angular = Mat3<S>::Zero();   // Q

  static CoriolisFactor of(const BodyInertia<S>& I, const Vec6<S>& v) {
    const Vec3<S> u = v.template head<3>(), w = v.template tail<3>();
    const Vec3<S>& h = I.first_moment;
    CoriolisFactor out;
    out.momentum = I.mass * u - h.cross(w);
    const Vec3<S> n = h.cross(u) + I.rotational * w;
    // [w]x I_O, whose transpose is -I_O [w]x (I_O symmetric): Q's symmetric part is its symmetric part
    Mat3<S> wI;
    for (int c = 0; c < 3; ++c) wI.col(c) = w.cross(Vec3<S>(I.rotational.col(c)));
    const S hu = h.dot(u);
    for (int c = 0; c < 3; ++c) {
      for (int r = c; r < 3; ++r) {
        const S sym = (wI(r, c) + wI(c, r) - h[r] * u[c] - u[r] * h[c]) / S(2);
        out.angular(r, c) = sym;
        out.angular(c, r) = sym;
      }
      out.angular(c, c) += hu;
    }
    // - [n]x / 2
    out.angular(0, 1) += n[2] / S(2), out.angular(1, 0) -= n[2] / S(2);
    out.angular(0, 2) -= n[1] / S(2), out.angular(2, 0) += n[1] / S(2);
    out.angular(1, 2) += n[0] / S(2), out.angular(2, 1) -= n[0] / S(2);
    return out;
  }

  /// B m for a motion m = (u, w): (w x p, Q w).
  Vec6<S> apply(const Vec6<S>& m) const {
    const Vec3<S>& p = momentum;
    const Mat3<S>& Q = angular;
    Vec6<S> out;
    out[0] = m[4] * p[2] - m[5] * p[1];
    out[1] = m[5] * p[0] - m[3] * p[2];
    out[2] = m[3] * p[1] - m[4] * p[0];
    for (int r = 0; r < 3; ++r) out[3 + r] = Q(r, 0) * m[3] + Q(r, 1) * m[4] + Q(r, 2) * m[5];
    return out;
  }

  /// B^T m: (0, p x u + Q^T w).
  Vec6<S> apply_transpose(const Vec6<S>& m) const {
    const Vec3<S>& p = momentum;
    const Mat3<S>& Q = angular;
    Vec6<S> out;
    out[0] = out[1] = out[2] = S(0);
    out[3] = p[1] * m[2] - p[2] * m[1] + Q(0, 0) * m[3] + Q(1, 0) * m[4] + Q(2, 0) * m[5];
    out[4] = p[2] * m[0] - p[0] * m[2] + Q(0, 1) * m[3] + Q(1, 1) * m[4] + Q(2, 1) * m[5];
    out[5] = p[0] * m[1] - p[1] * m[0] + Q(0, 2) * m[3] + Q(1, 2) * m[4] + Q(2, 2) * m[5];
    return out;
  }

  CoriolisFactor& operator+=(const CoriolisFactor& other) {
    momentum += other.momentum;
    angular += other.angular;
    return *this;
  }

  /// The 6x6 matrix.
  Mat6<S> matrix() const {
    Mat6<S> out = Mat6<S>::Zero();
    out.template topRightCorner<3, 3>() = -skew(momentum);
    out.template bottomRightCorner<3, 3>() = angular;
    return out;
  }
};

}  // namespace eom
