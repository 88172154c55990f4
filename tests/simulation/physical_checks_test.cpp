// What physics forbids is refused (policy error), noted (warn) or let be
// (off), in one line naming the check, the contact, link or coordinate, the
// time and the value: a ground that pulls, a foot outside its friction cone,
// a point through the floor, an impact that pulls, a fall, a joint past its
// limit, a held foot off the ground at the start. The shipped examples pass
// every check; every run ends within its budgets and says what ended it.
#include <gtest/gtest.h>

#include <cmath>

#include "eom/eom.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "eom/simulation/step_metrics.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

std::string shipped(const std::string& name) { return std::string(EOM_SOURCE_DIR) + "/examples/" + name; }

HybridFile hybrid_text(const std::string& name, const std::string& body) { return read_hybrid_yaml(test::write_temp_file(name, body)); }

// the biped's hip motor driving the stance leg: -300 N m lifts the stance foot
// off the ground within 0.02 s (it pushes the hip down, the foot up)
std::string pulling(const std::string& ground, const std::string& checks = "") {
  return "model: " + shipped("three_link.yaml") + "\nground: " + ground + "\n" + checks +
         "domains:\n  - {name: stance, contacts: [foot1], controller: {type: torque, u: ['-300', '0']}}\n"
         "initial: {q: [0, 1, pi, pi, 0], qd: [0, 0, 0, 0, 0]}\nsimulate: {tf: 0.2}\n";
}

CheckViolation violation_of(const HybridFile& h) {
  try {
    simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  } catch (const PhysicsError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    return e.violation();
  }
  ADD_FAILURE() << "the run was not refused";
  return {};
}

TEST(PhysicalChecks, AGroundThatPullsIsRefused) {
  const CheckViolation v = violation_of(hybrid_text("pull.yaml", pulling("{friction: inf}")));
  EXPECT_EQ(v.check, "lift_off");
  EXPECT_EQ(v.subject, "foot1");
  EXPECT_GT(v.t, 0.01);
  EXPECT_LT(v.t, 0.03);
  EXPECT_LT(v.worst, 0);  // past the crossing: the force the ground would have to pull with
  EXPECT_NE(v.message.find("foot1: the normal force would be -"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("(the ground cannot pull"), std::string::npos) << v.message;
}

TEST(PhysicalChecks, WarnNotesTheWorstAndOffLooksAway) {
  HybridFile h = hybrid_text("pull_warn.yaml", pulling("{friction: inf}", "checks: {lift_off: warn}\n"));
  HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  ASSERT_EQ(traj.warnings.size(), 1u);
  const CheckViolation& w = traj.warnings.front();
  EXPECT_EQ(w.check, "lift_off");
  EXPECT_LT(w.t, w.t_worst);  // first failing, then worse
  // the worst is what the samples saw: the held foot's normal force (y) at its lowest
  double lowest = INFINITY;
  for (const Eigen::VectorXd& f : traj.contact_force) lowest = std::min(lowest, f[1]);
  EXPECT_NEAR(w.worst, lowest, 1e-9 * std::abs(lowest));
  EXPECT_LT(lowest, -100);
  EXPECT_EQ(traj.end, RunEnd::kTime);
  h.system.checks.lift_off = CheckPolicy::kOff;
  traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  EXPECT_TRUE(traj.warnings.empty());
}

TEST(PhysicalChecks, AFootOutsideItsFrictionConeIsRefused) {
  // at the start the hip motor's torque needs |tangential| / normal = 1.84 of the stance foot
  const CheckViolation v = violation_of(hybrid_text("slip.yaml", pulling("{friction: 0.8}")));
  EXPECT_EQ(v.check, "slip");
  EXPECT_EQ(v.subject, "foot1");
  EXPECT_EQ(v.t, 0);
  EXPECT_NE(v.message.find("|tangential| / normal = 1.84"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("> mu = 0.8"), std::string::npos) << v.message;
  // per contact: foot1's own coefficient wins over the ground's; the ratio grows as the foot unloads
  const HybridFile h = hybrid_text("slip_contact.yaml", pulling("{friction: {foot1: 2.5}}", "checks: {lift_off: off}\n"));
  EXPECT_EQ(h.system.friction(0), 2.5);
  EXPECT_EQ(h.system.friction(1), 1.0);
  const CheckViolation later = violation_of(h);
  EXPECT_GT(later.t, 0.005);
  EXPECT_NE(later.message.find("> mu = 2.5"), std::string::npos) << later.message;
}

// the compass gait on its slope, its checks as given
std::string compass(const std::string& checks, const std::string& reset = "{impact: [foot2], release: [foot1], relabel: true}",
                    const std::string& guard = "{contact: foot2, after: 0.05, min_step: 0.05}") {
  return "model: " + shipped("compass_biped.yaml") + "\nground: {slope: 3deg}\ndomains:\n  - {name: ss, contacts: [foot1]}\n" +
         "transitions:\n  - {from: ss, guard: " + guard + ", reset: " + reset + "}\n" +
         "initial: {q: [-sin(0.2 - 3deg), cos(0.2 - 3deg), 0.2 - 3deg, -0.2 - 3deg], qd: [cos(0.2 - 3deg), sin(0.2 - 3deg), -1.0, 0.5]}\n" +
         checks + "simulate: {tf: 3, steps: 2}\n";
}

TEST(PhysicalChecks, APointThroughTheFloorIsRefusedBeyondTheStatedTolerance) {
  // the kneeless swing foot passes under the slope right after it lifts
  const CheckViolation v = violation_of(hybrid_text("scuff.yaml", compass("")));
  EXPECT_EQ(v.check, "penetration");
  EXPECT_EQ(v.subject, "foot2");
  EXPECT_LT(v.worst, 0);
  EXPECT_NE(v.message.find("m below the ground at t = "), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("may go 0.0001 m below"), std::string::npos) << v.message;
  // the rule the example states: 1 cm
  const HybridFile h = hybrid_text("scuff_ok.yaml", compass("checks: {penetration: {tolerance: 0.01}}\n"));
  const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  EXPECT_EQ(traj.events.size(), 2u);
  EXPECT_EQ(traj.end, RunEnd::kSteps);
  const std::vector<StepMetrics> m = step_metrics(h.system, traj);
  EXPECT_LT(m[0].min_clearance, -1e-4);  // it did scuff, within the rule
  EXPECT_GT(m[0].min_clearance, -0.01);
}

TEST(PhysicalChecks, AnImpactThatPullsIsRefused) {
  // foot 2 "strikes" at th2 = -0.1 while it rises behind: holding it needs a pull
  const CheckViolation v = violation_of(
      hybrid_text("pull_impact.yaml", compass("checks: {penetration: off}\n", "{impact: [foot2]}", "{expression: th2 + 0.1, direction: rising}")));
  EXPECT_EQ(v.check, "impact");
  EXPECT_EQ(v.subject, "foot2");
  EXPECT_LT(v.worst, -1);
  EXPECT_NE(v.message.find("would need a normal impulse of -"), std::string::npos) << v.message;
}

TEST(PhysicalChecks, AFallEndsTheRun) {
  // the hip (the walker's base) below 0.97 m: at the end of the first step it is at 0.956 m
  const CheckViolation v = violation_of(hybrid_text("fall.yaml", compass("checks: {penetration: off, fall: {height: 0.97}}\n")));
  EXPECT_EQ(v.check, "fall");
  EXPECT_EQ(v.subject, "hip");
  EXPECT_NE(v.message.find("fell at t = "), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("link 'hip' is 0.9"), std::string::npos) << v.message;
}

TEST(PhysicalChecks, AJointPastItsLimitIsRefused) {
  std::string model = test::read_file(shipped("compass_biped.yaml"));
  const std::string joint = "coordinate: th1}";
  ASSERT_NE(model.find(joint), std::string::npos);
  model.replace(model.find(joint), joint.size(), "coordinate: th1, limits: {lower: -0.25, upper: 0.25, velocity: 10}}");
  const std::string path = test::write_temp_file("limited_compass.yaml", model);
  std::string body = compass("checks: {penetration: off}\n");
  body.replace(body.find(shipped("compass_biped.yaml")), shipped("compass_biped.yaml").size(), path);
  const HybridFile h = hybrid_text("limited.yaml", body);
  EXPECT_EQ(h.system.model.position_lower[2], -0.25);
  EXPECT_EQ(h.system.model.velocity_limit[2], 10);
  const CheckViolation v = violation_of(h);
  EXPECT_EQ(v.check, "joint_limits");
  EXPECT_EQ(v.subject, "th1");
  EXPECT_NE(v.message.find("is beyond its lower limit -0.25"), std::string::npos) << v.message;
}

TEST(PhysicalChecks, AHeldFootOffTheGroundAtTheStartIsRefused) {
  const CheckViolation v = violation_of(hybrid_text(
      "air.yaml", "model: " + shipped("three_link.yaml") + "\ndomains:\n  - {name: stance, contacts: [foot1]}\n" +
                      "initial: {q: [0, 1.42, pi, pi, 0], qd: [0, 0, 0, 0, 0]}\n"));
  EXPECT_EQ(v.check, "start");
  EXPECT_EQ(v.subject, "foot1");
  EXPECT_EQ(v.message, "foot1 is 0.42 m above the ground at t = 0 s, where domain 'stance' starts holding it (a held contact starts on the ground, "
                       "to within 1e-06 m)");
}

TEST(PhysicalChecks, TheShippedWalkersPassEveryCheck) {
  for (const char* name : {"compass_gait.yaml", "simplest_walker.yaml", "three_link_walking.yaml", "westervelt_walking.yaml"}) {
    SCOPED_TRACE(name);
    HybridFile h = read_hybrid_yaml(shipped(name));
    h.options.max_events = 10;
    const HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
    EXPECT_EQ(traj.events.size(), 10u);
    EXPECT_TRUE(traj.warnings.empty());
    for (const StepMetrics& m : step_metrics(h.system, traj)) {
      EXPECT_GT(m.min_normal_force, 0);
      EXPECT_LT(m.max_friction_ratio, 1);
      EXPECT_GT(m.min_clearance, -h.system.checks.penetration_tolerance);
    }
    const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
    EXPECT_TRUE(g.stable);
    EXPECT_GT(g.min_normal_force, 0);
    EXPECT_TRUE(g.violations.empty());
  }
}

TEST(PhysicalChecks, AGaitThatBreaksACheckIsNeverStable) {
  HybridFile h = read_hybrid_yaml(shipped("three_link_walking.yaml"));
  h.system.checks.penetration_tolerance = 1e-4;  // the 1.4 mm scuff the file allows, refused
  try {
    find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
    FAIL() << "the orbit scuffs 1.4 mm";
  } catch (const GaitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("is not physical"), std::string::npos) << m;
    EXPECT_NE(m.find("foot2: 0.00"), std::string::npos) << m;
  }
  h.system.checks.penetration = CheckPolicy::kWarn;
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  EXPECT_LT(g.spectral_radius, 1);
  EXPECT_FALSE(g.stable);  // linearly stable, but not a gait
  ASSERT_EQ(g.violations.size(), 1u);
  EXPECT_EQ(g.violations[0].check, "penetration");
  EXPECT_NEAR(g.min_clearance, g.violations[0].worst - 1e-4, 1e-5);  // the margin is the height plus the tolerance
}

TEST(PhysicalChecks, EveryRunEndsWithinItsBudgetsAndSaysWhy) {
  HybridFile h = read_hybrid_yaml(shipped("three_link_walking.yaml"));
  h.options.step_budget = 200;
  HybridTrajectory traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  EXPECT_EQ(traj.end, RunEnd::kIntegratorBudget);
  EXPECT_EQ(traj.integrator_steps, 200);
  EXPECT_NE(traj.end_message.find("the budget of 200 integrator steps is spent"), std::string::npos) << traj.end_message;
  h.options.step_budget = 1000000;
  h.options.event_budget = 2;
  traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  EXPECT_EQ(traj.end, RunEnd::kEventBudget);
  EXPECT_EQ(traj.events.size(), 2u);
  // settings that would be unbounded or meaningless are refused before the run
  SimulationOptions bad = h.options;
  bad.sample_dt = 1e-12;
  EXPECT_THROW(simulate(h.system, h.initial_domain, h.q0, h.qd0, bad), ArgumentError);
  bad = h.options;
  bad.t_final = -1;
  EXPECT_THROW(simulate(h.system, h.initial_domain, h.q0, h.qd0, bad), ArgumentError);
  bad = h.options;
  bad.t_final = INFINITY;
  EXPECT_THROW(simulate(h.system, h.initial_domain, h.q0, h.qd0, bad), ArgumentError);
}

TEST(PhysicalChecks, AGaitWithNoContactsHeldSaysWhyNot) {
  // a guard but nothing held: the hip falls, no orbit (this was a segmentation fault)
  const HybridFile h = hybrid_text("free.yaml", "model: " + shipped("compass_biped.yaml") + "\ndomains:\n  - {name: swing}\n" +
                                               "transitions:\n  - {from: swing, guard: {expression: th1, direction: rising}}\n" +
                                               "initial: {q: [0, 1, 0.3, 0], qd: [0, 0, 0, 0]}\n");
  EXPECT_THROW(find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0), GaitError);
}

}  // namespace
}  // namespace eom
