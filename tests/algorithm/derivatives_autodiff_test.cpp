// Tests the analytic partials against forward-mode automatic differentiation:
// Eigen's AutoDiffScalar through eom's own templated kinematics and
// Newton-Euler, to 1e-12. Along q only for one-dof joints (AutoDiff cannot
// pass through integrate(), which is double-only), along qd for every model.
#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>  // after Eigen/Core, which it does not include

#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/eom.hpp"
#include "eom/model/detail/data_impl.hpp"
#include "eom/model/detail/model_impl.hpp"
#include "support/random_model.hpp"

namespace eom {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
template struct ModelTpl<AD>;
template struct DataTpl<AD>;
EOM_INSTANTIATE_KINEMATICS(AD)
EOM_INSTANTIATE_RNEA(AD)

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
  return a;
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
