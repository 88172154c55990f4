// Tests trajectory/polynomial.hpp: boundary conditions of cubic and quintic
// segments, seed 002 problem 3's coefficients (as corrected), spline
// continuity at the knots to the stated order, Craig's heuristic.
#include <gtest/gtest.h>

#include <random>

#include "eom/trajectory/polynomial.hpp"

namespace eom {
namespace {

TEST(Cubic, SeedTestCaseCoefficients) {
  // DISCREPANCIES 002 #1: theta0 = 0.1, thetaf = 1.2, rates 0.3, -0.4, tf = 2.5 give
  // a2 = 0.448, a3 = -0.1568 (the seed's printed formulas give 1.24 and -0.1472)
  const PolynomialSegment s = cubic_segment(0, 2.5, 0.1, 1.2, 0.3, -0.4);
  EXPECT_NEAR(s.a[0], 0.1, 1e-15);
  EXPECT_NEAR(s.a[1], 0.3, 1e-15);
  EXPECT_NEAR(s.a[2], 0.448, 1e-12);
  EXPECT_NEAR(s.a[3], -0.1568, 1e-12);
  EXPECT_NEAR(s.position(2.5), 1.2, 1e-12);
  EXPECT_NEAR(s.velocity(2.5), -0.4, 1e-12);
}

TEST(Cubic, HermiteBasisEndConditions) {
  // q(t) = q0 f0 + q1 f1 + v0 f2 + v1 f3 on [0, 1]
  const double f[4][4] = {{1, 0, -3, 2}, {0, 0, 3, -2}, {0, 1, -2, 1}, {0, 0, -1, 1}};
  for (int i = 0; i < 4; ++i) {
    const PolynomialSegment s{0, 1, {f[i][0], f[i][1], f[i][2], f[i][3]}};
    EXPECT_NEAR(s.position(0), i == 0, 1e-15);
    EXPECT_NEAR(s.position(1), i == 1, 1e-15);
    EXPECT_NEAR(s.velocity(0), i == 2, 1e-15);
    EXPECT_NEAR(s.velocity(1), i == 3, 1e-15);
  }
}

TEST(Quintic, MeetsAllSixConditions) {
  const PolynomialSegment s = quintic_segment(1, 3, 0.5, -1, 0.2, 0.1, -0.3, 0.4);
  EXPECT_NEAR(s.position(1), 0.5, 1e-12);
  EXPECT_NEAR(s.position(3), -1, 1e-12);
  EXPECT_NEAR(s.velocity(1), 0.2, 1e-12);
  EXPECT_NEAR(s.velocity(3), 0.1, 1e-12);
  EXPECT_NEAR(s.acceleration(1), -0.3, 1e-12);
  EXPECT_NEAR(s.acceleration(3), 0.4, 1e-12);
}

struct Knots {
  std::vector<double> t{0, 0.7, 1.5, 3.0, 3.4, 5.0};
  std::vector<double> p{0.0, 1.0, 0.4, 0.9, 1.5, -0.2};
};

void expect_continuity(const Trajectory& tr, const Knots& k, int order) {
  const double e = 1e-9;
  for (std::size_t i = 1; i + 1 < k.t.size(); ++i) {
    const PolynomialSegment& before = tr.segments[i - 1];
    const PolynomialSegment& after = tr.segments[i];
    EXPECT_NEAR(before.position(k.t[i]), k.p[i], 1e-12);
    EXPECT_NEAR(after.position(k.t[i]), k.p[i], 1e-12);
    if (order >= 1) EXPECT_NEAR(before.velocity(k.t[i]), after.velocity(k.t[i]), e) << "knot " << i;
    if (order >= 2) EXPECT_NEAR(before.acceleration(k.t[i]), after.acceleration(k.t[i]), e) << "knot " << i;
  }
}

TEST(Spline, NaturalIsC2WithZeroEndAccelerations) {
  const Knots k;
  const Trajectory tr = cubic_spline(k.t, k.p, c2_velocities(k.t, k.p, true));
  expect_continuity(tr, k, 2);
  EXPECT_NEAR(tr.acceleration(k.t.front()), 0, 1e-12);
  EXPECT_NEAR(tr.acceleration(k.t.back()), 0, 1e-12);
}

TEST(Spline, ClampedIsC2WithGivenEndVelocities) {
  const Knots k;
  const Trajectory tr = cubic_spline(k.t, k.p, c2_velocities(k.t, k.p, false, 0.5, -1.0));
  expect_continuity(tr, k, 2);
  EXPECT_NEAR(tr.velocity(k.t.front()), 0.5, 1e-12);
  EXPECT_NEAR(tr.velocity(k.t.back()), -1.0, 1e-12);
}

TEST(Spline, HeuristicIsC1AndStopsWhereTheSlopeTurns) {
  const Knots k;
  const std::vector<double> v = heuristic_velocities(k.t, k.p);
  EXPECT_EQ(v[1], 0.0);  // up then down
  EXPECT_EQ(v[2], 0.0);  // down then up
  EXPECT_NEAR(v[3], ((0.9 - 0.4) / 1.5 + (1.5 - 0.9) / 0.4) / 2, 1e-15);  // up, up: mean slope
  expect_continuity(cubic_spline(k.t, k.p, v), k, 1);
}

TEST(Spline, RejectsBadTimes) {
  EXPECT_THROW(cubic_spline({0, 1, 1}, {0, 1, 2}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(cubic_spline({0, 2, 1}, {0, 1, 2}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(cubic_segment(0, 0, 0, 1, 0, 0), std::invalid_argument);
  EXPECT_THROW(cubic_spline({0}, {0}, {0}), std::invalid_argument);
}

}  // namespace
}  // namespace eom
