// Tests the impact map's partials against five-point differences of
// compute_impact (along integrate()'s tangents for q): the seed's biped
// striking with foot 2, random fixed and floating trees with point contacts,
// and floating solo12 landing on two and four feet; plastic and with
// restitution; the impulse's partials the same way.
#include <gtest/gtest.h>

#include "eom/files/load_model.hpp"
#include "support/contact_models.hpp"
#include "support/finite_differences.hpp"

namespace eom {
namespace {

using test::relative_error;

// false when the contact set loses rank at this state (compute_impact refuses it)
bool expect_impact_partials_match(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  ContactSet closed, double e, const std::string& what) {
  Data data(model), scratch(model);
  try {
    compute_impact_derivatives(model, data, q, qd, closed, {e});
  } catch (const ArgumentError&) {
    return false;
  }
  const Eigen::VectorXd qd_plus = data.qd_plus;
  EXPECT_TRUE(qd_plus.isApprox(compute_impact(model, scratch, q, qd, closed, {e}), 1e-12)) << what;
  const auto impact_at = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    return compute_impact(model, scratch, x, xd, closed, {e});
  };
  const test::TangentDifferences d = test::tangent_differences(model, q, qd, impact_at);
  const Eigen::MatrixXd &fq = d.dq, &fv = d.dv;
  EXPECT_LT(relative_error(data.dqd_plus_dq, fq), 1e-6) << what << " dqd+/dq";
  EXPECT_LT(relative_error(data.dqd_plus_dqd_minus, fv), 1e-8) << what << " dqd+/dqd-";
  EXPECT_GT(fq.cwiseAbs().maxCoeff(), 1e-3) << what << ": a state where the map depends on q";
  // and the impulse's: what a gait optimiser's friction rows on the impact need
  const auto impulse_at = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) -> Eigen::VectorXd {
    compute_impact(model, scratch, x, xd, closed, {e});
    return scratch.contact_impulse;
  };
  const test::TangentDifferences di = test::tangent_differences(model, q, qd, impulse_at);
  EXPECT_LT(relative_error(data.dimpulse_dq, di.dq), 1e-6) << what << " dLambda/dq";
  EXPECT_LT(relative_error(data.dimpulse_dqd_minus, di.dv), 1e-8) << what << " dLambda/dqd-";
  return true;
}

TEST(ImpactDerivatives, SeedBipedFootStrike) {
  const Model model = load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  std::mt19937 rng(21);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    for (const double e : {0.0, 0.5}) {
      EXPECT_TRUE(expect_impact_partials_match(model, q, qd, model.contacts({"foot2"}), e, "biped foot2"));
      EXPECT_TRUE(expect_impact_partials_match(model, q, qd, model.contacts({"foot1", "foot2"}), e, "biped both feet"));
    }
  }
}

TEST(ImpactDerivatives, RandomTreesWithPointContacts) {
  std::mt19937 rng(22);
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const test::TreeWithContacts tree = test::random_tree_with_contacts(rng, trial);
    const Model& model = tree.model;
    if (model.nv == 0) continue;
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    const std::string& what = tree.name;
    if (expect_impact_partials_match(model, q, qd, model.contacts({"c0"}), 0.3, what + ", one contact")) ++checked;
    if (tree.distinct && expect_impact_partials_match(model, q, qd, model.contacts({"c0", "c1"}), 0.0, what + ", two")) ++checked;
  }
  EXPECT_GE(checked, 10);  // most sets have full rank
}

TEST(ImpactDerivatives, Solo12LandsOnTwoAndFourFeet) {
  const std::optional<Model> solo12 = test::solo12_on_its_feet();
  if (!solo12) GTEST_SKIP() << "no " << test::robots_dir() << "/solo12.urdf (the shared robots live in ../shared/robots)";
  const Model& model = *solo12;
  std::mt19937 rng(23);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    EXPECT_TRUE(expect_impact_partials_match(model, q, qd, model.contacts({"FL_FOOT", "HR_FOOT"}), 0.0, "solo12 two feet"));
    EXPECT_TRUE(expect_impact_partials_match(model, q, qd, model.contacts({"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}),
                                             0.2, "solo12 four feet"));
  }
}

}  // namespace
}  // namespace eom
