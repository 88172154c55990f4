#include "eom/trajectory/polynomial.hpp"

#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace eom {
namespace {

void check_times(const std::vector<double>& times, std::size_t n) {
  if (times.size() != n) {
    throw std::invalid_argument(std::to_string(times.size()) + " times for " + std::to_string(n) + " points");
  }
  if (n < 2) throw std::invalid_argument("a spline needs at least two points");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("times must increase: t[" + std::to_string(i) + "] = " + std::to_string(times[i]) +
                                  " is not after t[" + std::to_string(i - 1) + "] = " + std::to_string(times[i - 1]));
    }
  }
}

}  // namespace

double PolynomialSegment::position(double t) const {
  const double s = t - t0;
  double out = 0;
  for (std::size_t k = a.size(); k-- > 0;) out = out * s + a[k];
  return out;
}

double PolynomialSegment::velocity(double t) const {
  const double s = t - t0;
  double out = 0;
  for (std::size_t k = a.size(); k-- > 1;) out = out * s + static_cast<double>(k) * a[k];
  return out;
}

double PolynomialSegment::acceleration(double t) const {
  const double s = t - t0;
  double out = 0;
  for (std::size_t k = a.size(); k-- > 2;) out = out * s + static_cast<double>(k * (k - 1)) * a[k];
  return out;
}

const PolynomialSegment& Trajectory::at(double t) const {
  for (const PolynomialSegment& s : segments) {
    if (t <= s.t1) return s;
  }
  return segments.back();
}

PolynomialSegment cubic_segment(double t0, double t1, double q0, double q1, double v0, double v1) {
  if (!(t1 > t0)) throw std::invalid_argument("the final time must come after the start (t_f > 0)");
  const double T = t1 - t0, dq = q1 - q0;
  return {t0, t1, {q0, v0, 3 * dq / (T * T) - (2 * v0 + v1) / T, -2 * dq / (T * T * T) + (v0 + v1) / (T * T)}};
}

PolynomialSegment quintic_segment(double t0, double t1, double q0, double q1, double v0, double v1, double acc0,
                                  double acc1) {
  if (!(t1 > t0)) throw std::invalid_argument("the final time must come after the start (t_f > 0)");
  const double T = t1 - t0;
  // the last three coefficients from the end conditions (Craig eq. 7.19)
  Eigen::Matrix3d A;
  A << T * T * T, T * T * T * T, T * T * T * T * T, 3 * T * T, 4 * T * T * T, 5 * T * T * T * T, 6 * T, 12 * T * T,
      20 * T * T * T;
  const Eigen::Vector3d b(q1 - q0 - v0 * T - acc0 / 2 * T * T, v1 - v0 - acc0 * T, acc1 - acc0);
  const Eigen::Vector3d x = A.fullPivLu().solve(b);
  return {t0, t1, {q0, v0, acc0 / 2, x[0], x[1], x[2]}};
}

std::vector<double> heuristic_velocities(const std::vector<double>& times, const std::vector<double>& points,
                                         double v_start, double v_end) {
  check_times(times, points.size());
  const std::size_t n = points.size();
  std::vector<double> v(n, 0);
  v.front() = v_start;
  v.back() = v_end;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double before = (points[i] - points[i - 1]) / (times[i] - times[i - 1]);
    const double after = (points[i + 1] - points[i]) / (times[i + 1] - times[i]);
    v[i] = (before > 0) != (after > 0) || before == 0 || after == 0 ? 0.0 : (before + after) / 2;
  }
  return v;
}

std::vector<double> c2_velocities(const std::vector<double>& times, const std::vector<double>& points, bool natural,
                                  double v_start, double v_end) {
  check_times(times, points.size());
  const int n = static_cast<int>(points.size());
  // continuity of acceleration at interior knot i (Hermite segments of lengths h):
  //   v_{i-1}/h_{i-1} + 2 (1/h_{i-1} + 1/h_i) v_i + v_{i+1}/h_i = 3 (dp_{i-1}/h_{i-1}^2 + dp_i/h_i^2)
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  const auto h = [&](int i) { return times[static_cast<std::size_t>(i + 1)] - times[static_cast<std::size_t>(i)]; };
  const auto dp = [&](int i) { return points[static_cast<std::size_t>(i + 1)] - points[static_cast<std::size_t>(i)]; };
  for (int i = 1; i + 1 < n; ++i) {
    A(i, i - 1) = 1 / h(i - 1);
    A(i, i) = 2 * (1 / h(i - 1) + 1 / h(i));
    A(i, i + 1) = 1 / h(i);
    b[i] = 3 * (dp(i - 1) / (h(i - 1) * h(i - 1)) + dp(i) / (h(i) * h(i)));
  }
  if (natural) {  // zero acceleration at the ends: 2 v0 + v1 = 3 dp0/h0, v_{n-2} + 2 v_{n-1} = 3 dp/h
    A(0, 0) = 2;
    A(0, 1) = 1;
    b[0] = 3 * dp(0) / h(0);
    A(n - 1, n - 2) = 1;
    A(n - 1, n - 1) = 2;
    b[n - 1] = 3 * dp(n - 2) / h(n - 2);
  } else {
    A(0, 0) = 1;
    b[0] = v_start;
    A(n - 1, n - 1) = 1;
    b[n - 1] = v_end;
  }
  const Eigen::VectorXd v = A.fullPivLu().solve(b);
  return {v.data(), v.data() + v.size()};
}

Trajectory cubic_spline(const std::vector<double>& times, const std::vector<double>& points,
                        const std::vector<double>& velocities) {
  check_times(times, points.size());
  if (velocities.size() != points.size()) {
    throw std::invalid_argument(std::to_string(velocities.size()) + " velocities for " + std::to_string(points.size()) + " points");
  }
  Trajectory out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    out.segments.push_back(cubic_segment(times[i], times[i + 1], points[i], points[i + 1], velocities[i], velocities[i + 1]));
  }
  return out;
}

}  // namespace eom
