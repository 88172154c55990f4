// Tests the analytic partials of inverse and forward dynamics against central
// finite differences (along integrate()'s tangent directions for q) on random
// fixed and floating trees and every shared robot, fixed and floating.
#include <gtest/gtest.h>

#include <filesystem>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "support/finite_differences.hpp"
#include "support/random_model.hpp"

namespace eom {
namespace {

// the five-point differences, into dq and dv
template <typename F>
void finite_differences(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, F f, Eigen::MatrixXd& dq,
                        Eigen::MatrixXd& dv) {
  test::TangentDifferences d = test::tangent_differences(model, q, qd, f);
  dq = std::move(d.dq);
  dv = std::move(d.dv);
}

const auto relative = test::relative_error;

void expect_partials_match(const Model& model, std::mt19937& rng, const std::string& what) {
  if (model.nv == 0) return;  // a random tree of welded links: nothing to differentiate
  Data data(model), scratch(model);
  const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd qdd = test::random_vector(rng, model.nv);
  const Eigen::VectorXd tau = test::random_vector(rng, model.nv);
  Eigen::MatrixXd fq, fv;
  // inverse dynamics
  compute_inverse_dynamics_derivatives(model, data, q, qd, qdd);
  finite_differences(model, q, qd, [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return compute_inverse_dynamics(model, scratch, x, xd, qdd);
  }, fq, fv);
  EXPECT_LT(relative(data.dtau_dq, fq), 1e-6) << what << " dtau/dq";
  EXPECT_LT(relative(data.dtau_dv, fv), 1e-6) << what << " dtau/dv";
  EXPECT_TRUE(data.tau.isApprox(compute_inverse_dynamics(model, scratch, q, qd, qdd), 1e-12)) << what;
  // gravity
  compute_gravity_derivatives(model, data, q);
  finite_differences(model, q, qd, [&](const Eigen::VectorXd& x, const Eigen::VectorXd&) -> Eigen::VectorXd {
    return compute_gravity(model, scratch, x);
  }, fq, fv);
  EXPECT_LT(relative(data.dtau_dq, fq), 1e-6) << what << " dG/dq";
  // C qd
  compute_coriolis_vector_derivatives(model, data, q, qd);
  finite_differences(model, q, qd, [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return compute_coriolis_vector(model, scratch, x, xd);
  }, fq, fv);
  EXPECT_LT(relative(data.dtau_dq, fq), 1e-6) << what << " dCqd/dq";
  EXPECT_LT(relative(data.dtau_dv, fv), 1e-6) << what << " dCqd/dv";
  // forward dynamics
  compute_forward_dynamics_derivatives(model, data, q, qd, tau);
  finite_differences(model, q, qd, [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return compute_forward_dynamics_tau(model, scratch, x, xd, tau);
  }, fq, fv);
  // compared through D: light links (a floating double pendulum) make D ill-conditioned, and
  // differences of ABA's output carry that condition number's noise; D times them does not
  const Eigen::MatrixXd D = compute_mass_matrix(model, scratch, q);
  EXPECT_LT(relative(D * data.dqdd_dq, D * fq), 1e-6) << what << " dqdd/dq";
  EXPECT_LT(relative(D * data.dqdd_dv, D * fv), 1e-6) << what << " dqdd/dv";
  EXPECT_LT(relative(data.dqdd_dtau * D, Eigen::MatrixXd::Identity(model.nv, model.nv)), 1e-9) << what << " dqdd/dtau = D^-1";
}

TEST(Derivatives, RandomTreesFixedAndFloating) {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 8; ++trial) {
    const int n = 1 + trial * 2;
    expect_partials_match(test::random_model(rng, n), rng, "fixed tree of " + std::to_string(n));
    expect_partials_match(test::random_floating_model(rng, n), rng, "floating tree of " + std::to_string(n));
  }
}

TEST(Derivatives, SharedRobotsFixedAndFloating) {
  const std::filesystem::path dir = EOM_ROBOTS_DIR;
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent (the shared robots live in ../shared/robots)";
  std::mt19937 rng(15);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".urdf") continue;
    for (const bool floating : {false, true}) {
      LoadOptions options;
      options.floating_base = floating;
      const Model model = load_urdf(entry.path().string(), options);
      expect_partials_match(model, rng, entry.path().filename().string() + (floating ? " floating" : " fixed"));
    }
  }
}

TEST(Derivatives, SeedBipedGravityPartialIsTheHessianOfU) {
  // dG/dq is symmetric: G = dU/dq, so dG/dq is U's Hessian (the biped's joints are all one-dof)
  std::mt19937 rng(16);
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Data data(model);
  compute_gravity_derivatives(model, data, test::random_configuration(rng, model));
  EXPECT_TRUE(data.dtau_dq.isApprox(data.dtau_dq.transpose(), 1e-12));
  EXPECT_GT(data.dtau_dq.norm(), 1.0);
}

}  // namespace
}  // namespace eom
