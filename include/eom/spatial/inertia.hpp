// Rotational inertia tensors: solids, frame changes (rotation and parallel
// axes), composite bodies. Templated on the scalar, so the same formulas give
// numbers (double) or closed forms (TrigPoly).
#pragma once

#include <vector>

#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// Mass, centre of mass and rotational inertia about the centre of mass, all
/// in one frame.
template <typename S>
struct MassProperties {
  S mass = S(0);
  Vec3<S> com = Vec3<S>::Zero();
  Mat3<S> inertia = Mat3<S>::Zero();  // about com
};

/// Solid box with edges sx, sy, sz along the axes, about its centre.
template <typename S>
Mat3<S> box_inertia(const S& m, const S& sx, const S& sy, const S& sz) {
  Mat3<S> I = Mat3<S>::Zero();
  I(0, 0) = m * (sy * sy + sz * sz) / S(12);
  I(1, 1) = m * (sx * sx + sz * sz) / S(12);
  I(2, 2) = m * (sx * sx + sy * sy) / S(12);
  return I;
}

/// Solid cylinder of radius r and length h along axis `axis` (0 x, 1 y, 2 z).
template <typename S>
Mat3<S> cylinder_inertia(const S& m, const S& r, const S& h, int axis = 2) {
  Mat3<S> I = Mat3<S>::Zero();
  for (int k = 0; k < 3; ++k) I(k, k) = m * (S(3) * r * r + h * h) / S(12);
  I(axis, axis) = m * r * r / S(2);
  return I;
}

/// Solid sphere (or thin spherical shell) of radius r.
template <typename S>
Mat3<S> sphere_inertia(const S& m, const S& r, bool hollow = false) {
  const S k = hollow ? S(2) / S(3) : S(2) / S(5);
  return Mat3<S>(Vec3<S>::Constant(k * m * r * r).asDiagonal());
}

/// Thin rod of length L along axis `axis`.
template <typename S>
Mat3<S> rod_inertia(const S& m, const S& L, int axis = 2) {
  Mat3<S> I = Mat3<S>::Zero();
  for (int k = 0; k < 3; ++k) I(k, k) = m * L * L / S(12);
  I(axis, axis) = S(0);
  return I;
}

/// The parallel-axis term m (p^T p 1 - p p^T): what moving the reference
/// point by p away from the centre of mass adds.
template <typename S>
Mat3<S> parallel_axis_term(const S& m, const Vec3<S>& p) {
  return m * (p.dot(p) * Mat3<S>::Identity() - p * p.transpose());
}

/// ᴬI, about A's origin and in A's axes, of a body of mass m whose inertia
/// about its centre of mass is ᶜI in frame C, with C placed in A by R_AC, p_AC
/// (C's origin at the centre of mass): ᴬI = R ᶜI Rᵀ + m (pᵀp 1 - p pᵀ)
/// (rotation first, then parallel axes; seed 002 problem 1(a)).
template <typename S>
Mat3<S> inertia_in_frame(const S& m, const Mat3<S>& I_C, const Mat3<S>& R_AC, const Vec3<S>& p_AC) {
  return Mat3<S>(R_AC * I_C * R_AC.transpose() + parallel_axis_term(m, p_AC));
}

/// The inverse: ᶜI at the centre of mass from ᴬI about A's origin.
template <typename S>
Mat3<S> inertia_at_com(const S& m, const Mat3<S>& I_A, const Mat3<S>& R_AC, const Vec3<S>& p_AC) {
  return Mat3<S>(R_AC.transpose() * (I_A - parallel_axis_term(m, p_AC)) * R_AC);
}

/// One body made of several, all given in the same frame.
template <typename S>
MassProperties<S> composite(const std::vector<MassProperties<S>>& parts) {
  MassProperties<S> out;
  Vec3<S> first_moment = Vec3<S>::Zero();
  for (const auto& p : parts) {
    out.mass += p.mass;
    first_moment += p.mass * p.com;
  }
  out.com = first_moment / out.mass;
  for (const auto& p : parts) {
    out.inertia += p.inertia + parallel_axis_term<S>(p.mass, Vec3<S>(p.com - out.com));
  }
  return out;
}

}  // namespace eom
