// Joint trajectories made of polynomial segments: cubic (Hermite) and quintic
// segments, and multi-segment cubic splines through via points with given
// velocities, Craig's heuristic velocities, or C2 continuity (natural or
// clamped ends). One joint per trajectory; several joints are several.
#pragma once

#include <vector>

namespace eom {

/// q(t) = sum_k a[k] (t - t0)^k on [t0, t1].
struct PolynomialSegment {
  double t0 = 0, t1 = 1;
  std::vector<double> a;  // coefficients in tau = t - t0

  double position(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;
};

/// Segments in time order, each starting where the previous ends.
struct Trajectory {
  std::vector<PolynomialSegment> segments;

  double start() const { return segments.front().t0; }
  double end() const { return segments.back().t1; }
  /// The segment containing t (the first or last one outside [start, end]).
  const PolynomialSegment& at(double t) const;
  double position(double t) const { return at(t).position(t); }
  double velocity(double t) const { return at(t).velocity(t); }
  double acceleration(double t) const { return at(t).acceleration(t); }
};

/// The cubic from (q0, v0) at t0 to (q1, v1) at t1: a0 = q0, a1 = v0,
/// a2 = 3 (q1 - q0)/T^2 - (2 v0 + v1)/T, a3 = -2 (q1 - q0)/T^3 + (v0 + v1)/T^2,
/// T = t1 - t0 (Craig eq. 7.11; seed 002 3(c), corrected in DISCREPANCIES).
/// Throws std::invalid_argument unless t1 > t0.
PolynomialSegment cubic_segment(double t0, double t1, double q0, double q1, double v0, double v1);

/// The quintic that also meets accelerations acc0 at t0 and acc1 at t1.
PolynomialSegment quintic_segment(double t0, double t1, double q0, double q1, double v0, double v1,
                                  double acc0, double acc1);

/// Knot velocities by Craig's heuristic (Introduction to Robotics, sec. 7.3):
/// zero where the slope changes sign, the mean of the two slopes elsewhere;
/// the ends get v_start and v_end.
std::vector<double> heuristic_velocities(const std::vector<double>& times, const std::vector<double>& points,
                                         double v_start = 0, double v_end = 0);

/// Knot velocities of the C2 cubic spline: natural (zero acceleration at both
/// ends) or clamped (given end velocities).
std::vector<double> c2_velocities(const std::vector<double>& times, const std::vector<double>& points,
                                  bool natural, double v_start = 0, double v_end = 0);

/// Cubic segments through (times[i], points[i]) with velocities[i] at each knot.
/// Throws std::invalid_argument for fewer than two points, mismatched sizes or
/// times that do not increase.
Trajectory cubic_spline(const std::vector<double>& times, const std::vector<double>& points,
                        const std::vector<double>& velocities);

}  // namespace eom
