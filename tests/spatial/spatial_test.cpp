// Tests spatial/: rotations, cross operators and spatial inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <limits>
#include <random>
#include <vector>

#include "eom/spatial/body_inertia.hpp"
#include "eom/spatial/coriolis_factor.hpp"
#include "eom/spatial/sin_cos.hpp"
#include "eom/spatial/spatial.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

Vec6<double> random6(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec6<double> v;
  for (int k = 0; k < 6; ++k) v[k] = u(rng);
  return v;
}

TEST(Rotation, AxisAngleQuarterTurnAboutZ) {
  const Mat3<double> R = axis_angle_rotation<double>(Vec3<double>::UnitZ(), std::numbers::pi / 2);
  EXPECT_MATRIX_NEAR(R * Vec3<double>::UnitX(), Vec3<double>::UnitY(), 1e-15);
}

TEST(Rotation, ClockwiseAxisGivesSeedLinkDirection) {
  // about -z, angle theta takes +y to (sin theta, cos theta): the seed's convention
  const double theta = 0.7;
  const Mat3<double> R = axis_angle_rotation<double>(-Vec3<double>::UnitZ(), theta);
  EXPECT_MATRIX_NEAR(R * Vec3<double>::UnitY(), Vec3<double>(std::sin(theta), std::cos(theta), 0), 1e-15);
}

TEST(Rotation, UnitAxisTurnIsRodrigues) {
  // forward kinematics' fast path for joints about +-x, +-y, +-z equals R * Rodrigues
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3, 3);
  const Mat3<double> R = rpy_rotation(0.3, -0.5, 1.1);
  for (int unit = 0; unit < 6; ++unit) {
    const Vec3<double> axis = (unit < 3 ? 1.0 : -1.0) * Vec3<double>::Unit(unit % 3);
    EXPECT_EQ(unit_axis(axis), unit);
    for (int t = 0; t < 5; ++t) {
      const double theta = u(rng);
      Mat3<double> out;
      rotate_about_unit_axis(R, unit, std::cos(theta), std::sin(theta), out);
      EXPECT_MATRIX_NEAR(out, Mat3<double>(R * axis_angle_rotation(axis, theta)), 1e-15);
    }
  }
  EXPECT_EQ(unit_axis(Vec3<double>(0, 0.6, 0.8)), -1);
  EXPECT_EQ(unit_axis(Vec3<double>(1e-12, 0, 1)), -1);
  // an exporter's cos(pi/2) is round-off: the fast path equals Rodrigues about the axis as written
  for (const Vec3<double>& written : {Vec3<double>(0, -1, 6.12323e-17), Vec3<double>(1.22465e-16, 0, -1)}) {
    const int unit = unit_axis(written);
    ASSERT_GE(unit, 0);
    Mat3<double> out;
    rotate_about_unit_axis(R, unit, std::cos(1.3), std::sin(1.3), out);
    EXPECT_MATRIX_NEAR(out, Mat3<double>(R * axis_angle_rotation(written, 1.3)), 1e-15);
  }
  Mat3<double> A = Mat3<double>::NullaryExpr([&] { return u(rng); });
  const Mat3<double> I = A * A.transpose();
  EXPECT_MATRIX_NEAR(rotate_symmetric(R, I), Mat3<double>(R * I * R.transpose()), 1e-14);
}

TEST(Rotation, RpyIsZYXFixedAxes) {
  const double r = 0.3, p = -0.5, y = 1.1;
  const Mat3<double> expected = axis_angle_rotation<double>(Vec3<double>::UnitZ(), y) *
                                axis_angle_rotation<double>(Vec3<double>::UnitY(), p) *
                                axis_angle_rotation<double>(Vec3<double>::UnitX(), r);
  EXPECT_MATRIX_NEAR(rpy_rotation(r, p, y), expected, 1e-15);
}

TEST(Spatial, CrossMatricesMatchFunctions) {
  std::mt19937 rng(2);
  for (int t = 0; t < 10; ++t) {
    const Vec6<double> a = random6(rng), b = random6(rng);
    EXPECT_MATRIX_NEAR(motion_cross_matrix(a) * b, motion_cross(a, b), 1e-14);
    EXPECT_MATRIX_NEAR(force_cross_matrix(a) * b, force_cross(a, b), 1e-14);
    EXPECT_MATRIX_NEAR(force_cross_matrix(a), Mat6<double>(-motion_cross_matrix(a).transpose()), 0.0);
    // f xbar* m = m x* f, and xbar* is skew
    EXPECT_MATRIX_NEAR(force_cross_bar_matrix(b) * a, force_cross(a, b), 1e-14);
    EXPECT_MATRIX_NEAR(force_cross_bar_matrix(b), Mat6<double>(-force_cross_bar_matrix(b).transpose()), 0.0);
  }
}

TEST(Spatial, InertiaGivesMomentumAndEnergy) {
  // a body of mass m at c spinning with w, origin velocity v: h = m (v + w x c)
  const double m = 2.5;
  const Vec3<double> c(0.1, -0.2, 0.3), v(1, 2, 3), w(-0.5, 0.4, 0.2);
  Mat3<double> Ic;
  Ic << 0.3, 0.01, 0.02, 0.01, 0.4, 0.03, 0.02, 0.03, 0.5;
  Vec6<double> twist;
  twist << v, w;
  const Vec6<double> momentum = spatial_inertia(m, c, Ic) * twist;
  const Vec3<double> vc = v + w.cross(c);
  EXPECT_MATRIX_NEAR(momentum.head<3>(), Vec3<double>(m * vc), 1e-14);
  EXPECT_MATRIX_NEAR(momentum.tail<3>(), Vec3<double>(Ic * w + c.cross(m * vc)), 1e-14);
  EXPECT_NEAR(0.5 * twist.dot(momentum), 0.5 * m * vc.squaredNorm() + 0.5 * w.dot(Ic * w), 1e-14);
}

TEST(Spatial, CompactCoriolisFactorIsTheSixBySixOne) {
  // B(I, v) = 1/2 (v x* I - I v x + (I v) xbar*) (Echeandia and Wensing 2021, eq. 17), in 12 numbers
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    Mat3<double> A = Mat3<double>::NullaryExpr([&] { return u(rng); });
    const BodyInertia<double> I = BodyInertia<double>::from_com(
        1 + u(rng), Vec3<double>(u(rng), u(rng), u(rng)), Mat3<double>(A * A.transpose()));
    const Vec6<double> v = random6(rng), m = random6(rng);
    const Mat6<double> Im = I.matrix();
    const Mat6<double> B6 =
        (force_cross_matrix(v) * Im - Im * motion_cross_matrix(v) + force_cross_bar_matrix<double>(I.apply(v))) / 2;
    const CoriolisFactor<double> B = CoriolisFactor<double>::of(I, v);
    EXPECT_MATRIX_NEAR(B.matrix(), B6, 1e-14);
    EXPECT_MATRIX_NEAR(B.apply(m), Vec6<double>(B6 * m), 1e-14);
    EXPECT_MATRIX_NEAR(B.apply_transpose(m), Vec6<double>(B6.transpose() * m), 1e-14);
    // B + B^T = dI/dt = v x* I - I v x, and B v = v x* I v
    EXPECT_MATRIX_NEAR(Mat6<double>(B6 + B6.transpose()), Mat6<double>(force_cross_matrix(v) * Im - Im * motion_cross_matrix(v)),
                       1e-14);
    EXPECT_MATRIX_NEAR(B.apply(v), force_cross<double>(v, I.apply(v)), 1e-14);
    // sums keep the form
    CoriolisFactor<double> sum = B;
    sum += CoriolisFactor<double>::of(I, m);
    EXPECT_MATRIX_NEAR(sum.matrix(), Mat6<double>(B6 + CoriolisFactor<double>::of(I, m).matrix()), 1e-14);
  }
}

TEST(Spatial, RotatedInertiaInOnePassEqualsRotateThenShift) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    const Mat3<double> A = Mat3<double>::NullaryExpr([&] { return u(rng); });
    const Mat3<double> Ic = A * A.transpose();
    const Mat3<double> R = rpy_rotation(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Vec3<double> c(u(rng), u(rng), u(rng));
    const double m = 1 + u(rng);
    const BodyInertia<double> fused = BodyInertia<double>::from_com(m, c, R, Ic);
    const BodyInertia<double> steps = BodyInertia<double>::from_com(m, c, Mat3<double>(R * Ic * R.transpose()));
    EXPECT_MATRIX_NEAR(fused.matrix(), steps.matrix(), 1e-14);
    EXPECT_MATRIX_NEAR(fused.rotational, Mat3<double>(fused.rotational.transpose()), 0.0);
  }
}

TEST(Spatial, VectorSinCosEqualsLibm) {
  // SLEEF's 1-ulp sincos against glibc's, over the joint angles' range and beyond,
  // odd and even counts (an odd count's last angle goes to libm)
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int n : {1, 2, 7, 64}) {
    std::vector<double> x(static_cast<std::size_t>(n)), s(x.size()), c(x.size());
    for (double& v : x) v = u(rng);
    x[0] = n == 64 ? 1e6 + 0.25 : x[0];
    if (n >= 7) x[1] = 0.0, x[2] = -0.0, x[3] = std::numbers::pi / 2, x[4] = -std::numbers::pi;
    s = x;
    sin_cos_in_place(s.data(), c.data(), n);
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_NEAR(s[k], std::sin(x[k]), 2.3e-16) << "x = " << x[k];
      EXPECT_NEAR(c[k], std::cos(x[k]), 2.3e-16) << "x = " << x[k];
    }
    if (n >= 7) {
      EXPECT_EQ(s[1], 0.0);
      EXPECT_EQ(c[1], 1.0);
      EXPECT_TRUE(std::signbit(s[2]));  // sin(-0) = -0
    }
  }
  // not-a-number stays so (the callers check their inputs; this must not hide one)
  double s2[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}, c2[2];
  sin_cos_in_place(s2, c2, 2);
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(std::isnan(s2[k]) && std::isnan(c2[k]));
}

}  // namespace
}  // namespace eom
