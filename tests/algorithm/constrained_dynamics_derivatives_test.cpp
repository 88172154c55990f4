// Tests the constrained dynamics' partials (accelerations and contact forces
// with contacts held) and the contact rows' acceleration partials against
// five-point differences of compute_constrained_dynamics_tau and
// compute_contact_kinematics (along integrate()'s tangents for q): the seed's
// biped on one and two feet, random fixed and floating trees with point
// contacts, floating solo12 on two and four feet; with and without Baumgarte
// stabilisation.
#include <gtest/gtest.h>

#include "eom/files/load_model.hpp"
#include "support/contact_models.hpp"
#include "support/finite_differences.hpp"

namespace eom {
namespace {

using test::relative_error;
using Partials = test::TangentDifferences;

// false when the contact set loses rank at this state (the dynamics refuse it)
bool expect_constrained_partials_match(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& tau, ContactSet held, const ConstraintOptions& options,
                                       const std::string& what) {
  Data data(model), scratch(model);
  // anchors a little off the points, so that the position term acts
  compute_contact_kinematics(model, data, q, qd);
  anchor_contacts(model, data);
  data.contact_anchor_W.array() += 0.01;
  scratch.contact_anchor_W = data.contact_anchor_W;
  try {
    compute_constrained_dynamics_derivatives(model, data, q, qd, tau, held, options);
  } catch (const ArgumentError&) {
    return false;
  }
  const Eigen::VectorXd qdd = data.qdd, lambda = data.contact_force;
  EXPECT_TRUE(qdd.isApprox(compute_constrained_dynamics_tau(model, scratch, q, qd, tau, held, options), 1e-12)) << what;
  // the rows' acceleration at this qdd, and the velocity J qd
  const auto rows_acceleration = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    compute_contact_kinematics(model, scratch, x, xd);
    return scratch.contact_J * qdd + scratch.contact_Jdqd;
  };
  const auto rows_velocity = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    compute_contact_kinematics(model, scratch, x, xd);
    return scratch.contact_J * xd;
  };
  // only the held contacts' rows are written
  Eigen::VectorXd held_rows = Eigen::VectorXd::Zero(model.ncontact_row);
  for (int c = 0; c < model.ncontact; ++c) {
    if (held.contains(c)) held_rows.segment(model.contact_row[c], contact_dim(model.contact_type[c])).setOnes();
  }
  const Partials a = test::tangent_differences(model, q, qd, rows_acceleration);
  const Partials v = test::tangent_differences(model, q, qd, rows_velocity);
  const auto on_held = [&](const Eigen::MatrixXd& m) -> Eigen::MatrixXd { return held_rows.asDiagonal() * m; };
  EXPECT_LT(relative_error(on_held(data.contact_da_dq), on_held(a.dq)), 1e-6) << what << " d(J qdd + dJ/dt qd)/dq";
  EXPECT_LT(relative_error(on_held(data.contact_da_dv), on_held(a.dv)), 1e-6) << what << " d(J qdd + dJ/dt qd)/dqd";
  EXPECT_LT(relative_error(on_held(data.contact_dJu_dq), on_held(v.dq)), 1e-6) << what << " d(J qd)/dq";

  const auto acceleration = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return compute_constrained_dynamics_tau(model, scratch, x, xd, tau, held, options);
  };
  const auto force = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    compute_constrained_dynamics_tau(model, scratch, x, xd, tau, held, options);
    return scratch.contact_force;
  };
  const Partials fq = test::tangent_differences(model, q, qd, acceleration);
  const Partials fl = test::tangent_differences(model, q, qd, force);
  EXPECT_LT(relative_error(data.dqdd_dq, fq.dq), 1e-6) << what << " dqdd/dq";
  EXPECT_LT(relative_error(data.dqdd_dv, fq.dv), 1e-6) << what << " dqdd/dqd";
  EXPECT_LT(relative_error(data.dlambda_dq, fl.dq), 1e-6) << what << " dlambda/dq";
  EXPECT_LT(relative_error(data.dlambda_dv, fl.dv), 1e-6) << what << " dlambda/dqd";
  EXPECT_GT(fq.dq.cwiseAbs().maxCoeff(), 1e-3) << what << ": a state where the accelerations depend on q";
  EXPECT_GT(fl.dq.cwiseAbs().maxCoeff(), 1e-3) << what << ": a state where the forces depend on q";
  // the dynamics are affine in tau: the partials by tau are the response to a unit force
  Eigen::MatrixXd qdd_tau(model.nv, model.nv), lambda_tau(model.ncontact_row, model.nv);
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd pushed = tau + Eigen::VectorXd::Unit(model.nv, k);
    qdd_tau.col(k) = compute_constrained_dynamics_tau(model, scratch, q, qd, pushed, held, options) - qdd;
    lambda_tau.col(k) = scratch.contact_force - lambda;
  }
  EXPECT_LT(relative_error(data.dqdd_dtau, qdd_tau), 1e-8) << what << " dqdd/dtau";
  EXPECT_LT(relative_error(data.dlambda_dtau, lambda_tau), 1e-8) << what << " dlambda/dtau";
  return true;
}

const ConstraintOptions kHeld{}, kBaumgarte{100.0, 20.0};

TEST(ConstrainedDynamicsDerivatives, SeedBipedOnOneAndTwoFeet) {
  const Model model = load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  std::mt19937 rng(31);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    const Eigen::VectorXd tau = test::random_vector(rng, model.nv, 5.0);
    for (const ConstraintOptions& options : {kHeld, kBaumgarte}) {
      EXPECT_TRUE(expect_constrained_partials_match(model, q, qd, tau, model.contacts({"foot1"}), options, "biped foot1"));
      EXPECT_TRUE(
          expect_constrained_partials_match(model, q, qd, tau, model.contacts({"foot1", "foot2"}), options, "biped both feet"));
    }
  }
}

TEST(ConstrainedDynamicsDerivatives, WrongSizesNameThisFunction) {
  const Model model = load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  Data data(model);
  const Eigen::VectorXd q = neutral_configuration(model), v = Eigen::VectorXd::Zero(model.nv);
  const Eigen::VectorXd short_tau = Eigen::VectorXd::Zero(model.nv - 1);
  try {
    compute_constrained_dynamics_derivatives(model, data, q, v, short_tau, model.contacts({"foot1"}), kHeld);
    ADD_FAILURE() << "a short tau was accepted";
  } catch (const ArgumentError& e) {
    EXPECT_EQ(std::string(e.what()), "compute_constrained_dynamics_derivatives: tau has 4 entries, model.nv is 5");
  }
}

TEST(ConstrainedDynamicsDerivatives, RandomTreesWithPointContacts) {
  std::mt19937 rng(32);
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const test::TreeWithContacts tree = test::random_tree_with_contacts(rng, trial);
    const Model& model = tree.model;
    if (model.nv == 0) continue;
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    const Eigen::VectorXd tau = test::random_vector(rng, model.nv, 2.0);
    const std::string& what = tree.name;
    if (expect_constrained_partials_match(model, q, qd, tau, model.contacts({"c0"}), kBaumgarte, what + ", one contact")) {
      ++checked;
    }
    if (tree.distinct && expect_constrained_partials_match(model, q, qd, tau, model.contacts({"c0", "c1"}), kHeld, what + ", two")) {
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);  // most sets have full rank
}

TEST(ConstrainedDynamicsDerivatives, Solo12StandsOnTwoAndFourFeet) {
  const std::optional<Model> solo12 = test::solo12_on_its_feet();
  if (!solo12) GTEST_SKIP() << "no " << test::robots_dir() << "/solo12.urdf (the shared robots live in ../shared/robots)";
  const Model& model = *solo12;
  std::mt19937 rng(33);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    Eigen::VectorXd tau = test::random_vector(rng, model.nv, 2.0);
    tau.head(6).setZero();  // the base is not actuated
    EXPECT_TRUE(expect_constrained_partials_match(model, q, qd, tau, model.contacts({"FL_FOOT", "HR_FOOT"}), kBaumgarte,
                                                  "solo12 two feet"));
    EXPECT_TRUE(expect_constrained_partials_match(model, q, qd, tau,
                                                  model.contacts({"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}), kHeld,
                                                  "solo12 four feet"));
  }
}

}  // namespace
}  // namespace eom
