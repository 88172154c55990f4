// Gait optimisation on Kelly's five-link biped (M. Kelly, "An Introduction to
// Trajectory Optimization: How to Do Your Own Direct Collocation", SIAM Review
// 59(4), 2017; OptimTraj demo/fiveLinkBiped): min integral of |u|^2 over one
// step of 0.4 m in 0.6 s, periodic through the heel-strike map with the legs
// swapped, |u| <= 100 N m, Kelly's absolute angles within +-pi/2 and their rates
// within +-10 rad/s, the swing foot rising at the start and falling at the end.
// His GPOPS-II + IPOPT solution (TrajOpt_GPOPSIPOPTinfo.txt in that
// repository's history) reaches J* = 263.69884582.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include <ginac/ginac.h>

#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/files/gait_controller_file.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/symbolic/compile_program.hpp"
#include "support/walks.hpp"

namespace eom {
namespace {

const std::string kFile = std::string(EOM_SOURCE_DIR) + "/examples/five_link_walking.yaml";

// Under the sanitizers (8x slower) the large solves are half the size
#ifdef EOM_SANITIZED_BUILD
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// Kelly's absolute angles from eom's coordinates (x, y, torso, femur1, knee1, femur2, knee2)
Eigen::VectorXd kelly_angles(const Eigen::VectorXd& q) {
  Eigen::VectorXd a(5);
  a << q[3] + q[4], q[3], q[2], q[5], q[5] + q[6];
  return a;
}

// eom's coordinates with the stance foot at the origin, from Kelly's angles
Eigen::VectorXd from_kelly(const Model& model, const Eigen::VectorXd& a) {
  Eigen::VectorXd q(7);
  q << 0, 0, a[2], a[1], a[0] - a[1], a[3], a[4] - a[3];
  Data data(model);
  compute_contact_kinematics(model, data, q, Eigen::VectorXd::Zero(7));
  q[0] = -data.contact_p_W(0, 0), q[1] = -data.contact_p_W(1, 0);
  return q;
}

GaitProblem kelly_problem(int intervals, Transcription transcription) {
  GaitProblem p;
  p.system = read_hybrid_yaml(kFile).system;
  const Model& m = p.system.model;
  GaitPhase phase;
  phase.intervals = intervals;
  phase.transcription = transcription;
  phase.duration_min = phase.duration_max = 0.6;
  phase.step_min = phase.step_max = 0.4;
  p.phases = {phase};
  p.u_lower = Eigen::VectorXd::Constant(m.nu, -100), p.u_upper = Eigen::VectorXd::Constant(m.nu, 100);
  // Kelly's state bounds are on absolute angles: torso and femurs directly, tibias as sums
  p.q_lower = Eigen::VectorXd::Constant(7, -std::numeric_limits<double>::infinity()), p.q_upper = Eigen::VectorXd::Constant(7, std::numeric_limits<double>::infinity());
  p.qd_lower = Eigen::VectorXd::Constant(7, -std::numeric_limits<double>::infinity()), p.qd_upper = Eigen::VectorXd::Constant(7, std::numeric_limits<double>::infinity());
  for (int j : {2, 3, 5}) {
    p.q_lower[j] = -std::numbers::pi / 2, p.q_upper[j] = std::numbers::pi / 2;
    p.qd_lower[j] = -10, p.qd_upper[j] = 10;
  }
  std::vector<GiNaC::symbol> in{GiNaC::symbol("t")};
  for (int k = 0; k < 7; ++k) in.emplace_back("q" + std::to_string(k));
  for (int k = 0; k < 7; ++k) in.emplace_back("qd" + std::to_string(k));
  for (int k = 0; k < 4; ++k) in.emplace_back("u" + std::to_string(k));
  const auto add = [&](const std::string& name, const GiNaC::ex& e, double bound) {
    PathConstraint c;
    c.name = name, c.program = compile_with_gradient(e, in), c.lower = -bound, c.upper = bound;
    p.constraints.push_back(c);
  };
  add("stance_tibia", in[4] + in[5], std::numbers::pi / 2);
  add("swing_tibia", in[6] + in[7], std::numbers::pi / 2);
  add("stance_tibia_rate", in[11] + in[12], 10);
  add("swing_tibia_rate", in[13] + in[14], 10);
  p.friction_cone = false;  // Kelly's problem holds the foot whatever the force
  p.min_normal_force = -std::numeric_limits<double>::infinity();
  return p;
}

GaitGuess kelly_guess(const GaitProblem& p) {
  // his MAIN.m: from q0 to its mirror image, at constant rates, u = 0
  Eigen::VectorXd a0(5);
  a0 << -0.3, 0.7, 0.0, -0.5, -0.6;
  const Eigen::VectorXd aF = a0.reverse();
  const Model& m = p.system.model;
  Eigen::VectorXd q0 = from_kelly(m, a0), qF = from_kelly(m, aF);
  // the end's hip above the same stance foot: the step moves it forward
  Data data(m);
  Eigen::VectorXd q = qF;
  q[0] = q[1] = 0;
  compute_contact_kinematics(m, data, q, Eigen::VectorXd::Zero(7));
  qF[0] = -data.contact_p_W(0, 0), qF[1] = -data.contact_p_W(1, 0);
  return straight_line_guess(p, q0, qF);
}

// the example file's problem, at `intervals` and `transcription`
GaitDesign example(int intervals, Transcription transcription = Transcription::kHermiteSimpson) {
  GaitDesign d = read_hybrid_yaml(kFile).design;
  d.problem.phases[0].intervals = intervals;
  d.problem.phases[0].transcription = transcription;
  return d;
}

TEST(FiveLinkGait, TheExampleFileIsKellysProblem) {
  const HybridFile h = read_hybrid_yaml(kFile);
  ASSERT_TRUE(h.has_design);
  const GaitProblem& a = h.design.problem;
  const GaitProblem b = kelly_problem(100, Transcription::kHermiteSimpson);
  ASSERT_EQ(a.phases.size(), 1u);
  EXPECT_EQ(a.phases[0].intervals, 100);
  EXPECT_EQ(a.phases[0].duration_min, 0.6);
  EXPECT_EQ(a.phases[0].duration_max, 0.6);
  EXPECT_EQ(a.phases[0].step_min, 0.4);
  EXPECT_EQ(a.phases[0].step_max, 0.4);
  EXPECT_EQ(a.u_upper, b.u_upper);
  EXPECT_EQ(a.q_upper, b.q_upper);
  EXPECT_EQ(a.qd_lower, b.qd_lower);
  EXPECT_EQ(a.constraints.size(), b.constraints.size());
  // the same program: equal constraints at the same point
  GaitProgram pa(a), pb(b);
  ASSERT_EQ(pa.num_constraints(), pb.num_constraints());
  const Eigen::VectorXd z = pa.initial_point(h.design.guess);
  Eigen::VectorXd ca(pa.num_constraints()), cb(pb.num_constraints());
  pa.constraints(z.data(), ca.data());
  pb.constraints(z.data(), cb.data());
  EXPECT_LT((ca - cb).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(pa.constraint_lower(), pb.constraint_lower());
  EXPECT_EQ(pa.constraint_upper(), pb.constraint_upper());
}

TEST(FiveLinkGait, TheProgramsDerivativesPassIpoptsChecker) {
  for (Transcription t : {Transcription::kHermiteSimpson, Transcription::kTrapezoidal}) {
    const GaitDesign d = example(4, t);
    GaitProgram program(d.problem);
    SolveOptions options;
    options.check_derivatives = true;
    options.max_iterations = 0;
    const GaitSolution s = solve_gait(program, program.initial_point(d.guess), options);
    EXPECT_EQ(s.derivative_errors, 0) << transcription_name(t) << "\n" << s.derivative_check_report;
  }
  // and with the virtual constraints' rows (FROST's formulation)
  GaitDesign d = example(4);
  d.problem.phases[0].hzd_degree = 5;
  GaitProgram program(d.problem);
  SolveOptions options;
  options.check_derivatives = true;
  options.max_iterations = 0;
  const GaitSolution s = solve_gait(program, program.initial_point(d.guess), options);
  EXPECT_EQ(s.derivative_errors, 0) << "hzd\n" << s.derivative_check_report;
}

TEST(FiveLinkGait, ReproducesKellysOptimum) {
  // at 50 intervals, then 100 from there: Hermite-Simpson's error falls as h^4,
  // so the two extrapolate to the continuous optimum (sanitized: 25 and 50)
  const int coarse = kSanitized ? 25 : 50, fine = 2 * coarse;
  const GaitDesign d50 = example(coarse);
  GaitProgram p50(d50.problem);
  const GaitSolution s50 = solve_gait(p50, p50.initial_point(d50.guess));
  ASSERT_TRUE(s50.converged) << s50.status;
  GaitGuess warm;
  warm.phases = s50.phases;
  GaitProgram p100(example(fine).problem);
  const GaitSolution s = solve_gait(p100, p100.initial_point(warm));
  ASSERT_TRUE(s.converged) << s.status << "; worst: " << (s.worst_row >= 0 ? p100.describe(s.worst_row) : "");
  EXPECT_LT(s.max_violation, 1e-8);
  const double kJ = 263.69884582;  // Kelly's GPOPS-II + IPOPT log
  EXPECT_NEAR(s.cost, kJ, kJ * (kSanitized ? 1e-4 : 1e-5)) << s.iterations << " iterations";
  const double richardson = s.cost + (s.cost - s50.cost) / 15;
  EXPECT_NEAR(richardson, kJ, kJ * (kSanitized ? 1e-6 : 1e-7));
  // the answer walks: the step is 0.4 m, the swing foot lands on the ground
  const PhaseTrajectory& t = s.phases[0];
  const Model& m = p100.problem().system.model;
  Data data(m);
  compute_contact_kinematics(m, data, t.q.col(t.q.cols() - 1), t.qd.col(t.qd.cols() - 1));
  EXPECT_NEAR(data.contact_p_W(0, 1) - data.contact_p_W(0, 0), 0.4, 1e-8);
  EXPECT_NEAR(data.contact_p_W(1, 1), 0, 1e-8);
  // its knees bend backwards (the cheaper of the two optima)
  EXPECT_GT(t.q.row(6).maxCoeff(), 1.0);
}

TEST(FiveLinkGait, KneesForwardFindTheOtherOptimum) {
  // the example's guess (mirror-image poses, the stance foot at the origin)
  // with both knees bent forwards instead of backwards
  GaitDesign d = example(kSanitized ? 12 : 25);
  const Model& m = d.problem.system.model;
  Eigen::VectorXd a0(5), aF(5);
  a0 << 0.2 - 0.3, 0.2, 0.0, -0.2, -0.2 - 0.3;  // Kelly's absolute angles
  aF << -0.2 - 0.3, -0.2, 0.0, 0.2, 0.2 - 0.3;
  GaitProgram p(d.problem);
  const GaitSolution s = solve_gait(p, p.initial_point(straight_line_guess(d.problem, from_kelly(m, a0), from_kelly(m, aF))));
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.cost, 302.25, 0.05);
  EXPECT_LT(s.phases[0].q.row(6).maxCoeff(), 0.0);
  // and the example's own guess is that pose with the knees backwards
  const Eigen::VectorXd backwards = from_kelly(m, (Eigen::VectorXd(5) << 0.5, 0.2, 0.0, -0.2, 0.1).finished());
  EXPECT_LT((d.guess.phases[0].q.col(0) - backwards).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace eom


namespace eom {
namespace {

// The loop closes: the controller eom optimize writes walks the gait it found
// (eom gait on the written file: the same period and fixed point).
PeriodicGait gait_of_written_file(const HybridFile& source, GaitProgram& program, const GaitSolution& s, const std::string& name) {
  const std::string dir = ::testing::TempDir() + "eom_five_link_" + name;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/gait.yaml";
  std::ofstream(path) << hzd_hybrid_yaml(source, program, s, path);
  const HybridFile h = read_hybrid_yaml(path);
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  test::expect_walks(h, g, kSanitized ? 5 : 20);  // and eom simulate walks it, every check on
  return g;
}

TEST(FiveLinkGait, TheOptimisedVirtualConstraintsWalkTheGait) {
  HybridFile source = read_hybrid_yaml(kFile);
  GaitDesign& d = source.design;
  d.problem.phases[0].intervals = kSanitized ? 8 : 12;
  d.problem.phases[0].hzd_degree = 5;  // FROST's formulation: the Bezier coefficients are variables
  GaitProgram program(d.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(d.guess));
  ASSERT_TRUE(s.converged) << s.status << "; worst: " << (s.worst_row >= 0 ? program.describe(s.worst_row) : "");
  // restricted to degree-5 virtual constraints, the optimum costs more than the free one
  EXPECT_GT(s.cost, 263.6);
  const PeriodicGait g = gait_of_written_file(source, program, s, "variables");
  // The outputs vanish at the nodes, not between them: the controller's gait
  // is the optimum's up to the mesh, as h^2 (period 4.5e-3 apart at 12
  // intervals, 9.8e-4 at 25). Not the 1e-4 asked: finer meshes of this
  // formulation do not converge yet (docs/optimization.md).
  EXPECT_NEAR(g.period, 0.6, 0.6 * (kSanitized ? 1.5e-2 : 6e-3));
  const PhaseTrajectory& t = s.phases[0];
  EXPECT_LT((g.q - t.q.col(0)).cwiseAbs().maxCoeff(), 2e-2);
  EXPECT_LT((g.qd - t.qd.col(0)).cwiseAbs().maxCoeff(), 5e-2 * t.qd.col(0).cwiseAbs().maxCoeff());
  EXPECT_NEAR(g.step_length, 0.4, 1e-3);
  EXPECT_LT(g.spectral_radius, 1);  // and it is stable
  std::cout << "cost " << s.cost << "; eom gait: period " << g.period << ", spectral radius " << g.spectral_radius << "\n";
}

TEST(FiveLinkGait, AFitOfTheFreeOptimumWalksNearIt) {
  HybridFile source = read_hybrid_yaml(kFile);
  source.design.problem.phases[0].intervals = kSanitized ? 12 : 25;
  GaitProgram program(source.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(source.design.guess));
  ASSERT_TRUE(s.converged) << s.status;
  const PeriodicGait g = gait_of_written_file(source, program, s, "fit");
  // a degree-6 fit with impact invariance: near the optimum, not on it
  EXPECT_NEAR(g.period, 0.6, 0.6 * 2e-2);
  EXPECT_NEAR(g.step_length, 0.4, 0.4 * 2e-2);
  std::cout << "fit: eom gait: period " << g.period << ", step " << g.step_length << ", spectral radius " << g.spectral_radius << "\n";
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

// The seed's biped: an optimised gait of the same step and period as the
// hand-designed HZD gait of three_link_walking.yaml, with less torque
double hand_designed_cost_per_metre() {
  const HybridFile h = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml");
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  SimulationOptions o = h.options;
  o.max_events = 1;
  o.sample_dt = 2e-4;
  const HybridTrajectory run = simulate(h.system, h.initial_domain, g.q, g.qd, o);
  double J = 0;  // the trapezoidal rule on the samples of the step
  for (std::size_t k = 1; k < run.t.size(); ++k) {
    if (run.t[k] > run.events.front().t + 1e-12) break;
    J += 0.5 * (run.t[k] - run.t[k - 1]) * (run.u[k].squaredNorm() + run.u[k - 1].squaredNorm());
  }
  return J / g.step_length;
}

TEST(ThreeLinkGait, TheOptimisedGaitNeedsLessTorqueThanTheHandDesignedOne) {
  const double hand = hand_designed_cost_per_metre();
  EXPECT_NEAR(hand, 504.93, 0.5);  // 200.63 N^2 m^2 s over 0.39734 m
  HybridFile source = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/three_link_optimal.yaml");
  if (kSanitized) source.design.problem.phases[0].intervals = 20;
  GaitProgram program(source.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(source.design.guess));
  ASSERT_TRUE(s.converged) << s.status;
  const double optimal = s.cost / 0.397339;
  EXPECT_LT(optimal, 0.5 * hand) << optimal << " against " << hand;  // measured: 233.7 against 504.9
  // and its controller walks it: eom gait finds the same period
  const PeriodicGait g = gait_of_written_file(source, program, s, "three_link");
  EXPECT_NEAR(g.period, 0.431592, 0.431592 * (kSanitized ? 2e-3 : 5e-4));
  EXPECT_LT(g.spectral_radius, 1);
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

// Kelly's current demo: 0.5 m in 0.7 s, knees that may not hyperextend
TEST(FiveLinkGait, KneesThatDoNotHyperextend) {
  HybridFile source = read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/five_link_walking_knees.yaml");
  if (kSanitized) source.design.problem.phases[0].intervals = 20;
  GaitProgram program(source.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(source.design.guess));
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LT(s.max_violation, 1e-8);
  const PhaseTrajectory& t = s.phases[0];
  EXPECT_LE(t.q.row(4).maxCoeff(), 1e-9);  // knee1
  EXPECT_LE(t.q.row(6).maxCoeff(), 1e-9);  // knee2
  // a longer step with bent knees costs more than the free 0.4 m one (263.7); measured 469.65 at 40 intervals
  EXPECT_NEAR(s.cost, 469.65, kSanitized ? 2.0 : 0.05);
  EXPECT_NEAR(t.duration, 0.7, 1e-12);
}

}  // namespace
}  // namespace eom
