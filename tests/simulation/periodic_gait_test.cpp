// Periodic gaits of the passive compass-gait walker on a 3-degree slope:
// Newton's fixed point returns to itself after one step to 1e-9, the
// Poincaré eigenvalues agree between two finite-difference steps, the gait
// is stable, and the simulation from a nearby start converges to it.
#include <gtest/gtest.h>

#include <cmath>


#include "eom/algorithm/eigenvalues.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

HybridFile compass_walk() { return read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/compass_gait.yaml"); }

TEST(PeriodicGait, CompassGaitFixedPointIsStable) {
  const HybridFile h = compass_walk();
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  // the section: the hip's x, y follow from the stance foot; the leg angles and rates are free
  ASSERT_EQ(g.section.independent, (std::vector<int>{2, 3}));
  // a fixed point: one more step returns to it
  double period = 0, length = 0;
  const Eigen::VectorXd again = poincare_map(h.system, g.section, g.z, g.q, {}, &period, &length);
  EXPECT_LT((again - g.z).norm(), 1e-9);
  EXPECT_NEAR(period, g.period, 1e-9);
  // symmetric about the slope's normal (at -slope from the downward vertical): th1 + th2 = -2 slope
  const double slope = 3.0 * M_PI / 180;
  EXPECT_NEAR(g.z[0] + g.z[1], -2 * slope, 1e-9) << g.z.transpose();
  EXPECT_GT(g.step_length, 0.4);
  EXPECT_GT(g.speed, 0.5);
  // stable, and the eigenvalues do not depend on the difference step
  EXPECT_TRUE(g.stable) << g.eigenvalues.transpose();
  const Eigen::MatrixXd coarse = poincare_jacobian(h.system, g.section, g.z, g.q, 1e-4, {});
  Eigen::VectorXd a = g.eigenvalues.cwiseAbs(), b = eom::eigenvalues(coarse).cwiseAbs();
  std::sort(a.data(), a.data() + a.size());
  std::sort(b.data(), b.data() + b.size());
  EXPECT_TRUE(test::matrix_near(a, b, 1e-5));
}

TEST(PeriodicGait, SimulationConvergesToTheFixedPoint) {
  HybridFile h = compass_walk();
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  h.options.max_events = 40;  // 0.58^40 ~ 3e-10: well inside 1e-6
  h.options.t_final = 1e3;
  const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  ASSERT_EQ(traj.events.size(), 40u);
  const HybridEvent& last = traj.events.back();
  EXPECT_NEAR(last.q_after[2], g.q[2], 1e-6);
  EXPECT_NEAR(last.q_after[3], g.q[3], 1e-6);
  EXPECT_NEAR(last.qd_after[2], g.qd[2], 1e-6);
  EXPECT_NEAR(last.qd_after[3], g.qd[3], 1e-6);
}

// Garcia, Chatterjee, Ruina & Coleman, "The simplest walking model: stability,
// complexity, and scaling", ASME J. Biomech. Eng. 120(2):281-288, 1998: at
// slope gamma = 0.009 the stable period-one gait starts (just after heel
// strike) at stance angle theta = 0.2003 rad from the slope normal, rate
// thetadot = -0.1998 (units M = l = g = 1), with massless legs. Their angles
// from the slope normal are this model's th + gamma; their hip angle phi = th1 - th2.
TEST(PeriodicGait, ARecordIsComparedOnTheSectionAndTheDifferenceExplained) {
  HybridFile h = compass_walk();
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  GaitRecord r{g.q, g.qd, g.period, 10, false};
  GaitAgreement a = compare_with_record(g, r);
  EXPECT_TRUE(a.agrees);
  EXPECT_EQ(a.period_error, 0);
  EXPECT_EQ(a.fixed_point_error, 0);
  EXPECT_EQ(a.explanation, "agrees with it to 1e-04");
  // a dependent coordinate (the hip's position, fixed by the stance foot) is not compared
  r.q[g.section.dependent.front()] += 1;
  EXPECT_TRUE(compare_with_record(g, r).agrees);
  // a period 1% off, an independent rate 2% of the largest off
  r.period = g.period * 1.01;
  const double d = 0.02 * g.z.cwiseAbs().maxCoeff();
  r.qd[g.section.independent.front()] += d;
  Eigen::VectorXd z_record = g.z;
  z_record[static_cast<Eigen::Index>(g.section.independent.size())] += d;
  a = compare_with_record(g, r);
  EXPECT_FALSE(a.agrees);
  EXPECT_NEAR(a.period_error, 0.01 / 1.01, 1e-12);
  EXPECT_NEAR(a.fixed_point_error, d / z_record.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NE(a.explanation.find("collocation points of its 10 intervals"), std::string::npos) << a.explanation;
  r.fitted = true;
  EXPECT_NE(compare_with_record(g, r).explanation.find("a Bezier fit of the optimum"), std::string::npos);
  EXPECT_TRUE(compare_with_record(g, r, 0.05).agrees);
  r.q.resize(1);
  EXPECT_THROW(compare_with_record(g, r), ArgumentError);
}

TEST(PeriodicGait, SimplestWalkerMatchesGarciaEtAl1998) {
  const HybridFile h = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/simplest_walker.yaml");
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  const double gamma = 0.009;
  EXPECT_NEAR(g.z[0] + gamma, 0.2003, 5e-5);
  EXPECT_NEAR(g.z[2], -0.1998, 5e-5);
  EXPECT_NEAR(g.z[0] - g.z[1], 2 * (g.z[0] + gamma), 1e-9);  // heel strike: phi = 2 theta
  EXPECT_TRUE(g.stable);
}

// The same walker with feet of 1/1000 of the hip's mass, as Bhounsule's
// passivewalker.m (Cornell Ranger project, 2009) computes it: M = 1000, m = 1
// at the feet, l = g = 1, gamma = 0.009; its stable root after heel strike is
// (theta, thetadot, phi, phidot) = (0.200161072169750, -0.199906060087682,
// 0.400322144339512, -0.015805473227965).
TEST(PeriodicGait, HeavyHipWalkerMatchesBhounsule2009) {
  const HybridFile h = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/simplest_walker.yaml", {{"m_H", 1000}, {"m", 1}});
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  const double gamma = 0.009;
  EXPECT_NEAR(g.z[0] + gamma, 0.200161072169750, 1e-9);
  EXPECT_NEAR(g.z[2], -0.199906060087682, 1e-9);
  EXPECT_NEAR(g.z[0] - g.z[1], 0.400322144339512, 1e-9);
  EXPECT_NEAR(g.z[2] - g.z[3], -0.015805473227965, 1e-9);
}

}  // namespace
}  // namespace eom
