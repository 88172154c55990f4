// The hybrid-zero-dynamics controller on the seed's three-link biped
// (examples/three_link_walking.yaml): the compiled derivatives of the
// virtual constraints equal finite differences, the input-output
// linearisation makes ydd = -kp/eps^2 y - kd/eps yd exactly, impact
// invariance leaves y = yd = 0 after the impact, the outputs stay at zero
// along the walk, and the gait is a stable fixed point of the Poincaré map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "eom/algorithm/eigenvalues.hpp"
#include "eom/core/check.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "eom/symbolic/virtual_constraints.hpp"
#include "support/malloc_counter.hpp"
#include "support/matrix_near.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

HybridFile walking() { return read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml"); }

struct Outputs {
  Eigen::VectorXd y, kappa;
  Eigen::MatrixXd H;
  double theta = 0;
};

Outputs outputs(const Controller& c, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int nu) {
  const ExpressionProgram& p = c.virtual_constraints;
  const int n = static_cast<int>(q.size());
  Eigen::VectorXd in(2 * n), out(p.num_outputs()), work(p.workspace_size());
  in << q, qd;
  p.evaluate(in.data(), out.data(), work.data());
  Outputs o;
  o.y = out.head(nu);
  o.H.resize(nu, n);
  for (int i = 0; i < nu; ++i) o.H.row(i) = out.segment(nu + i * n, n).transpose();
  o.kappa = out.segment(nu + nu * n, nu);
  o.theta = out[out.size() - 1];
  return o;
}

TEST(Hzd, DerivativesOfTheVirtualConstraintsEqualFiniteDifferences) {
  const HybridFile h = walking();
  const Controller& c = h.system.domains[0].controller;
  ASSERT_EQ(c.kind, Controller::Kind::kHzd);
  const int n = h.system.model.nv, nu = h.system.model.nu;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = h.q0, qd(n);
    for (int i = 0; i < n; ++i) q[i] += d(rng), qd[i] = 3 * d(rng);
    const Outputs o = outputs(c, q, qd, nu);
    const double e = 1e-6;
    Eigen::MatrixXd H(nu, n);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd a = q, b = q;
      a[j] += e, b[j] -= e;
      H.col(j) = (outputs(c, a, qd, nu).y - outputs(c, b, qd, nu).y) / (2 * e);
    }
    EXPECT_TRUE(test::matrix_near(o.H, H, 1e-7 * (1 + o.H.cwiseAbs().maxCoeff())));
    // kappa = d/dt (H qd) at fixed qd: the directional derivative of H qd along qd
    const Eigen::VectorXd kappa = (outputs(c, q + e * qd, qd, nu).H * qd - outputs(c, q - e * qd, qd, nu).H * qd) / (2 * e);
    EXPECT_TRUE(test::matrix_near(o.kappa, kappa, 1e-7));
    EXPECT_NEAR(o.theta, q[2] + q[4], 1e-14);  // phase: q1 + q3
  }
}

TEST(Hzd, InputOutputLinearisationIsExact) {
  const HybridFile h = walking();
  const Model& model = h.system.model;
  Controller c = h.system.domains[0].controller;
  c.torque_limit.resize(0);  // saturation would break it on purpose
  const ContactSet stance = h.system.domains[0].contacts;
  Data data(model);
  ControllerWorkspace w(model, c);
  Eigen::VectorXd u(model.nu);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = h.q0, qd = h.qd0;
    for (int i = 2; i < model.nv; ++i) q[i] += d(rng), qd[i] += 5 * d(rng);
    compute_contact_kinematics(model, data, q, qd);
    anchor_contacts(model, data);
    compute_controller_inputs(model, data, c, 0, q, qd, stance, h.system.stabilisation, w, u);
    const Eigen::VectorXd qdd = compute_constrained_dynamics(model, data, q, qd, u, stance, h.system.stabilisation);
    EXPECT_TRUE(test::matrix_near(w.qdd, qdd, 1e-9));
    const Outputs o = outputs(c, q, qd, model.nu);
    const Eigen::VectorXd ydd = o.H * qdd + o.kappa;
    const Eigen::VectorXd target = -(c.hzd_kp / (c.epsilon * c.epsilon)) * o.y - (c.hzd_kd / c.epsilon) * (o.H * qd);
    EXPECT_TRUE(test::matrix_near(ydd, target, 1e-8)) << ydd.transpose() << " vs " << target.transpose();
  }
}

TEST(Hzd, ControllerAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  const HybridFile h = walking();
  const Model& model = h.system.model;
  const Controller& c = h.system.domains[0].controller;
  Data data(model);
  ControllerWorkspace w(model, c);
  Eigen::VectorXd u(model.nu);
  compute_contact_kinematics(model, data, h.q0, h.qd0);
  anchor_contacts(model, data);
  compute_controller_inputs(model, data, c, 0, h.q0, h.qd0, h.system.domains[0].contacts, h.system.stabilisation, w, u);
  test::CountAllocations counter;
  compute_controller_inputs(model, data, c, 0, h.q0, h.qd0, h.system.domains[0].contacts, h.system.stabilisation, w, u);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(Hzd, ImpactInvarianceZeroesTheOutputsAfterTheImpact) {
  const HybridFile h = walking();
  // the file's default start is where make_impact_invariant lands: y = 0, yd = 0
  const Outputs o = outputs(h.system.domains[0].controller, h.q0, h.qd0, h.system.model.nu);
  EXPECT_LT(o.y.norm(), 1e-12);
  EXPECT_LT((o.H * h.qd0).norm(), 1e-12);
  EXPECT_NEAR(o.theta, M_PI - 0.2, 1e-9);  // the mirror image of theta- = pi + 0.2
}

TEST(Hzd, OutputsStayAtZeroAlongTheWalk) {
  HybridFile h = walking();
  h.options.max_events = 20;
  h.options.t_final = 100;
  const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  ASSERT_EQ(traj.events.size(), 20u);
  double worst = 0;
  for (const Eigen::VectorXd& y : traj.y) {
    ASSERT_EQ(y.size(), 2);
    worst = std::max(worst, y.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
  for (const HybridEvent& e : traj.events) EXPECT_LT(std::abs(e.guard_height), 1e-9);
  // it walks forward on level ground, about 0.4 m a step
  for (std::size_t k = 0; k < traj.events.size(); ++k) EXPECT_NEAR(step_length(h.system, traj.events[k]), 2 * std::sin(0.2), 1e-6);
}

TEST(Hzd, TheGaitIsAStableFixedPoint) {
  const HybridFile h = walking();
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  double period = 0;
  const Eigen::VectorXd again = poincare_map(h.system, g.section, g.z, g.q, {}, &period, nullptr);
  EXPECT_LT((again - g.z).norm(), 1e-9);
  EXPECT_TRUE(g.stable);
  EXPECT_LT(g.spectral_radius, 0.95);
  EXPECT_GT(g.speed, 0.5);
  // on the zero dynamics the configuration after the impact is fixed by the design
  EXPECT_NEAR(g.q[2] + g.q[4], M_PI - 0.2, 1e-8);
  EXPECT_NEAR(g.q[4], 0.2, 1e-8);
  // eigenvalues by a second finite-difference step agree
  const Eigen::MatrixXd coarse = poincare_jacobian(h.system, g.section, g.z, g.q, 1e-4, {});
  Eigen::VectorXd a = g.eigenvalues.cwiseAbs(), b = eom::eigenvalues(coarse).cwiseAbs();
  std::sort(a.data(), a.data() + a.size());
  std::sort(b.data(), b.data() + b.size());
  EXPECT_TRUE(test::matrix_near(a, b, 1e-4));
  EXPECT_NEAR(a[a.size() - 1], b[b.size() - 1], 1e-6);  // the zero dynamics' eigenvalue decides stability
}

// The literature's point-mass three-link walker (Grizzle, Abba & Plestan 2001)
// under the same controller file: its own impact-invariant design, a stable gait.
TEST(Hzd, PointMassWalkerOfTheLiteratureWalks) {
  const HybridFile h = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/westervelt_walking.yaml");
  EXPECT_EQ(h.system.model.total_mass(), 5 + 5 + 15 + 10);
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  EXPECT_TRUE(g.stable);
  EXPECT_GT(g.speed, 0.3);
  HybridFile on_orbit = h;
  on_orbit.options.max_events = 5;
  on_orbit.options.t_final = 100;
  const HybridTrajectory traj = simulate(on_orbit.system, on_orbit.initial_domain, g.q, g.qd, on_orbit.options);
  ASSERT_EQ(traj.events.size(), 5u);
  double worst = 0;
  for (const Eigen::VectorXd& y : traj.y) worst = std::max(worst, y.cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT((traj.events.back().q_after - g.q).tail(3).norm(), 1e-6);  // back on the fixed point (rtol 1e-8 here, 1e-11 in the gait)
}

TEST(Hzd, SingularDecouplingMatrixSaysWhere) {
  HybridFile h = walking();
  // two outputs on the same quantity: L_g L_f h has rank 1 everywhere
  VirtualConstraints vc;
  for (const std::string& name : h.system.model.coordinate_name) {
    vc.q.emplace_back(name);
    vc.qd.emplace_back(name + "dot");
  }
  vc.phase = vc.q[2] + vc.q[4];
  vc.actuated = {vc.q[4], 2 * vc.q[4]};
  vc.desired = {GiNaC::ex(0.2), GiNaC::ex(0.4)};
  h.system.domains[0].controller.virtual_constraints = compile_virtual_constraints(vc);
  try {
    simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
    FAIL() << "no error";
  } catch (const ArgumentError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("decoupling matrix"), std::string::npos) << m;
    EXPECT_NE(m.find("t = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("q = ["), std::string::npos) << m;
  }
}

TEST(Hzd, TorqueLimitsSaturate) {
  HybridFile h = walking();
  h.system.domains[0].controller.torque_limit = Eigen::VectorXd::Constant(2, 5.0);
  h.system.checks.penetration = CheckPolicy::kOff;  // saturated, the swing leg sags 2.1 mm under the ground: not this test's concern
  h.options.t_final = 0.3;
  const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  double peak = 0;
  for (const Eigen::VectorXd& u : traj.u) peak = std::max(peak, u.cwiseAbs().maxCoeff());
  EXPECT_NEAR(peak, 5.0, 1e-12);  // the unlimited controller asks for ~40 N m at the start
}

// A degree-21 Bezier curve, the example's compiled cubic raised by degree
// elevation, is the same curve: the same gait (its exact constants left a
// double's range once: "rcond nan")
TEST(Hzd, HighDegreeBezierIsTheSameCurve) {
  HybridFile cubic = walking();
  const PeriodicGait g3 = find_periodic_gait(cubic.system, cubic.initial_domain, cubic.q0, cubic.qd0);
  Eigen::MatrixXd a = cubic.system.domains[0].controller.bezier_alpha;  // as impact invariance chose it
  while (a.cols() < 22) {  // elevation: b_i = i/(n+1) a_(i-1) + (1 - i/(n+1)) a_i
    const Eigen::Index n = a.cols() - 1;
    Eigen::MatrixXd b(a.rows(), n + 2);
    b.col(0) = a.col(0);
    b.col(n + 1) = a.col(n);
    for (Eigen::Index i = 1; i <= n; ++i) b.col(i) = (double(i) / double(n + 1)) * a.col(i - 1) + (1 - double(i) / double(n + 1)) * a.col(i);
    a = b;
  }
  std::string text = test::read_file(std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml");
  const auto row = [&](Eigen::Index i) {
    std::string r = "[";
    for (Eigen::Index k = 0; k < a.cols(); ++k) r += fmt::format("{}{:.17g}", k > 0 ? ", " : "", a(i, k));
    return r + "]";
  };
  for (const auto& [old, i] : {std::pair<std::string, Eigen::Index>{"[0, 0, 0.2, 0.2]", 0}, {"[0, 0, pi - 0.1333, pi - 0.2]", 1}}) {
    ASSERT_NE(text.find(old), std::string::npos);
    text.replace(text.find(old), old.size(), row(i));
  }
  text.replace(text.find("model: three_link.yaml"), 22, "model: " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  const HybridFile high = read_hybrid_yaml(test::write_temp_file("degree21.yaml", text));
  EXPECT_EQ(high.system.domains[0].controller.bezier_alpha.cols(), 22);
  const PeriodicGait g21 = find_periodic_gait(high.system, high.initial_domain, high.q0, high.qd0);
  EXPECT_NEAR(g21.period, g3.period, 1e-8);
  EXPECT_NEAR(g21.spectral_radius, g3.spectral_radius, 1e-5);
  EXPECT_TRUE(g21.stable);
}

}  // namespace
}  // namespace eom
