// The spatial inertia of a rigid body in its compact form (10 numbers instead
// of a 6x6 matrix): what the recursive algorithms multiply and add per link.
#pragma once

#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// Spatial inertia about a frame's origin O, stacked [linear; angular] like
/// every spatial vector here: mass m, first moment h = m c (c the centre of
/// mass) and rotational inertia I_O about O, all in that frame. As a matrix
/// it is [[m 1, -[h]x], [[h]x, I_O]] (see matrix()).
template <typename S>
struct BodyInertia {
  S mass = S(0);
  Vec3<S> first_moment = Vec3<S>::Zero();
  Mat3<S> rotational = Mat3<S>::Zero();

  /// A body of mass m with centre of mass c and rotational inertia I_c about c.
  static BodyInertia from_com(const S& m, const Vec3<S>& c, const Mat3<S>& I_c) {
    BodyInertia out;
    out.mass = m;
    out.first_moment = m * c;
    // parallel axes: I_O = I_c + m ([c]x)^T [c]x = I_c + m (|c|^2 1 - c c^T)
    out.rotational = I_c + m * (c.squaredNorm() * Mat3<S>::Identity() - c * c.transpose());
    return out;
  }

  /// The same body with its rotational inertia about c given in a frame that R
  /// turns into this one (R I_c R^T): the rotation and the parallel-axis shift
  /// in one pass over one triangle (the kinematics' per-link inertia).
  static BodyInertia from_com(const S& m, const Vec3<S>& c, const Mat3<S>& R, const Mat3<S>& I_c) {
    BodyInertia out;
    out.mass = m;
    out.first_moment = m * c;
    const Vec3<S>& h = out.first_moment;
    Mat3<S> RI;
    RI.noalias() = R * I_c;
    const S ch = c.dot(h);
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row <= col; ++row) {
        // (R I_c R^T + m (|c|^2 1 - c c^T))(row, col), with m c c^T = c h^T
        S v = RI.row(row).dot(R.row(col)) - c[row] * h[col];
        if (row == col) v += ch;
        out.rotational(row, col) = v;
        out.rotational(col, row) = v;
      }
    }
    return out;
  }

  /// The momentum I m of a motion m = (v, w): (m v - h x w, h x v + I_O w).
  /// Written out entry by entry: Eigen's expressions over 3-blocks of a 6-vector
  /// cost four times as much here (this is the mass matrix's inner product).
  Vec6<S> apply(const Vec6<S>& m) const { return apply(m.data()); }
  /// The same, for six contiguous numbers (a column of a 6 x n matrix, read in place).
  Vec6<S> apply(const S* m) const {
    const Vec3<S>& h = first_moment;
    const Mat3<S>& I = rotational;
    Vec6<S> out;
    out[0] = mass * m[0] - (h[1] * m[5] - h[2] * m[4]);
    out[1] = mass * m[1] - (h[2] * m[3] - h[0] * m[5]);
    out[2] = mass * m[2] - (h[0] * m[4] - h[1] * m[3]);
    out[3] = (h[1] * m[2] - h[2] * m[1]) + I(0, 0) * m[3] + I(0, 1) * m[4] + I(0, 2) * m[5];
    out[4] = (h[2] * m[0] - h[0] * m[2]) + I(1, 0) * m[3] + I(1, 1) * m[4] + I(1, 2) * m[5];
    out[5] = (h[0] * m[1] - h[1] * m[0]) + I(2, 0) * m[3] + I(2, 1) * m[4] + I(2, 2) * m[5];
    return out;
  }

  BodyInertia& operator+=(const BodyInertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    rotational += other.rotational;
    return *this;
  }

  /// The same body seen from a frame F at p with axes R (both given in this
  /// frame): mass, first moment and rotational inertia about F's origin, in F.
  BodyInertia in_frame(const Mat3<S>& R, const Vec3<S>& p) const {
    BodyInertia out;
    out.mass = mass;
    const Vec3<S> h = first_moment;
    out.first_moment.noalias() = R.transpose() * (h - mass * p);
    // about p: I_O + (m |p|^2 - 2 h.p) 1 + h p^T + p h^T - m p p^T
    Mat3<S> I_p = rotational + h * p.transpose() + p * h.transpose() - mass * p * p.transpose();
    I_p.diagonal().array() += mass * p.squaredNorm() - S(2) * h.dot(p);
    Mat3<S> I_pR;
    I_pR.noalias() = I_p * R;
    // R^T I_p R, one triangle mirrored: exactly symmetric, as D must be
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row <= col; ++row) {
        out.rotational(row, col) = R.col(row).dot(I_pR.col(col));
        out.rotational(col, row) = out.rotational(row, col);
      }
    }
    return out;
  }

  /// The 6x6 matrix.
  Mat6<S> matrix() const {
    Mat6<S> out;
    const Mat3<S> hx = skew(first_moment);
    out.template topLeftCorner<3, 3>() = mass * Mat3<S>::Identity();
    out.template topRightCorner<3, 3>() = -hx;
    out.template bottomLeftCorner<3, 3>() = hx;
    out.template bottomRightCorner<3, 3>() = rotational;
    return out;
  }
};

}  // namespace eom
