// The free-flyer joint and its configuration space, on random floating trees:
// integrate/difference are inverse, link velocities are the time derivative
// of link poses along integrate (which pins the velocity convention: base
// linear and angular velocity in the base frame), and the dynamics identities
// hold with nq = nv + 1: D SPD, T = 1/2 v^T D v, G = dU along each velocity,
// Ddot - 2C skew, C v = RNEA(q, v, 0) - G, D a + C v + G = RNEA, FD o ID = id.
#include <gtest/gtest.h>


#include "eom/algorithm/eigenvalues.hpp"
#include "eom/eom.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

template <typename Check>
void for_floating_trees(Check check) {
  for (int nlink = 1; nlink <= 10; ++nlink) {
    for (int t = 0; t < 3; ++t) {
      const unsigned seed = 7000u + 10u * static_cast<unsigned>(nlink) + static_cast<unsigned>(t);
      SCOPED_TRACE("floating tree: nlink " + std::to_string(nlink) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      const Model model = test::random_floating_model(rng, nlink);
      ASSERT_EQ(model.nq, model.nv + 1);
      ASSERT_EQ(model.joint_type[0], JointType::kFree);
      const Eigen::VectorXd q = test::random_configuration(rng, model);
      const Eigen::VectorXd v = test::random_vector(rng, model.nv, 2.0);
      const Eigen::VectorXd a = test::random_vector(rng, model.nv, 2.0);
      check(model, q, v, a);
    }
  }
}

using test::scale;

TEST(FloatingBase, CoordinateNamesFollowPinocchio) {
  std::mt19937 rng(1);
  const Model model = test::random_floating_model(rng, 3);
  const std::vector<std::string> first(model.coordinate_name.begin(), model.coordinate_name.begin() + 7);
  EXPECT_EQ(first, (std::vector<std::string>{"base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw"}));
  const std::vector<std::string> vfirst(model.velocity_name.begin(), model.velocity_name.begin() + 6);
  EXPECT_EQ(vfirst, (std::vector<std::string>{"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"}));
  EXPECT_EQ(model.input_matrix.rows(), model.nv);
  EXPECT_TRUE(model.input_matrix.topRows(6).isZero());  // the base is not actuated
}

TEST(FloatingBase, IntegrateAndDifferenceAreInverse) {
  for_floating_trees([](const Model& model, const auto& q, const auto& v, const auto&) {
    const Eigen::VectorXd q1 = integrate(model, q, v, 0.7);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    EXPECT_MATRIX_NEAR(difference(model, q, q1), Eigen::VectorXd(0.7 * v), 1e-10);
    EXPECT_MATRIX_NEAR(integrate(model, q, difference(model, q, q1), 1.0), q1, 1e-10);
    EXPECT_MATRIX_NEAR(difference(model, q, q), Eigen::VectorXd::Zero(model.nv), 1e-14);
    // tiny steps take the series branches
    const Eigen::VectorXd small = 1e-7 * v;
    EXPECT_MATRIX_NEAR(difference(model, q, integrate(model, q, small, 1.0)), small, 1e-15);
  });
}

TEST(FloatingBase, VelocitiesAreTheDerivativeOfPosesAlongIntegrate) {
  for_floating_trees([](const Model& model, const auto& q, const auto& v, const auto&) {
    Data data(model), plus(model), minus(model);
    compute_velocities(model, data, q, v);
    const double h = 1e-6;
    compute_forward_kinematics(model, plus, integrate(model, q, v, h));
    compute_forward_kinematics(model, minus, integrate(model, q, v, -h));
    for (int i = 0; i < model.nlink; ++i) {
      // d/dt p = v + w x p (twists about the world origin); d/dt R = [w] R
      const Vec3<double> w = data.link_v_W[i].tail<3>();
      const Vec3<double> pdot = data.link_v_W[i].head<3>() + w.cross(data.link_p_WL[i]);
      EXPECT_MATRIX_NEAR((plus.link_p_WL[i] - minus.link_p_WL[i]) / (2 * h), pdot, 1e-7);
      const Mat3<double> Rdot = (plus.link_R_WL[i] - minus.link_R_WL[i]) / (2 * h);
      EXPECT_MATRIX_NEAR(Rdot, Mat3<double>(skew(w) * data.link_R_WL[i]), 1e-7);
    }
    // the base: v = (R^T pdot, R^T w), both in the base frame
    const Mat3<double>& R = data.link_R_WL[0];
    EXPECT_MATRIX_NEAR(((plus.link_p_WL[0] - minus.link_p_WL[0]) / (2 * h)), Vec3<double>(R * v.template head<3>()), 1e-7);
    EXPECT_MATRIX_NEAR(data.link_v_W[0].tail<3>(), Vec3<double>(R * v.template segment<3>(3)), 1e-12);
  });
}

TEST(FloatingBase, MassMatrixIsSymmetricPositiveDefiniteAndGivesKineticEnergy) {
  for_floating_trees([](const Model& model, const auto& q, const auto& v, const auto&) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_MATRIX_NEAR(D, D.transpose(), 0.0);
    EXPECT_GT(symmetric_eigenvalues(D)[0], 1e-9 * scale(D));
    // the base block is the total spatial inertia: its mass entries are the total mass
    EXPECT_NEAR(D(0, 0), model.total_mass(), 1e-12);
    EXPECT_NEAR(D(2, 2), model.total_mass(), 1e-12);
    const double T = compute_kinetic_energy(model, data, q, v);
    EXPECT_NEAR(T, 0.5 * v.dot(D * v), 1e-12 * (1 + T));
  });
}

TEST(FloatingBase, GravityIsTheGradientOfPotentialAlongEachVelocity) {
  for_floating_trees([](const Model& model, const auto& q, const auto&, const auto&) {
    Data data(model);
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    for (int k = 0; k < model.nv; ++k) {
      const double h = 1e-6;
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
      const double up = compute_potential_energy(model, data, integrate(model, q, e, h));
      const double down = compute_potential_energy(model, data, integrate(model, q, e, -h));
      EXPECT_NEAR((up - down) / (2 * h), G[k], 1e-6 * (1 + std::abs(G[k])));
    }
  });
}

TEST(FloatingBase, DdotMinusTwoCIsSkewSymmetric) {
  for_floating_trees([](const Model& model, const auto& q, const auto& v, const auto&) {
    Data data(model);
    const double h = 1e-6;
    const Eigen::MatrixXd Dp = compute_mass_matrix(model, data, integrate(model, q, v, h));
    const Eigen::MatrixXd Dm = compute_mass_matrix(model, data, integrate(model, q, v, -h));
    const Eigen::MatrixXd N = (Dp - Dm) / (2 * h) - 2 * compute_coriolis_matrix(model, data, q, v);
    EXPECT_MATRIX_NEAR(N, Eigen::MatrixXd(-N.transpose()), 1e-6 * scale(N));
  });
}

TEST(FloatingBase, EquationsOfMotionAgreeWithNewtonEuler) {
  for_floating_trees([](const Model& model, const auto& q, const auto& v, const auto& a) {
    Data data(model);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, v);
    const Eigen::VectorXd Cv = compute_coriolis_vector(model, data, q, v);
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(C * v), Cv, 1e-10 * scale(Cv));
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, v, a);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(D * a + Cv + G), tau, 1e-10 * scale(tau));
    const Eigen::VectorXd back = compute_forward_dynamics_tau(model, data, q, v, tau);
    EXPECT_MATRIX_NEAR(back, a, 1e-8 * scale(a));
    // the tree factorization solves like a dense one
    EXPECT_MATRIX_NEAR(back, Eigen::VectorXd(D.ldlt().solve(tau - Cv - G)), 1e-8 * scale(a));
  });
}

TEST(FloatingBase, NonUnitQuaternionsActAsTheirRotation) {
  std::mt19937 rng(5);
  const Model model = test::random_floating_model(rng, 4);
  const Eigen::VectorXd q = test::random_configuration(rng, model);
  Eigen::VectorXd scaled = q;
  scaled.segment<4>(3) *= 3.0;
  Data a(model), b(model);
  EXPECT_MATRIX_NEAR(compute_mass_matrix(model, a, q), compute_mass_matrix(model, b, scaled), 1e-12);
  EXPECT_NEAR(normalize_configuration(model, scaled), 2.0, 1e-12);
  EXPECT_MATRIX_NEAR(scaled, q, 1e-15);
}

TEST(FloatingBase, ZeroQuaternionIsAClearError) {
  std::mt19937 rng(6);
  const Model model = test::random_floating_model(rng, 2);
  Eigen::VectorXd q = neutral_configuration(model);
  EXPECT_EQ(q[6], 1.0);
  q.segment<4>(3).setZero();
  try {
    normalize_configuration(model, q);
    FAIL() << "no error";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("base_qx ... base_qw"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is zero"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eom
