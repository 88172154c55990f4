// Tests spatial/inertia.hpp: seed 002 problem 1, solids against volume
// integrals, the inverse transform, composite bodies.
#include <gtest/gtest.h>

#include <random>

#include "eom/model/inertia_check.hpp"
#include "eom/spatial/inertia.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

TEST(Inertia, SeedBoxAndFrameChange) {
  // seed 002 1(b), 1(c): box 4 x 6 x 2, 12 kg; A_T_C rotates 45 deg about z, p = (1, 1, 2)
  const Mat3<double> I_C = box_inertia<double>(12, 4, 6, 2);
  EXPECT_MATRIX_NEAR(I_C, Mat3<double>(Vec3<double>(40, 20, 52).asDiagonal()), 1e-12);
  const Mat3<double> R = axis_angle_rotation<double>(Vec3<double>::UnitZ(), M_PI / 4);
  const Vec3<double> p(1, 1, 2);
  Mat3<double> rotated_expected, parallel_expected, expected;
  rotated_expected << 30, 10, 0, 10, 30, 0, 0, 0, 52;
  parallel_expected << 5, -1, -2, -1, 5, -2, -2, -2, 2;
  expected << 90, -2, -24, -2, 90, -24, -24, -24, 76;
  EXPECT_MATRIX_NEAR(Mat3<double>(R * I_C * R.transpose()), rotated_expected, 1e-12);
  EXPECT_MATRIX_NEAR(parallel_axis_term<double>(1, p), parallel_expected, 1e-12);
  EXPECT_MATRIX_NEAR(inertia_in_frame<double>(12, I_C, R, p), expected, 1e-12);
  // and back
  EXPECT_MATRIX_NEAR(inertia_at_com<double>(12, expected, R, p), I_C, 1e-12);
}

// Monte Carlo volume integral of a solid given by an inside test, about its centre.
Mat3<double> integrate(double mass, const Vec3<double>& half, bool (*inside)(const Vec3<double>&, const Vec3<double>&)) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Mat3<double> I = Mat3<double>::Zero();
  int n = 0;
  for (int s = 0; s < 400000; ++s) {
    const Vec3<double> x(u(rng) * half[0], u(rng) * half[1], u(rng) * half[2]);
    if (!inside(x, half)) continue;
    ++n;
    I += x.dot(x) * Mat3<double>::Identity() - x * x.transpose();
  }
  return mass * I / n;
}

TEST(Inertia, SolidsMatchVolumeIntegrals) {
  const auto box = [](const Vec3<double>&, const Vec3<double>&) { return true; };
  EXPECT_MATRIX_NEAR(integrate(3, {0.5, 1.0, 1.5}, box), box_inertia<double>(3, 1, 2, 3), 0.02);
  const auto cylinder = [](const Vec3<double>& x, const Vec3<double>& h) { return x[0] * x[0] + x[1] * x[1] <= h[0] * h[0]; };
  EXPECT_MATRIX_NEAR(integrate(2, {0.4, 0.4, 1.0}, cylinder), cylinder_inertia<double>(2, 0.4, 2.0, 2), 0.01);
  const auto sphere = [](const Vec3<double>& x, const Vec3<double>& h) { return x.norm() <= h[0]; };
  EXPECT_MATRIX_NEAR(integrate(5, {0.7, 0.7, 0.7}, sphere), sphere_inertia<double>(5, 0.7), 0.01);
}

TEST(Inertia, CompositeEqualsParallelAxesSum) {
  // two point masses 1 kg at x = +-1: about the middle, Iyy = Izz = 2
  const MassProperties<double> a{1, {1, 0, 0}, Mat3<double>::Zero()}, b{1, {-1, 0, 0}, Mat3<double>::Zero()};
  const MassProperties<double> c = composite<double>({a, b});
  EXPECT_DOUBLE_EQ(c.mass, 2);
  EXPECT_MATRIX_NEAR(c.com, Vec3<double>::Zero(), 1e-15);
  EXPECT_MATRIX_NEAR(c.inertia, Mat3<double>(Vec3<double>(0, 2, 2).asDiagonal()), 1e-15);
  // a box cut in two halves along x gives the whole box back
  const MassProperties<double> left{6, {-1, 0, 0}, box_inertia<double>(6, 2, 6, 2)},
      right{6, {1, 0, 0}, box_inertia<double>(6, 2, 6, 2)};
  EXPECT_MATRIX_NEAR(composite<double>({left, right}).inertia, box_inertia<double>(12, 4, 6, 2), 1e-12);
}

TEST(Inertia, FrameChangesKeepTensorsPhysical) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int t = 0; t < 20; ++t) {
    const Mat3<double> R = rpy_rotation(u(rng), u(rng), u(rng));
    const Vec3<double> p(u(rng), u(rng), u(rng));
    const Mat3<double> I = inertia_in_frame<double>(2, box_inertia<double>(2, 1, 2, 3), R, p);
    EXPECT_EQ(inertia_problem(I), "");
    EXPECT_MATRIX_NEAR(inertia_at_com<double>(2, I, R, p), box_inertia<double>(2, 1, 2, 3), 1e-12);
  }
}

}  // namespace
}  // namespace eom
