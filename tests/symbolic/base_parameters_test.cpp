// Tests derive_base_parameters: the textbook grouping of the two-link arm
// (Khalil & Dombre 2002, sec. 12.5: ZZ1R = ZZ1 + L^2 M2, MX1R = MX1 + L M2),
// the biped's ten, UR5's 36 (the count for 6R arms of this kind); for each,
// Y_base beta = tau at random states, and Y_base stacked at random states has
// full column rank.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <Eigen/QR>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/exact_numbers.hpp"
#include "eom/symbolic/derive.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"
#include "support/symbolic_eval.hpp"

namespace eom {
namespace {

// Y_base beta = tau and full column rank, at `states` random states
void expect_base_parameters_hold(const std::string& path, int expected, int states, const KeepSymbolic& keep = {}) {
  std::vector<std::string> notes;
  const ModelSpec spec = read_model_spec(path, nullptr, {true, &notes});
  const SymbolicModel sm = build_symbolic_model(spec, keep);
  const Equations eq = derive_base_parameters(sm);
  const ExMatrix& Y = eq.terms.at("Y_base");
  ASSERT_EQ(Y.cols, expected);
  EXPECT_EQ(numeric_base_parameter_count(sm.numeric), expected);
  const Model model = load_model(path);
  Data data(model);
  std::mt19937 rng(3);
  Eigen::MatrixXd stacked(static_cast<Eigen::Index>(states) * model.nv, expected);
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0), qd = test::random_vector(rng, model.nv, 2.0),
                          qdd = test::random_vector(rng, model.nv, 2.0);
    GiNaC::lst at = eq.point(test::std_vector(q), test::std_vector(qd));
    for (std::size_t k = 0; k < eq.qdd.size(); ++k) at.append(eq.qdd[k] == qdd[static_cast<Eigen::Index>(k)]);
    const Eigen::MatrixXd Yb = test::value_of(Y, at);
    const Eigen::VectorXd beta = test::value_of(eq.terms.at("beta_value"), at);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_MATRIX_NEAR(Yb * beta, tau, 1e-9 * (1 + tau.norm()));
    stacked.middleRows(static_cast<Eigen::Index>(s) * model.nv, model.nv) = Yb;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(stacked);
  qr.setThreshold(1e-9);
  EXPECT_EQ(qr.rank(), expected) << "the reduced regressor has full column rank";
}

TEST(BaseParameters, TwoLinkArmGroupsAsTheTextbook) {
  const ModelSpec spec = read_model_spec(EOM_SOURCE_DIR "/examples/two_link_arm.yaml");
  const SymbolicModel sm = build_symbolic_model(spec, {false, {"l1"}});
  const Equations eq = derive_base_parameters(sm);
  const ExMatrix& beta = eq.terms.at("beta");
  ASSERT_EQ(beta.rows, 6);
  GiNaC::symbol l1;
  for (const SymbolicParameter& p : sm.parameters)
    if (p.name == "l1") l1 = p.symbol;
  const auto pi = [&](const std::string& name) {
    const ExMatrix& all = eq.terms.at("pi");
    for (const GiNaC::ex& e : all.entries)
      if (GiNaC::ex_to<GiNaC::symbol>(e).get_name() == name) return e;
    ADD_FAILURE() << "no " << name;
    return GiNaC::ex(0);
  };
  // link 1's x moment and z inertia take link 2's mass, at the distance l1
  EXPECT_TRUE((beta(0, 0) - (pi("mx_link1") + l1 * pi("m_link2"))).expand().is_zero()) << beta(0, 0);
  EXPECT_TRUE((beta(1, 0) - pi("my_link1")).is_zero());
  EXPECT_TRUE((beta(2, 0) - (pi("Izz_link1") + l1 * l1 * pi("m_link2"))).expand().is_zero()) << beta(2, 0);
  EXPECT_TRUE((beta(3, 0) - pi("mx_link2")).is_zero());
  EXPECT_TRUE((beta(4, 0) - pi("my_link2")).is_zero());
  EXPECT_TRUE((beta(5, 0) - pi("Izz_link2")).is_zero());
  expect_base_parameters_hold(EOM_SOURCE_DIR "/examples/two_link_arm.yaml", 6, 10);
}

TEST(BaseParameters, SeedBipedHasTen) {
  // total mass, and each link's two moments and z inertia about the hip
  expect_base_parameters_hold(EOM_SOURCE_DIR "/examples/three_link.yaml", 10, 10);
}

TEST(BaseParameters, Ur5HasThirtySix) {
  const std::string path = test::robots_dir() + "/ur5.urdf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "the shared robots are absent: " << path;
  expect_base_parameters_hold(path, 36, 8);
}

// A random tree with exact kinematics: rpy rounded to right angles, axes to
// half-integer vectors, every other number the exact decimal of its double.
ModelSpec exact_tree(unsigned seed) {
  std::mt19937 rng(seed);
  ModelSpec spec = test::random_model_spec(rng, 4);
  const auto exact = [](const GiNaC::ex& e) {
    return GiNaC::ex(exact_decimal(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double()));
  };
  for (LinkSpec& l : spec.links) {
    for (int k = 0; k < 3; ++k) {
      const double rpy = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(l.origin_rpy[k])).to_double();
      l.origin_rpy[k] = GiNaC::numeric(std::lround(rpy / (M_PI / 2)), 2) * GiNaC::Pi;
      const double a = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(l.axis[k])).to_double();
      l.axis[k] = GiNaC::numeric(std::lround(2 * a), 2);
      l.origin_xyz[k] = exact(l.origin_xyz[k]);
      l.com[k] = exact(l.com[k]);
    }
    if (l.axis[0].is_zero() && l.axis[1].is_zero() && l.axis[2].is_zero()) l.axis[2] = 1;
    l.mass = exact(l.mass);
    for (GiNaC::ex& e : l.inertia) e = exact(e);
  }
  spec.gravity = {0, 0, GiNaC::numeric(-981, 100)};
  return spec;
}

TEST(BaseParameters, RandomTreesAgreeWithTheNumericRank) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const ModelSpec spec = exact_tree(seed);
    const SymbolicModel sm = build_symbolic_model(spec, {});
    // derive_base_parameters checks itself against the numeric rank (throws if not)
    const Equations eq = derive_base_parameters(sm);
    EXPECT_EQ(eq.terms.at("Y_base").cols, numeric_base_parameter_count(sm.numeric)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace eom
