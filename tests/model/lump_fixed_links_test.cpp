// lump_fixed_links: the merged model has only moving links, the same D, C,
// C qd, G, inverse and forward dynamics as the original on random fixed and
// floating trees and on every shared robot, and its frames sit where the
// original links were.
#include <gtest/gtest.h>

#include <filesystem>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"

namespace eom {
namespace {

void expect_same_dynamics(const Model& full, std::mt19937& rng) {
  const Model lumped = lump_fixed_links(full);
  for (int i = 0; i < lumped.nlink; ++i) EXPECT_NE(lumped.joint_type[i], JointType::kFixed);
  ASSERT_EQ(lumped.frame_name.size(), static_cast<std::size_t>(full.nlink));
  Data a(full), b(lumped);
  for (int s = 0; s < 3; ++s) {
    const Eigen::VectorXd q = test::random_configuration(rng, full, 2.0);
    const Eigen::VectorXd v = test::random_vector(rng, full.nv), acc = test::random_vector(rng, full.nv);
    const double tol = 1e-11 * (1 + compute_mass_matrix(full, a, q).cwiseAbs().maxCoeff());
    EXPECT_MATRIX_NEAR(compute_mass_matrix(lumped, b, q), compute_mass_matrix(full, a, q), tol);
    EXPECT_MATRIX_NEAR(compute_coriolis_matrix(lumped, b, q, v), compute_coriolis_matrix(full, a, q, v), 10 * tol);
    EXPECT_MATRIX_NEAR(compute_coriolis_vector(lumped, b, q, v), compute_coriolis_vector(full, a, q, v), 10 * tol);
    EXPECT_MATRIX_NEAR(compute_gravity(lumped, b, q), compute_gravity(full, a, q), 100 * tol);
    EXPECT_MATRIX_NEAR(compute_inverse_dynamics(lumped, b, q, v, acc), compute_inverse_dynamics(full, a, q, v, acc), 100 * tol);
    EXPECT_MATRIX_NEAR(compute_forward_dynamics_tau(lumped, b, q, v, acc), compute_forward_dynamics_tau(full, a, q, v, acc), 1e-7);
    EXPECT_NEAR(compute_kinetic_energy(lumped, b, q, v), compute_kinetic_energy(full, a, q, v), 1e-10);
    // every original link is a frame of the lumped model, at the same pose
    compute_forward_kinematics(full, a, q);
    compute_forward_kinematics(lumped, b, q);
    for (int i = 0; i < full.nlink; ++i) {
      const int f = lumped.frame_index(full.link_name[i]);
      ASSERT_GE(f, 0);
      const Transform<double> X = frame_pose(lumped, b, f);
      EXPECT_MATRIX_NEAR(X.R, a.link_R_WL[i], 1e-12);
      EXPECT_MATRIX_NEAR(X.p, a.link_p_WL[i], 1e-12);
      const Mat6X<double> J = compute_link_jacobian(full, a, q, i);
      EXPECT_MATRIX_NEAR(compute_frame_jacobian(lumped, b, q, f), J, 1e-12);
    }
  }
}

TEST(LumpFixedLinks, RandomTreesKeepTheirDynamics) {
  for (int nlink = 1; nlink <= 12; ++nlink) {
    std::mt19937 rng(500 + nlink);
    SCOPED_TRACE("nlink " + std::to_string(nlink));
    const Model fixed = test::random_model(rng, nlink);
    if (fixed.nv > 0) expect_same_dynamics(fixed, rng);
    expect_same_dynamics(test::random_floating_model(rng, nlink), rng);
  }
}

TEST(LumpFixedLinks, SharedRobotsKeepTheirDynamics) {
  for (const test::Robot& robot : test::shared_robots()) {
    const std::string path = test::robots_dir() + "/" + robot.file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "robot file not found: " << path << " (set EOM_ROBOTS_DIR)";
    SCOPED_TRACE(robot.file);
    ModelSpec spec = read_model_spec(path);
    std::mt19937 rng(3);
    expect_same_dynamics(build_model(spec), rng);
    add_floating_base(spec);
    expect_same_dynamics(build_model(spec), rng);
  }
}

TEST(LumpFixedLinks, IcubLosesItsFixedLinks) {
  const std::string path = test::robots_dir() + "/icub.urdf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "robot file not found: " << path;
  ModelSpec spec = read_model_spec(path);
  add_floating_base(spec);
  const Model full = build_model(spec);
  const Model lumped = lump_fixed_links(full);
  EXPECT_EQ(full.nlink, 56);
  EXPECT_EQ(lumped.nlink, 30);  // the base and 29 joints
  EXPECT_NEAR(lumped.total_mass(), full.total_mass(), 1e-12);
}

}  // namespace
}  // namespace eom
