// eom simulate: the compass-gait walker steps down its slope from the
// command line (text, JSON, CSV samples), and bad hybrid files fail cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kWalk = std::string(EOM_SOURCE_DIR) + "/examples/compass_gait.yaml";
const std::string kBiped = std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml";

using test::read_file;

// The acceptance commands of the hybrid-simulation issue.
TEST(GaitCli, WalkingBipedHasAStableGait) {
  // one run (gait searches are slow under the sanitizers): JSON, and the convergence plot
  const std::string svg = test::write_temp_file("convergence.svg", "");
  const test::CommandResult r = test::run_eom("gait " + kBiped + " --format json --plot " + svg + " --plot-steps 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["stable"].get<bool>());
  for (const auto& l : j["eigenvalues"]) EXPECT_LT(std::hypot(l[0].get<double>(), l[1].get<double>()), 1);
  EXPECT_GT(j["speed"].get<double>(), 0.5);
  EXPECT_GT(j["period"].get<double>(), 0.2);
  // the design impact invariance compiled: theta+ is the mirror of theta-
  ASSERT_EQ(j["hzd"].size(), 1u);
  EXPECT_NEAR(j["hzd"][0]["theta_plus"].get<double>(), M_PI - 0.2, 1e-9);
  EXPECT_NEAR(j["hzd"][0]["theta_minus"].get<double>(), M_PI + 0.2, 1e-12);
  EXPECT_EQ(j["hzd"][0]["alpha"][0].size(), 4u);
  EXPECT_NE(read_file(svg).find("nearby starts"), std::string::npos);
}

// The acceptance commands of the physical-checks issue.
TEST(SimulateCli, AKneeTorqueThatPullsTheStanceFootStops) {
  const std::string file = test::write_temp_file(
      "pull.yaml", "model: " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml\nground: {friction: inf}\n" +
                       "domains:\n  - {name: stance, contacts: [foot1], controller: {type: torque, u: ['-300', '0']}}\n" +
                       "initial: {q: [0, 1, pi, pi, 0], qd: [0, 0, 0, 0, 0]}\n");
  const std::string dir = std::filesystem::path(file).parent_path().string();
  const test::CommandResult r = test::run_eom("simulate " + file + " --tf 1 -o " + dir + "/pulled.csv --plot " + dir + "/pulled.svg");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("foot1: the normal force would be -"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("N at t = 0.02"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(the ground cannot pull"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/pulled.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/pulled.svg"));
  // under warn it runs, says so, and the samples show the pull
  const test::CommandResult w = test::run_eom("simulate " + file + " --tf 0.1 --checks warn --format json");
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_NE(w.err.find("warning: lift_off: foot1"), std::string::npos) << w.err;
  const nlohmann::json j = nlohmann::json::parse(w.out);
  EXPECT_EQ(j["warnings"][0]["check"], "lift_off");
  EXPECT_EQ(j["end"], "tf");
}

TEST(GaitCli, TheWalkingBipedsOrbitIsPhysical) {
  const test::CommandResult r = test::run_eom("gait " + kBiped + " --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_GT(j["min_normal_force"].get<double>(), 100);  // N: the stance foot pushes all along
  EXPECT_GT(j["max_friction_ratio"].get<double>(), 0);
  EXPECT_LT(j["max_friction_ratio"].get<double>(), 0.5);
  EXPECT_LT(j["min_clearance"].get<double>(), 0);  // the kneeless scuff the file allows: 2 mm
  EXPECT_GT(j["min_clearance"].get<double>(), -0.002);
  EXPECT_TRUE(j["violations"].empty());
  const test::CommandResult text = test::run_eom("gait " + kBiped);
  EXPECT_NE(text.out.find("on the orbit: min normal force 155."), std::string::npos) << text.out;
}

TEST(GaitCli, AContactFreeSystemSaysWhyNot) {
  const std::string file = test::write_temp_file(
      "free.yaml", "model: " + std::string(EOM_SOURCE_DIR) + "/examples/compass_biped.yaml\ndomains:\n  - {name: swing}\n" +
                       "transitions:\n  - {from: swing, guard: {expression: th1, direction: rising}}\ninitial: {q: [0, 1, 0.3, 0], qd: [0, 0, 0, 0]}\n");
  const test::CommandResult r = test::run_eom("gait " + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("free.yaml: error: the step from this state never ends"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SimulateCli, WalkingBipedWritesAnimationAndPlot) {
  const std::string html = test::write_temp_file("walk.html", ""), svg = test::write_temp_file("walk.svg", "");
  const std::string csv = test::write_temp_file("walk_biped.csv", "");
  const test::CommandResult r = test::run_eom("simulate " + kBiped + " --steps 20 --animate " + html + " --plot " + svg + " -o " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("20 impacts"), std::string::npos) << r.out;
  const std::string page = read_file(html), plot = read_file(svg);
  EXPECT_NE(page.find("<canvas"), std::string::npos);
  EXPECT_GT(page.size(), 100000u);  // ~900 frames of points
  EXPECT_NE(plot.find("HZD outputs y"), std::string::npos);
  EXPECT_NE(plot.find("q (rad)"), std::string::npos);  // the phase portrait's axis
  EXPECT_NE(plot.find("normal force (N), held contacts"), std::string::npos);
  EXPECT_NE(plot.find("height above the ground (m)"), std::string::npos);
  EXPECT_NE(page.find("\"force_scale\""), std::string::npos);  // the contact forces drawn as arrows
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,q1,q2,q3,xdot,ydot,q1dot,q2dot,q3dot,u_q1,u_q2,y1,y2,force_foot1_x,force_foot1_y,force_foot2_x,force_foot2_y,"
                    "height_foot1,height_foot2,domain");
}

TEST(SimulateCli, TorqueAndPdControllersAndExpressionGuards) {
  // the compass biped with a hip motor: a torque expression, then PD on a named joint
  const std::string model = test::write_temp_file("compass_motor.yaml", read_file(std::string(EOM_SOURCE_DIR) + "/examples/compass_biped.yaml") +
                                                                            "actuated: [th2 - th1]\n");
  // the kneeless swing foot scuffs: the rule the examples state
  const std::string head = "model: " + model + "\nchecks: {penetration: {tolerance: 0.01}}\n";
  const std::string start = "initial: {q: [-0.19866933, 0.98006658, 0.2, -0.2], qd: [0.98006658, 0.19866933, -1.0, 0.5]}\n";
  const std::string torque = test::write_temp_file(
      "torque.yaml", head + "domains:\n  - {name: ss, contacts: [foot1], controller: {type: torque, u: ['2*sin(3*t) - 0.5*(th2dot - th1dot)']}}\n" +
                         "transitions:\n  - {from: ss, guard: {expression: th1 + 0.15, direction: falling}, reset: {relabel: false}}\n" + start);
  const test::CommandResult a = test::run_eom("simulate " + torque + " --steps 1 --format json -o " + test::write_temp_file("t.json", ""));
  ASSERT_EQ(a.status, 0) << a.err;
  const nlohmann::json j = nlohmann::json::parse(a.out);
  ASSERT_EQ(j["steps"].size(), 1u);
  EXPECT_LT(std::abs(j["steps"][0]["guard_height"].get<double>()), 1e-9);  // th1 + 0.15 = 0 at the event
  EXPECT_NEAR(j["steps"][0]["q"][2].get<double>(), -0.15, 1e-9);
  EXPECT_GT(j["steps"][0]["peak_torque"].get<double>(), 0.5);
  const std::string pd = test::write_temp_file(
      "pd.yaml", head + "domains:\n  - {name: ss, contacts: [foot1], controller: {type: pd, joints: ['th2 - th1'], kp: 50, kd: 5, reference: 0.3}}\n" + start);
  const test::CommandResult b = test::run_eom("simulate " + pd + " --tf 0.5");
  EXPECT_EQ(b.status, 0) << b.err;
}

TEST(SimulateCli, FailedRunsLeaveNoFiles) {
  const std::string dir = std::filesystem::path(test::write_temp_file("probe", "")).parent_path().string();
  const std::string html = dir + "/never.html", svg = dir + "/never.svg", csv = dir + "/never.csv";
  const test::CommandResult r = test::run_eom("simulate " + kWalk + " --steps 50 --tf 2 --animate " + html + " --plot " + svg + " -o " + csv);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("only"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(html));
  EXPECT_FALSE(std::filesystem::exists(svg));
  EXPECT_FALSE(std::filesystem::exists(csv));
}

TEST(SimulateCli, AllOutputsOrNone) {
  // the plot's path is a directory: the samples, staged first, are not left behind
  const std::string dir = std::filesystem::path(test::write_temp_file("probe2", "")).parent_path().string();
  std::filesystem::create_directories(dir + "/a_directory.svg");
  const test::CommandResult r = test::run_eom("simulate " + kWalk + " --steps 1 -o " + dir + "/samples.csv --plot " + dir + "/a_directory.svg");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a_directory.svg: error: cannot write the output file: it is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/samples.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/samples.csv.eom-partial"));
}

TEST(SimulateCli, CompassGaitWalksTwentySteps) {
  const test::CommandResult r = test::run_eom("simulate " + kWalk + " --steps 20 --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 20u);
  for (const auto& s : j["steps"]) {
    EXPECT_LT(std::abs(s["guard_height"].get<double>()), 1e-9);
    EXPECT_GT(s["step_length"].get<double>(), 0.3);
    EXPECT_GT(s["energy_lost"].get<double>(), 0);
    EXPECT_EQ(s["cost_of_transport"].get<double>(), 0);  // passive
  }
  // settling on the period-one gait: the last two steps alike
  const auto& a = j["steps"][18];
  const auto& b = j["steps"][19];
  EXPECT_NEAR(a["duration"].get<double>(), b["duration"].get<double>(), 1e-3);
  EXPECT_NEAR(a["step_length"].get<double>(), b["step_length"].get<double>(), 1e-3);
}

TEST(GaitCli, CompassGaitIsStable) {
  const test::CommandResult r = test::run_eom("gait " + kWalk + " --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["section"], (std::vector<std::string>{"th1", "th2", "th1dot", "th2dot"}));
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_LT(j["spectral_radius"].get<double>(), 1);
  EXPECT_LT(j["residuals"].back().get<double>(), 1e-10);
  EXPECT_NEAR(j["period"].get<double>(), 0.7343, 1e-3);
  const test::CommandResult text = test::run_eom("gait " + kWalk);
  EXPECT_NE(text.out.find("stable: spectral radius"), std::string::npos) << text.out;
}

TEST(SimulateCli, SamplesAsCsv) {
  const std::string csv = test::write_temp_file("walk.csv", "");
  const test::CommandResult r = test::run_eom("simulate " + kWalk + " --steps 3 --dt 0.05 -o " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("   3  "), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,th1,th2,xdot,ydot,th1dot,th2dot,force_foot1_x,force_foot1_y,force_foot2_x,force_foot2_y,height_foot1,height_foot2,domain");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GT(rows, 30);
}

std::string hybrid(const std::string& name, const std::string& body) {
  return test::write_temp_file(name, "model: " + std::string(EOM_SOURCE_DIR) + "/examples/compass_biped.yaml\n" + body);
}

const std::string kDomain = "domains:\n  - {name: ss, contacts: [foot1]}\n";
const std::string kStart = "initial: {q: [-0.19866933, 0.98006658, 0.2, -0.2], qd: [0.98006658, 0.19866933, -1.0, 0.5]}\n";

class SimulateBadInput : public ::testing::TestWithParam<test::BadRun> {};
TEST_P(SimulateBadInput, OneLineExitTwo) { test::expect_clean_failure(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulateBadInput,
    ::testing::Values(
        test::BadRun{"unknown_domain", "simulate " + hybrid("d.yaml", kDomain + "transitions:\n  - {from: ds, guard: {contact: foot2}}\n" + kStart),
                     "d.yaml:5: error: no domain 'ds' (did you mean 'ss'?)"},
        test::BadRun{"unknown_contact", "simulate " + hybrid("c.yaml", "domains:\n  - {name: ss, contacts: [foot3]}\n" + kStart),
                     "c.yaml:3: error: domain 'ss' contacts: no contact 'foot3'"},
        test::BadRun{"pd_gains", "simulate " + hybrid("g.yaml", "domains:\n  - {name: ss, contacts: [foot1], controller: {type: pd, kp: [1], kd: [1]}}\n" + kStart),
                     "kp must be a list of 0 values"},
        test::BadRun{"controller", "simulate " + hybrid("k.yaml", "domains:\n  - {name: ss, contacts: [foot1], controller: mpc}\n" + kStart),
                     "unknown controller 'mpc'"},
        test::BadRun{"no_initial", "simulate " + hybrid("i.yaml", kDomain), "no initial state"},
        test::BadRun{"never_triggers", "simulate " + hybrid("n.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot2, min_step: 100}, reset: {release: [foot1]}}\n" + kStart) + " --steps 2 --tf 3 --checks off",
                     "only 0 of 2 steps by tf = 3 s: no guard fired"},
        test::BadRun{"off_the_guard", "simulate " + hybrid("o.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot2}}\n" + "initial: {q: [-0.19866933, 0.98006658, 0.2, -0.2], qd: [0.98006658, 0.19866933, -1.0, 3]}\n"),
                     "maps off the guard"},
        test::BadRun{"unknown_key", "simulate " + hybrid("u.yaml", kDomain + "guards: []\n" + kStart), "u.yaml:4: error: unknown key 'guards'"},
        test::BadRun{"missing_model", "simulate " + test::write_temp_file("m.yaml", "model: nowhere.yaml\n" + kDomain), "nowhere.yaml"},
        test::BadRun{"samples_format", "simulate " + kWalk + " --steps 1 -o walk.txt", "-o: error: the samples go to a .csv or a .json file"},
        test::BadRun{"plot_format", "simulate " + kWalk + " --steps 1 --plot walk.png", "--plot: error: the file must end in .svg"},
        test::BadRun{"animate_format", "simulate " + kWalk + " --steps 1 --animate walk.svg", "--animate: error: the file must end in .html"},
        test::BadRun{"unknown_joint", "simulate " + hybrid("j.yaml", "domains:\n  - name: ss\n    contacts: [foot1]\n    controller: {type: pd, joints: [knee], kp: 1, kd: 1}\n" + kStart),
                     "j.yaml:5: error: the controller names joint 'knee', which is not an actuated joint (the inputs: none)"},
        test::BadRun{"hzd_no_inputs", "simulate " + hybrid("n0.yaml", "domains:\n  - {name: ss, contacts: [foot1], controller: {type: hzd, phase: th1, outputs: [], desired: [], kp: 1, kd: 1}}\n" + kStart),
                     "an hzd controller needs inputs; the model has none"},
        test::BadRun{"guard_held", "simulate " + hybrid("gh.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot1}}\n" + kStart),
                     "the guard's contact 'foot1' is held in domain 'ss'"},
        test::BadRun{"guard_never_counts", "simulate " + hybrid("gz.yaml", kDomain + "transitions:\n  - {from: ss, guard: {expression: 'sin(100000*th1)', after: 100}}\n" + kStart) + " --tf 5",
                     "without counting"},
        test::BadRun{"relabel_not_a_boolean", "simulate " + hybrid("rb.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot2}, reset: {relabel: 1e9}}\n" + kStart),
                     "rb.yaml:5: error: relabel is true or false, not '1e9'"},
        test::BadRun{"optimum_without_initial", "simulate " + hybrid("on.yaml", kDomain + "optimum: {period: 0.5, intervals: 10}\n"),
                     "on.yaml:4: error: the optimum is the initial state's gait: give initial: {q: ..., qd: ...}"},
        test::BadRun{"optimum_period_zero", "simulate " + hybrid("oz.yaml", kDomain + kStart + "optimum: {period: 0}\n"),
                     "oz.yaml:5: error: the optimum's period must be > 0, not 0"},
        test::BadRun{"tf_not_finite", "simulate " + hybrid("tf.yaml", kDomain + kStart + "simulate: {tf: 1e400}\n"), "tf.yaml:5: error: tf '1e400': value is not finite"},
        test::BadRun{"tf_negative", "simulate " + hybrid("tn.yaml", kDomain + kStart + "simulate: {tf: -1}\n"), "tn.yaml:5: error: tf must be >= 0, not -1"},
        test::BadRun{"steps_fraction", "simulate " + hybrid("sf.yaml", kDomain + kStart + "simulate: {steps: 2.5}\n"), "steps must be a whole number of impacts"},
        test::BadRun{"dt_zero", "simulate " + hybrid("dz.yaml", kDomain + kStart + "simulate: {dt: 0}\n"), "dz.yaml:5: error: dt must be > 0, not 0"},
        test::BadRun{"dt_tiny", "simulate " + hybrid("dtt.yaml", kDomain + kStart + "simulate: {dt: 1e-12}\n"), "samples, beyond the budget of 1000000"},
        test::BadRun{"after_negative", "simulate " + hybrid("an.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot2, after: -1}}\n" + kStart),
                     "an.yaml:5: error: guard 'after' must be >= 0, not -1"},
        test::BadRun{"max_step_negative", "simulate " + hybrid("ms.yaml", kDomain + kStart + "integrator: {max_step: -1}\n"), "max_step must be >= 0, not -1"},
        test::BadRun{"epsilon_complex", "simulate " + test::write_temp_file("ec.yaml", [] {
                       std::string t = read_file(kBiped);
                       t.replace(t.find("epsilon: 0.1"), 12, "epsilon: sqrt(-1)");
                       t.replace(t.find("model: three_link.yaml"), 22, "model: " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
                       return t;
                     }()),
                     "hzd epsilon 'sqrt(-1)': value is not a real number"},
        test::BadRun{"steps_beyond_the_budget", "simulate " + kWalk + " --steps 1000000000", "1000000000 steps asked, beyond the budget of 100000 impacts"},
        test::BadRun{"a_model_file", "simulate " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml",
                     "this is a model file; simulate and gait take a hybrid system file"},
        test::BadRun{"missing_model_located", "gait " + test::write_temp_file("mm.yaml", "name: x\nmodel: nowhere/robot.yaml\n" + kDomain),
                     "mm.yaml:2: error: the model file 'nowhere/robot.yaml' is not there"},
        test::BadRun{"alias_bomb", "simulate " + test::write_temp_file("bomb.yaml", [] {
                       // 9 levels of 9 aliases: 9^9 nodes if each alias were visited anew
                       std::string t = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
                       for (int k = 1; k < 10; ++k) {
                         std::string items;
                         for (int i = 0; i < 9; ++i) items += fmt::format("{}*a{}", i > 0 ? ", " : "", k - 1);
                         t += fmt::format("a{0}: &a{0} [{1}]\n", k, items);
                       }
                       return t;
                     }()),
                     "unknown key 'a0' in the hybrid system"},
        test::BadRun{"mu_negative", "impact " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml --contact foot2 --q '0 0 0 0 0' --qd '0 0 0 0 0' --mu -1",
                     "--mu: must be a finite non-negative number, not '-1'"},
        test::BadRun{"guard_both", "simulate " + hybrid("b.yaml", kDomain + "transitions:\n  - {from: ss, guard: {contact: foot2, expression: th1}}\n" + kStart),
                     "the guard needs either 'contact'"},
        test::BadRun{"guard_symbol", "simulate " + hybrid("e.yaml", kDomain + "transitions:\n  - {from: ss, guard: {expression: th7 - 1}}\n" + kStart),
                     "e.yaml:5: error: guard expression 'th7 - 1'"},
        test::BadRun{"guard_direction", "simulate " + hybrid("r.yaml", kDomain + "transitions:\n  - {from: ss, guard: {expression: th1, direction: up}}\n" + kStart),
                     "unknown guard direction 'up'"},
        test::BadRun{"hzd_missing", "simulate " + hybrid("h.yaml", "domains:\n  - {name: ss, contacts: [foot1], controller: {type: hzd, phase: th1}}\n" + kStart),
                     "an hzd controller needs 'outputs'"},
        test::BadRun{"hzd_singular", "simulate " + test::write_temp_file("sing.yaml", "model: " + std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml\n"
                                             "domains:\n  - name: ss\n    contacts: [foot1]\n    controller: {type: hzd, phase: q1 + q3, outputs: [q3, 2*q3], desired: ['0.2', '0.4'], kp: 1, kd: 2}\n"
                                             "initial: {q: [-0.19866933, 0.98006658, 2.7415926536, 3.1415926536, 0.2]}\n"),
                     "the decoupling matrix L_g L_f h is singular"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
