// Hybrid simulation of walkers: energy is conserved over a passive swing to
// the integrator's tolerance, the held foot stays where it landed, every
// impact happens with the striking foot at the ground (|height| < 1e-9), the
// new stance foot starts at rest where the old swing foot struck, energy
// drops at impacts only, and a reset that maps off the guard is an error.
#include <gtest/gtest.h>

#include <cmath>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/simulation/hybrid_system.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

std::string example(const char* name) { return std::string(EOM_SOURCE_DIR) + "/examples/" + name; }

double energy(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Data data(model);
  return compute_kinetic_energy(model, data, q, qd) + compute_potential_energy(model, data, q);
}

Eigen::Vector3d contact_position(const Model& model, const Eigen::VectorXd& q, int c) {
  Data data(model);
  compute_contact_kinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  return data.contact_p_W.col(c);
}

// the compass gait walking down a slope: stance foot 1 at the origin, just
// landed ahead of the hip; leg 2 trailing, just lifted
struct CompassStart {
  Eigen::VectorXd q, qd;
};
// on a slope: the legs either side of its normal, both feet on it
CompassStart compass_start(double slope = 0) {
  const double th1 = 0.2 - slope, th2 = -0.2 - slope, w1 = -1.0, w2 = 0.5, l = 1.0;
  CompassStart s;
  s.q.resize(4);
  s.q << -l * std::sin(th1), l * std::cos(th1), th1, th2;
  s.qd.resize(4);
  s.qd << -l * w1 * std::cos(th1), -l * w1 * std::sin(th1), w1, w2;
  return s;
}

HybridSystem compass_walker(double slope) {
  HybridSystem s;
  s.model = load_model(example("compass_biped.yaml"));
  s.ground = Ground::sloped(s.model, slope);
  s.domains.push_back({"single support", s.model.contacts({"foot1"}), {}});
  Transition heel_strike;
  heel_strike.from = heel_strike.to = 0;
  heel_strike.guard_contact = s.model.contact_index("foot2");
  heel_strike.ignore_before = 0.05;  // the swing foot scuffs at mid-stance:
  heel_strike.min_step = 0.05;       // heel strike is ahead of the stance foot
  heel_strike.arriving = s.model.contacts({"foot2"});
  heel_strike.releasing = s.model.contacts({"foot1"});
  heel_strike.relabel = true;
  s.transitions.push_back(heel_strike);
  s.checks.penetration_tolerance = 0.01;  // the kneeless swing foot scuffs (examples/compass_gait.yaml states the same)
  return s;
}

TEST(HybridSystem, PassiveSwingConservesEnergyAndHoldsTheFoot) {
  HybridSystem s = compass_walker(0);
  s.transitions.clear();  // one long swing, no impact: the swing leg passes through the ground
  s.checks.penetration = CheckPolicy::kOff;
  const CompassStart start = compass_start();
  SimulationOptions options;
  options.t_final = 0.6;
  options.integrator.rtol = 1e-10;
  options.integrator.atol = 1e-12;
  const HybridTrajectory traj = simulate(s, 0, start.q, start.qd, options);
  ASSERT_GE(traj.t.size(), 60u);
  const double E0 = energy(s.model, start.q, start.qd);
  const Eigen::Vector3d foot0 = contact_position(s.model, start.q, 0);
  for (std::size_t k = 0; k < traj.t.size(); ++k) {
    EXPECT_NEAR(energy(s.model, traj.q[k], traj.qd[k]), E0, 1e-7 * std::abs(E0)) << "t = " << traj.t[k];
    EXPECT_LT((contact_position(s.model, traj.q[k], 0) - foot0).norm(), 1e-8) << "t = " << traj.t[k];
  }
}

TEST(HybridSystem, CompassGaitStepsDownASlope) {
  const HybridSystem s = compass_walker(3.0 * M_PI / 180);
  const CompassStart start = compass_start(3.0 * M_PI / 180);
  SimulationOptions options;
  options.t_final = 10;
  options.max_events = 4;
  const HybridTrajectory traj = simulate(s, 0, start.q, start.qd, options);
  ASSERT_EQ(traj.events.size(), 4u) << "the walker fell or stalled at t = " << traj.t_final;
  double previous_after = energy(s.model, start.q, start.qd);
  for (const HybridEvent& e : traj.events) {
    SCOPED_TRACE("impact at t = " + std::to_string(e.t));
    EXPECT_LT(std::abs(e.guard_height), 1e-9);
    // energy: the swing conserves it (gravity's work included), the impact takes some
    const double before = energy(s.model, e.q, e.qd_minus), after = energy(s.model, e.q_after, e.qd_after);
    EXPECT_LT(after, before);
    EXPECT_NEAR(before, previous_after, 1e-5 * std::abs(before));
    previous_after = after;
    // the new stance foot (foot 1 after relabelling) at rest where foot 2 struck
    EXPECT_TRUE(test::matrix_near(contact_position(s.model, e.q_after, 0), contact_position(s.model, e.q, 1), 1e-12));
    Data data(s.model);
    compute_contact_kinematics(s.model, data, e.q_after, e.qd_after);
    EXPECT_LT(data.contact_v_W.col(0).norm(), 1e-9);
    // the ground pushes
    EXPECT_GT(split_normal(s.model, 1, e.impulse, s.ground.normal).normal, 0);
  }
  // the hip went forward, downhill
  EXPECT_GT(traj.q.back()[0], 0.5);
}

TEST(HybridSystem, AResetOffTheGuardIsAnError) {
  HybridSystem s = compass_walker(0);
  // the trailing foot starts at the ground: moving down, it strikes at once
  s.transitions[0].ignore_before = 0;
  s.transitions[0].min_step = -std::numeric_limits<double>::infinity();
  CompassStart start = compass_start();
  start.qd[3] = 3.0;  // leg 2 swung down into the ground
  try {
    simulate(s, 0, start.q, start.qd);
    FAIL() << "expected the reset check to fire";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("maps off the guard"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eom
