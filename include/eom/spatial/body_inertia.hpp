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

  /// The momentum I m of a motion m = (v, w): (m v - h x w, h x v + I_O w).
  Vec6<S> apply(const Vec6<S>& motion) const {
    const Vec3<S> v = motion.template head<3>(), w = motion.template tail<3>();
    Vec6<S> out;
    out.template head<3>() = mass * v - first_moment.cross(w);
    out.template tail<3>() = first_moment.cross(v) + rotational * w;
    return out;
  }

  BodyInertia& operator+=(const BodyInertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    rotational += other.rotational;
    return *this;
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
