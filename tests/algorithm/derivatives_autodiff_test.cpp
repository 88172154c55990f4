// Tests the analytic partials against forward-mode automatic differentiation:
// Eigen's AutoDiffScalar through eom's own templated kinematics and
// Newton-Euler, and through the constrained dynamics and the impact map
// (their KKT solves included), to 1e-12 (1e-10 through the KKT solves). Along q only for one-dof joints
// (AutoDiff cannot pass through integrate(), which is double-only), along qd
// for every model. And the partials themselves as templates: run on AutoDiff
// scalars they give the double partials as values and, as derivatives, their
// own central differences (second derivatives of the dynamics).
#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>  // after Eigen/Core, which it does not include

#include "eom/algorithm/detail/constrained_dynamics_derivatives_impl.hpp"
#include "eom/algorithm/detail/constrained_dynamics_impl.hpp"
#include "eom/algorithm/detail/forward_dynamics_derivatives_impl.hpp"
#include "eom/algorithm/detail/impact_derivatives_impl.hpp"
#include "eom/algorithm/detail/impact_impl.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/files/load_model.hpp"
#include "eom/eom.hpp"
#include "eom/model/detail/data_impl.hpp"
#include "eom/model/detail/model_impl.hpp"
#include "support/contact_models.hpp"
#include "support/finite_differences.hpp"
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
EOM_INSTANTIATE_DERIVATIVES(AD)
EOM_INSTANTIATE_FORWARD_DYNAMICS_DERIVATIVES(AD)
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS_DERIVATIVES(AD)
EOM_INSTANTIATE_IMPACT_DERIVATIVES(AD)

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

// The partials as templates on AutoDiff scalars, seeded with one direction
// delta of (q, qd, tau) (q only where nq = nv): their values equal the double
// partials, their derivatives the central differences of the double partials
// along delta.
struct PartialsAlong {
  std::vector<Eigen::MatrixXd> value, derivative;
};

Eigen::MatrixXd values_of(const MatX<AD>& x) {
  return x.unaryExpr([](const AD& a) { return a.value(); });
}
Eigen::MatrixXd derivatives_of(const MatX<AD>& x) {
  return x.unaryExpr([](const AD& a) { return a.derivatives().size() == 0 ? 0.0 : a.derivatives()[0]; });
}

// which partials: the forward dynamics', the constrained dynamics' or the impact map's
enum class Partials { kForward, kConstrained, kImpact };

std::vector<Eigen::MatrixXd> double_partials(const Model& model, Partials which, ContactSet held, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  Data data(model);
  switch (which) {
    case Partials::kForward:
      compute_forward_dynamics_derivatives(model, data, q, qd, tau);
      return {data.dqdd_dq, data.dqdd_dv, data.dqdd_dtau};
    case Partials::kConstrained:
      compute_constrained_dynamics_derivatives(model, data, q, qd, tau, held);
      return {data.dqdd_dq, data.dqdd_dv, data.dqdd_dtau, data.dlambda_dq, data.dlambda_dv};
    case Partials::kImpact:
      compute_impact_derivatives(model, data, q, qd, held, {0.3});
      return {data.dqd_plus_dq, data.dqd_plus_dqd_minus};
  }
  return {};
}

void expect_templated_partials_agree(const Model& model, Partials which, ContactSet held, std::mt19937& rng,
                                     const std::string& what) {
  const int n = model.nv;
  const Eigen::VectorXd q = test::random_configuration(rng, model, 1.0);
  const Eigen::VectorXd qd = test::random_vector(rng, n, 2.0), tau = test::random_vector(rng, n, 2.0);
  Eigen::VectorXd dq = test::random_vector(rng, model.nq, 1.0);
  if (model.nq != model.nv) dq.setZero();
  const Eigen::VectorXd dqd = test::random_vector(rng, n, 1.0), dtau = test::random_vector(rng, n, 1.0);
  const auto seed = [](const Eigen::VectorXd& x, const Eigen::VectorXd& dx) {
    VecX<AD> out(x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) out[k] = AD(x[k], Eigen::VectorXd::Constant(1, dx[k]));
    return out;
  };
  const ModelTpl<AD> ad_model = to_autodiff(model);
  DataTpl<AD> ad(ad_model);
  const VecX<AD> qa = seed(q, dq), qda = seed(qd, dqd), taua = seed(tau, dtau);
  std::vector<MatX<AD>> got;
  switch (which) {
    case Partials::kForward:
      compute_forward_dynamics_derivatives(ad_model, ad, qa, qda, taua);
      got = {ad.dqdd_dq, ad.dqdd_dv, ad.dqdd_dtau};
      break;
    case Partials::kConstrained:
      compute_constrained_dynamics_derivatives(ad_model, ad, qa, qda, taua, held);
      got = {ad.dqdd_dq, ad.dqdd_dv, ad.dqdd_dtau, ad.dlambda_dq, ad.dlambda_dv};
      break;
    case Partials::kImpact:
      compute_impact_derivatives(ad_model, ad, qa, qda, held, {0.3});
      got = {ad.dqd_plus_dq, ad.dqd_plus_dqd_minus};
      break;
  }
  const std::vector<Eigen::MatrixXd> at = double_partials(model, which, held, q, qd, tau);
  const double h = 1e-6;
  const std::vector<Eigen::MatrixXd> plus = double_partials(model, which, held, q + h * dq, qd + h * dqd, tau + h * dtau);
  const std::vector<Eigen::MatrixXd> minus = double_partials(model, which, held, q - h * dq, qd - h * dqd, tau - h * dtau);
  ASSERT_EQ(got.size(), at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    EXPECT_LT(test::relative_error(values_of(got[k]), at[k]), 1e-12) << what << ", partial " << k << ": value";
    const Eigen::MatrixXd difference = (plus[k] - minus[k]) / (2 * h);
    EXPECT_LT(test::relative_error(derivatives_of(got[k]), difference), 1e-6) << what << ", partial " << k << ": derivative";
  }
}

TEST(DerivativesAutodiff, TemplatedPartialsDifferentiate) {
  std::mt19937 rng(21);
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const test::TreeWithContacts tree = test::random_tree_with_contacts(rng, trial);
    if (tree.model.nv == 0) continue;
    expect_templated_partials_agree(tree.model, Partials::kForward, {}, rng, tree.name + ", forward dynamics");
    try {
      expect_templated_partials_agree(tree.model, Partials::kConstrained, tree.model.contacts({"c0"}), rng,
                                      tree.name + ", constrained on c0");
      expect_templated_partials_agree(tree.model, Partials::kImpact, tree.model.contacts({"c0"}), rng,
                                      tree.name + ", impact on c0");
      ++checked;
    } catch (const ArgumentError&) {  // c0 on a link its joints cannot move that way: rank lost
    }
  }
  const Model biped = load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  for (const char* foot : {"foot1", "foot2"}) {
    expect_templated_partials_agree(biped, Partials::kForward, {}, rng, "biped, forward dynamics");
    expect_templated_partials_agree(biped, Partials::kConstrained, biped.contacts({foot}), rng, std::string("biped, on ") + foot);
    expect_templated_partials_agree(biped, Partials::kImpact, biped.contacts({foot}), rng, std::string("biped, impact on ") + foot);
    ++checked;
  }
  EXPECT_GE(checked, 5);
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
