// Tests the analytic partials against forward-mode automatic differentiation:
// Eigen's AutoDiffScalar through eom's own templated kinematics and
// Newton-Euler, and through the constrained dynamics and the impact map
// (their KKT solves included), to 1e-12 (1e-10 through the KKT solves). Along q only for one-dof joints
// (AutoDiff cannot pass through integrate(), which is double-only), along qd
// for every model.
#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>  // after Eigen/Core, which it does not include

#include "eom/algorithm/detail/constrained_dynamics_impl.hpp"
#include "eom/algorithm/detail/impact_impl.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/eom.hpp"
#include "eom/model/detail/data_impl.hpp"
#include "eom/model/detail/model_impl.hpp"
#include "support/contact_models.hpp"
#include "support/random_model.hpp"

namespace eom {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
template struct ModelTpl<AD>;
template struct DataTpl<AD>;
EOM_INSTANTIATE_KINEMATICS(AD)
EOM_INSTANTIATE_RNEA(AD)
EOM_INSTANTIATE_CONTACT(AD)
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS(AD)
EOM_INSTANTIATE_IMPACT(AD)

namespace {

template <typename M>
auto cast_all(const std::vector<M>& items) {
  using Cast = Eigen::Matrix<AD, M::RowsAtCompileTime, M::ColsAtCompileTime>;
  std::vector<Cast> out;
  for (const M& m : items) out.push_back(m.template cast<AD>());
  return out;
}

ModelTpl<AD> to_autodiff(const Model& m) {
  ModelTpl<AD> a;
  a.name = m.name;
  a.nq = m.nq;
  a.nv = m.nv;
  a.nu = m.nu;
  a.nlink = m.nlink;
  a.link_name = m.link_name;
  a.link_parent = m.link_parent;
  a.joint_type = m.joint_type;
  a.joint_name = m.joint_name;
  a.joint_q_index = m.joint_q_index;
  a.joint_v_index = m.joint_v_index;
  a.body_link = m.body_link;
  for (const Transform<double>& X : m.joint_placement) a.joint_placement.push_back(X.cast<AD>());
  a.joint_axis = cast_all(m.joint_axis);
  for (const double x : m.link_mass) a.link_mass.push_back(AD(x));
  a.link_com = cast_all(m.link_com);
  a.link_inertia = cast_all(m.link_inertia);
  a.gravity = m.gravity.cast<AD>();
  a.coordinate_name = m.coordinate_name;
  a.velocity_name = m.velocity_name;
  a.input_name = m.input_name;
  a.input_matrix = m.input_matrix.cast<AD>();
  a.ncontact = m.ncontact;
  a.ncontact_row = m.ncontact_row;
  a.contact_name = m.contact_name;
  a.contact_link = m.contact_link;
  a.contact_point = cast_all(m.contact_point);
  a.contact_type = m.contact_type;
  a.contact_row = m.contact_row;
  return a;
}

// q, qd as AutoDiff variables: derivatives()[0, nv) by q (one-dof joints only), [nv, 2 nv) by qd
struct SeededState {
  VecX<AD> q, qd;
};
SeededState seeded(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = model.nv;
  SeededState s{VecX<AD>(model.nq), VecX<AD>(n)};
  for (int k = 0; k < model.nq; ++k) s.q[k] = AD(q[k], Eigen::VectorXd::Zero(2 * n));
  if (model.nq == model.nv) {
    for (int k = 0; k < n; ++k) s.q[k].derivatives()[k] = 1;
  }
  for (int k = 0; k < n; ++k) s.qd[k] = AD(qd[k], Eigen::VectorXd::Unit(2 * n, n + k));
  return s;
}

// rows of d x / d(q, qd) from AutoDiff results
Eigen::MatrixXd jacobian_of(const VecX<AD>& x, int n) {
  Eigen::MatrixXd out(x.size(), 2 * n);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    // an entry no variable reached (an inactive row's zero) has no derivatives at all
    if (x[i].derivatives().size() == 0) {
      out.row(i).setZero();
    } else {
      out.row(i) = x[i].derivatives().transpose();
    }
  }
  return out;
}

// 1e-10, not 1e-12: both sides go through the KKT solve, whose conditioning
// (J D^-1 J^T of the biped on both feet) amplifies their different round-off
void expect_near(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& ad, const std::string& what) {
  const double scale = std::max(1.0, ad.cwiseAbs().maxCoeff());
  EXPECT_LT((analytic - ad).cwiseAbs().maxCoeff(), 1e-10 * scale) << what;
}

void expect_autodiff_agrees(const Model& model, std::mt19937& rng, const std::string& what) {
  if (model.nv == 0) return;  // a random tree of welded links: nothing to differentiate
  const bool one_dof = model.nq == model.nv;
  const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
  const Eigen::VectorXd qd = test::random_vector(rng, model.nv), qdd = test::random_vector(rng, model.nv);
  const int n = model.nv;
  VecX<AD> qa(model.nq), qda(n), qdda(n);
  for (int k = 0; k < model.nq; ++k) qa[k] = AD(q[k], Eigen::VectorXd::Zero(2 * n));
  if (one_dof) {
    for (int k = 0; k < n; ++k) qa[k].derivatives()[k] = 1;
  }
  for (int k = 0; k < n; ++k) {
    qda[k] = AD(qd[k], Eigen::VectorXd::Unit(2 * n, n + k));
    qdda[k] = AD(qdd[k], Eigen::VectorXd::Zero(2 * n));
  }
  const ModelTpl<AD> ad_model = to_autodiff(model);
  DataTpl<AD> ad_data(ad_model);
  const VecX<AD> tau = compute_inverse_dynamics(ad_model, ad_data, qa, qda, qdda);
  Eigen::MatrixXd dq(n, n), dv(n, n);
  for (int i = 0; i < n; ++i) {
    dq.row(i) = tau[i].derivatives().head(n).transpose();
    dv.row(i) = tau[i].derivatives().tail(n).transpose();
  }
  Data data(model);
  compute_inverse_dynamics_derivatives(model, data, q, qd, qdd);
  const double scale = std::max(1.0, data.dtau_dv.cwiseAbs().maxCoeff());
  EXPECT_LT((data.dtau_dv - dv).cwiseAbs().maxCoeff(), 1e-12 * scale) << what << " dtau/dv";
  if (one_dof) {
    const double scale_q = std::max(1.0, data.dtau_dq.cwiseAbs().maxCoeff());
    EXPECT_LT((data.dtau_dq - dq).cwiseAbs().maxCoeff(), 1e-12 * scale_q) << what << " dtau/dq";
  }
}

// The constrained dynamics' and the impact map's partials: contacts c0 alone and c0, c1 together
// (false when the set loses rank at the random state)
bool expect_contact_partials_agree(const Model& model, std::mt19937& rng, const std::string& what, ContactSet held) {
  const int n = model.nv;
  const bool one_dof = model.nq == model.nv;
  const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
  const Eigen::VectorXd qd = test::random_vector(rng, n, 2.0), tau = test::random_vector(rng, n, 2.0);
  const ConstraintOptions baumgarte{100.0, 20.0};
  Data data(model);
  compute_contact_kinematics(model, data, q, qd);
  anchor_contacts(model, data);
  data.contact_anchor_W.array() += 0.01;
  try {
    compute_constrained_dynamics_derivatives(model, data, q, qd, tau, held, baumgarte);
  } catch (const ArgumentError&) {
    return false;
  }
  const ModelTpl<AD> ad_model = to_autodiff(model);
  DataTpl<AD> ad_data(ad_model);
  ad_data.contact_anchor_W = data.contact_anchor_W.cast<AD>();
  const SeededState s = seeded(model, q, qd);
  VecX<AD> tau_ad(n);
  for (int k = 0; k < n; ++k) tau_ad[k] = AD(tau[k], Eigen::VectorXd::Zero(2 * n));
  const Eigen::MatrixXd qdd = jacobian_of(compute_constrained_dynamics_tau(ad_model, ad_data, s.q, s.qd, tau_ad, held, baumgarte), n);
  const Eigen::MatrixXd lambda = jacobian_of(ad_data.contact_force, n);
  expect_near(data.dqdd_dv, qdd.rightCols(n), what + " constrained dqdd/dqd");
  expect_near(data.dlambda_dv, lambda.rightCols(n), what + " dlambda/dqd");
  if (one_dof) {
    expect_near(data.dqdd_dq, qdd.leftCols(n), what + " constrained dqdd/dq");
    expect_near(data.dlambda_dq, lambda.leftCols(n), what + " dlambda/dq");
  }
  compute_impact_derivatives(model, data, q, qd, held, {0.4});
  const Eigen::MatrixXd qd_plus = jacobian_of(compute_impact(ad_model, ad_data, s.q, s.qd, held, {0.4}), n);
  expect_near(data.dqd_plus_dqd_minus, qd_plus.rightCols(n), what + " dqd+/dqd-");
  if (one_dof) expect_near(data.dqd_plus_dq, qd_plus.leftCols(n), what + " dqd+/dq");
  return true;
}

TEST(DerivativesAutodiff, ConstrainedDynamicsAndImpactOfRandomTrees) {
  std::mt19937 rng(20);
  int checked = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const test::TreeWithContacts tree = test::random_tree_with_contacts(rng, trial);
    if (tree.model.nv == 0) continue;
    checked += expect_contact_partials_agree(tree.model, rng, tree.name + ", c0", tree.model.contacts({"c0"}));
    if (tree.distinct) {
      checked += expect_contact_partials_agree(tree.model, rng, tree.name + ", c0 c1", tree.model.contacts({"c0", "c1"}));
    }
  }
  EXPECT_GE(checked, 12);  // most sets have full rank
  const Model biped = load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  for (int trial = 0; trial < 3; ++trial) {
    EXPECT_TRUE(expect_contact_partials_agree(biped, rng, "biped foot1", biped.contacts({"foot1"})));
    EXPECT_TRUE(expect_contact_partials_agree(biped, rng, "biped both feet", biped.contacts({"foot1", "foot2"})));
  }
}

TEST(DerivativesAutodiff, RandomTrees) {
  std::mt19937 rng(18);
  for (int trial = 0; trial < 6; ++trial) {
    expect_autodiff_agrees(test::random_model(rng, 1 + 3 * trial), rng, "fixed tree");
    expect_autodiff_agrees(test::random_floating_model(rng, 1 + 3 * trial), rng, "floating tree");
  }
}

TEST(DerivativesAutodiff, SharedRobots) {
  const std::filesystem::path dir = EOM_ROBOTS_DIR;
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent (the shared robots live in ../shared/robots)";
  std::mt19937 rng(19);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".urdf") continue;
    for (const bool floating : {false, true}) {
      LoadOptions options;
      options.floating_base = floating;
      expect_autodiff_agrees(load_urdf(entry.path().string(), options), rng, entry.path().filename().string());
    }
  }
}

}  // namespace
}  // namespace eom
