// Tests jacobian.hpp: Jacobian columns equal finite differences of positions
// and orientations, and J qd equals the velocities of compute_velocities.
#include <gtest/gtest.h>

#include "eom/eom.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

// Angular velocity from dR/dt: [w]x = Rdot R^T
Eigen::Vector3d unskew(const Eigen::Matrix3d& W) {
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

TEST(Jacobian, ColumnsAreFiniteDifferences) {
  for (int nlink = 1; nlink <= 12; ++nlink) {
    const unsigned seed = 77u + static_cast<unsigned>(nlink);
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const Model model = test::random_model(rng, nlink);
    if (model.nv == 0) continue;
    Data data(model), probe(model);
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
    const double h = 1e-6;
    for (int link = 0; link < model.nlink; ++link) {
      const Eigen::MatrixXd Jc = compute_com_jacobian(model, data, q, link);
      const Eigen::MatrixXd Jo = compute_link_jacobian(model, data, q, link);
      for (int k = 0; k < model.nq; ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        compute_forward_kinematics(model, probe, qp);
        const Eigen::Vector3d cp = probe.link_com_W[link], op = probe.link_p_WL[link];
        const Eigen::Matrix3d Rp = probe.link_R_WL[link];
        compute_forward_kinematics(model, probe, qm);
        const Eigen::Vector3d cm = probe.link_com_W[link], om = probe.link_p_WL[link];
        const Eigen::Matrix3d Rm = probe.link_R_WL[link];
        compute_forward_kinematics(model, probe, q);
        const Eigen::Vector3d w = unskew((Rp - Rm) / (2 * h) * probe.link_R_WL[link].transpose());
        EXPECT_MATRIX_NEAR(Eigen::Vector3d(Jc.col(k).head<3>()), Eigen::Vector3d((cp - cm) / (2 * h)), 1e-7);
        EXPECT_MATRIX_NEAR(Eigen::Vector3d(Jo.col(k).head<3>()), Eigen::Vector3d((op - om) / (2 * h)), 1e-7);
        EXPECT_MATRIX_NEAR(Eigen::Vector3d(Jc.col(k).tail<3>()), w, 1e-7);
      }
    }
  }
}

TEST(Jacobian, TimesQdIsVelocity) {
  std::mt19937 rng(5);
  const Model model = test::random_model(rng, 9);
  Data data(model);
  const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
  compute_velocities(model, data, q, qd);
  const std::vector<Eigen::Vector3d> com_vel(data.link_com_vel_W.begin(), data.link_com_vel_W.end());
  const std::vector<Vec6<double>> twist(data.link_v_W.begin(), data.link_v_W.end());
  for (int link = 0; link < model.nlink; ++link) {
    const Eigen::VectorXd v = compute_com_jacobian(model, data, q, link) * qd;
    EXPECT_MATRIX_NEAR(Eigen::Vector3d(v.head<3>()), com_vel[link], 1e-12);
    EXPECT_MATRIX_NEAR(Eigen::Vector3d(v.tail<3>()), Eigen::Vector3d(twist[link].tail<3>()), 1e-12);
  }
}

TEST(Jacobian, RejectsABadLinkIndex) {
  std::mt19937 rng(5);
  const Model model = test::random_model(rng, 3);
  Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  EXPECT_THROW(compute_com_jacobian(model, data, q, 3), ArgumentError);
  EXPECT_THROW(compute_com_jacobian(model, data, q, -1), ArgumentError);
}

}  // namespace
}  // namespace eom
