// RABBIT on FROST's URDF (../shared/robots/rabbit.urdf) walking: what a
// hybrid file gives a URDF robot (a planar floating base, contacts, the
// relabel map), checked against the URDF read on its own; then FROST's gait
// problem (examples/rabbit_walking.yaml) solved, written as an HZD
// controller, and that controller's gait found by eom gait.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/algorithm/rnea.hpp"
#include "eom/files/gait_controller_file.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/files/load_model.hpp"
#include "eom/model/add_contact.hpp"
#include "eom/optimization/gait_summary.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "support/walks.hpp"

namespace eom::rabbit_test {
namespace {

#ifdef EOM_SANITIZED_BUILD
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

const std::string kRobots = EOM_ROBOTS_DIR;
const std::string kFile = std::string(EOM_SOURCE_DIR) + "/examples/rabbit_walking.yaml";

bool have_rabbit() { return std::filesystem::exists(kRobots + "/rabbit.urdf"); }
#define REQUIRE_RABBIT() \
  if (!have_rabbit()) GTEST_SKIP() << "../shared/robots/rabbit.urdf is absent: RABBIT's tests are skipped"

std::string write(const std::string& name, const std::string& text) {
  const std::string dir = ::testing::TempDir() + "eom_rabbit";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(HybridRobot, APlanarBaseTurnsTheUrdfsXzPlaneOntoXy) {
  REQUIRE_RABBIT();
  const HybridFile h = read_hybrid_yaml(kFile);
  const Model& m = h.system.model;
  ASSERT_EQ(m.nq, 7);
  // the URDF's tree order after the base
  const std::vector<std::string> names = {"base_x", "base_z", "base_pitch", "q1_left", "q2_left", "q1_right", "q2_right"};
  EXPECT_EQ(m.coordinate_name, names);
  EXPECT_EQ(m.nu, 4);  // the URDF's joints; the base is not actuated
  EXPECT_NEAR(m.total_mass(), 32.0, 1e-12);
  EXPECT_LT((m.gravity - Vec3<double>(0, -9.81, 0)).norm(), 1e-15);
  EXPECT_EQ(planar_problem(m), "");
  // legs hanging straight down (q1 = pi) from the hip at height 0.8: the toes at the origin
  Eigen::VectorXd q(7);
  q << 0.3, 0.8, 0, std::numbers::pi, 0, std::numbers::pi, 0;
  Data data(m);
  compute_contact_kinematics(m, data, q, Eigen::VectorXd::Zero(7));
  for (int c = 0; c < 2; ++c) EXPECT_LT((data.contact_p_W.col(c) - Vec3<double>(0.3, 0, 0)).norm(), 1e-15);
  // a hip angle below pi swings the leg forward (+x) from hanging, as in the URDF
  q[5] = std::numbers::pi - 0.2;  // q1_right: the right toe, contact 0
  compute_contact_kinematics(m, data, q, Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(data.contact_p_W(0, 0), 0.3 + 0.8 * std::sin(0.2), 1e-14);
  EXPECT_NEAR(data.contact_p_W(1, 0), 0.8 - 0.8 * std::cos(0.2), 1e-14);
}

TEST(HybridRobot, ThePlanarRobotHasTheUrdfsDynamics) {
  REQUIRE_RABBIT();
  const Model planar = read_hybrid_yaml(kFile).system.model;
  LoadOptions o;
  o.lump_fixed_links = false;
  const Model fixed = load_model(kRobots + "/rabbit.urdf", o);  // the torso welded upright
  ASSERT_EQ(fixed.nq, 4);
  std::srand(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd joints = Eigen::VectorXd::Random(4) * 3, rates = Eigen::VectorXd::Random(4) * 2;
    Eigen::VectorXd q(7), qd = Eigen::VectorXd::Zero(7);
    q << 0.7, -0.2, 0, joints;  // the base anywhere, upright: the joints' D, C qd and G are the fixed robot's
    qd.tail(4) = rates;
    Data dp(planar), df(fixed);
    const Eigen::MatrixXd Dp = compute_mass_matrix(planar, dp, q), Df = compute_mass_matrix(fixed, df, joints);
    EXPECT_LT((Dp.bottomRightCorner(4, 4) - Df).cwiseAbs().maxCoeff(), 1e-12 * Df.cwiseAbs().maxCoeff());
    const Eigen::VectorXd zero7 = Eigen::VectorXd::Zero(7), zero4 = Eigen::VectorXd::Zero(4);
    // inverse dynamics with the base held still: the joints' torques agree (gravity turned with the robot)
    const Eigen::VectorXd tp = compute_inverse_dynamics(planar, dp, q, qd, zero7), tf = compute_inverse_dynamics(fixed, df, joints, rates, zero4);
    EXPECT_LT((tp.tail(4) - tf).cwiseAbs().maxCoeff(), 1e-11 * (1 + tf.cwiseAbs().maxCoeff()));
  }
  // the relabel map swaps the legs and keeps the base
  const RelabelMap& r = planar.relabel;
  Eigen::VectorXd q(7), expected(7);
  q << 1, 2, 3, 4, 5, 6, 7;
  expected << 1, 2, 3, 6, 7, 4, 5;
  EXPECT_EQ(Eigen::VectorXd(r.A * q + r.b), expected);
}

TEST(HybridRobot, BadBasesAreErrorsAtTheirLine) {
  REQUIRE_RABBIT();
  const std::string model = kRobots + "/rabbit.urdf";
  const auto error_of = [&](const std::string& base) {
    const std::string path = write("bad_base.yaml", "model: " + model + "\n" + base +
                                                        "\ndomains:\n  - name: flight\ntransitions: []\n");
    try {
      read_hybrid_yaml(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("base: wobbly").find(":2: unknown base type 'wobbly'"), std::string::npos) << error_of("base: wobbly");
  EXPECT_NE(error_of("base: {type: planar, plane: yz}").find("'xz' (up along z) or 'xy'"), std::string::npos);
  EXPECT_NE(error_of("base: {type: planar, coordinates: [x, x, pitch]}").find("names coordinate 'x' twice"), std::string::npos);
  EXPECT_NE(error_of("base: {type: planar, coordinates: [x, z, q1_right]}").find("clashes with the model's coordinate"), std::string::npos);
  EXPECT_NE(error_of("base: {type: planar, coordinates: [x, z]}").find("three names"), std::string::npos);
  // a planar contact needs the plane
  const std::string no_base = error_of("contacts: [{name: toe, link: right_shin, point: [0, 0, 0.4], type: planar_point}]");
  EXPECT_NE(no_base.find("does not move in the x-y plane"), std::string::npos) << no_base;
}

// The hybrid file's own parameters in the HZD design, changed by --set and
// Python's with_parameters; a domain's Bezier polynomials replaced outright
TEST(HybridParameters, BezierCoefficientsMayNameTheFilesParameters) {
  const std::string source = std::string(EOM_SOURCE_DIR) + "/examples/three_link_walking.yaml";
  std::ifstream in(source);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const HybridFile plain = read_hybrid_yaml(source);
  const Eigen::MatrixXd alpha = plain.system.domains[0].controller.bezier_alpha;
  ASSERT_GE(alpha.cols(), 4);
  // the torso's third coefficient (impact invariance keeps it) as a parameter of the file, the phase's end too
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"[0, 0, 0.2, 0.2]", "[0, 0, torso_mid, 0.2]"},
                                 {"phase: pi + 0.2 ", "phase: pi + lead "}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  text = "parameters: {lead: 0.2, tilt: 0.1, torso_mid: 2 * tilt}\n" + text;
  const std::string path = write("three_link_parameters.yaml", text);
  std::filesystem::copy_file(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml", ::testing::TempDir() + "eom_rabbit/three_link.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const HybridFile same = read_hybrid_yaml(path);
  EXPECT_EQ(same.system.domains[0].controller.bezier_alpha, alpha);
  const HybridFile changed = read_hybrid_yaml(path, {{"torso_mid", 0.25}});
  EXPECT_EQ(changed.system.domains[0].controller.bezier_alpha(0, 2), 0.25);
  EXPECT_EQ(changed.system.domains[0].controller.theta_minus, plain.system.domains[0].controller.theta_minus);
  EXPECT_NEAR(same.system.domains[0].controller.theta_minus, std::numbers::pi + 0.2, 1e-15);
  const HybridFile tilted = read_hybrid_yaml(path, {{"tilt", 0.11}});
  EXPECT_NEAR(tilted.system.domains[0].controller.bezier_alpha(0, 2), 0.22, 1e-15);  // a parameter of one before
  try {
    read_hybrid_yaml(path, {{"torso_mdi", 0.25}});
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'torso_mdi' (did you mean 'torso_mid'?)"), std::string::npos) << e.what();
  }
  // the coefficients replaced from outside: the end ones kept, alpha_0, alpha_1 from impact invariance
  BezierOverride b;
  b.alpha = alpha;
  b.alpha(1, alpha.cols() - 2) += 0.01;
  const HybridFile replaced = read_hybrid_yaml(source, {}, "", {{plain.system.domains[0].name, b}});
  const Eigen::MatrixXd& got = replaced.system.domains[0].controller.bezier_alpha;
  EXPECT_EQ(got(1, alpha.cols() - 2), b.alpha(1, alpha.cols() - 2));
  EXPECT_EQ(got.rightCols(1), alpha.rightCols(1));
  EXPECT_THROW(read_hybrid_yaml(source, {}, "", {{"nowhere", b}}), ArgumentError);
  b.alpha = Eigen::MatrixXd::Zero(1, 4);
  EXPECT_THROW(read_hybrid_yaml(source, {}, "", {{plain.system.domains[0].name, b}}), ArgumentError);
}

// The guess from the file's own motion: the seed biped's hand-designed HZD
// gait, one step simulated, is the start of its optimal gait's design
TEST(SimulationGuess, TheHandDesignedGaitStartsTheOptimalOne) {
  const std::string examples = std::string(EOM_SOURCE_DIR) + "/examples/";
  std::ifstream walking(examples + "three_link_walking.yaml"), optimal(examples + "three_link_optimal.yaml");
  std::string text((std::istreambuf_iterator<char>(walking)), std::istreambuf_iterator<char>());
  std::string design((std::istreambuf_iterator<char>(optimal)), std::istreambuf_iterator<char>());
  text.replace(text.find("model: three_link.yaml"), 22, "model: " + examples + "three_link.yaml");
  design = design.substr(design.find("optimize:"));
  design = design.substr(0, design.find("  guess:")) + "  guess: simulation\n";
  const auto at = design.find("intervals: 40");
  ASSERT_NE(at, std::string::npos);
  design.replace(at, 13, kSanitized ? "intervals: 12" : "intervals: 20");
  const HybridFile h = read_hybrid_yaml(write("walking_designed.yaml", text + "\n" + design));
  ASSERT_TRUE(h.has_design);
  const PhaseTrajectory& g = h.design.guess.phases.at(0);
  // the first step from the file's start on the zero dynamics: about the gait's period, the outputs' torques
  EXPECT_GT(g.duration, 0.3);
  EXPECT_LT(g.duration, 0.6);
  EXPECT_GT(g.u.cwiseAbs().maxCoeff(), 1);
  EXPECT_GT(g.t.size(), 30);
  GaitProgram program(h.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(h.design.guess), h.design.solver);
  ASSERT_TRUE(s.converged) << s.status;
  EXPECT_LT(s.cost / 0.397339, 0.5 * 504.93);  // below half the hand-designed gait's, as from the straight line
  // a file that does not walk from its start says so
  std::string passive = text;
  passive.replace(passive.find("type: hzd"), 9, "type: passive");
  passive = passive.substr(0, passive.find("      phase: q1 + q3")) + passive.substr(passive.find("transitions:"));
  try {
    passive.replace(passive.find("initial: {domain: single_support}"), 33,
                    "initial: {domain: single_support, q: [0, 1, 2.9416, 3.3416, 0.2], qd: [0, 0, -1, 0, 0]}");
    read_hybrid_yaml(write("passive_designed.yaml", passive + "\n" + design));
    ADD_FAILURE() << "a falling guess was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guess simulation"), std::string::npos) << e.what();
  }
}

// The cost of transport as the objective (cost: {transport: w}): its exact
// gradient passes IPOPT's checker, and its optimum walks RABBIT at 0.75 m/s
// for less mechanical work per metre than the least-torque gait's
TEST(RabbitGait, TheCostOfTransportAsTheObjective) {
  REQUIRE_RABBIT();
  std::ifstream in(kFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("model: ../../shared/robots/rabbit.urdf"), 38, "model: " + kRobots + "/rabbit.urdf");
  text += "  cost: {input: 0.001, transport: 1}\n";
  HybridFile h = read_hybrid_yaml(write("rabbit_transport.yaml", text));
  {
    GaitDesign small = h.design;
    small.problem.phases[0].intervals = 4;
    GaitProgram program(small.problem);
    SolveOptions options;
    options.check_derivatives = true;
    options.max_iterations = 0;
    EXPECT_EQ(solve_gait(program, program.initial_point(small.guess), options).derivative_errors, 0);
  }
  if (kSanitized) GTEST_SKIP() << "the solve (237 iterations) is the Release half's";
  GaitProgram program(h.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(h.design.guess), h.design.solver);
  ASSERT_TRUE(s.converged) << s.status;
  const GaitSummary sum = summarize_gait(program, s);
  EXPECT_NEAR(sum.speed, 0.75, 1e-8);
  EXPECT_LT(sum.cost_of_transport, 0.30);  // measured 0.2572; the least-torque gait's 0.3458
  // the objective holds the work per weight (cost of transport times the step) and a little torque
  EXPECT_GT(s.cost, sum.cost_of_transport * sum.step);
  EXPECT_LT(s.cost, sum.cost_of_transport * sum.step + 0.001 * 1000);
}

// FROST's RABBIT problem: converges, meets its constraints, and the HZD
// controller it writes walks the optimiser's gait
TEST(RabbitGait, TheProgramsDerivativesPassIpoptsChecker) {
  REQUIRE_RABBIT();
  HybridFile source = read_hybrid_yaml(kFile);
  source.design.problem.phases[0].intervals = kSanitized ? 4 : 10;  // the rows' code is the same at any size
  GaitProgram program(source.design.problem);
  SolveOptions options;
  options.check_derivatives = true;
  options.max_iterations = 0;
  const GaitSolution s = solve_gait(program, program.initial_point(source.design.guess), options);
  EXPECT_EQ(s.derivative_errors, 0) << s.derivative_check_report;
}

TEST(RabbitGait, FrostsProblemConvergesAndItsControllerWalks) {
  REQUIRE_RABBIT();
  HybridFile source = read_hybrid_yaml(kFile);
  ASSERT_TRUE(source.has_design);
  GaitDesign& d = source.design;
  EXPECT_EQ(d.problem.phases[0].intervals, 10);  // FROST's grid
  GaitProgram program(d.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(d.guess), d.solver);
  ASSERT_TRUE(s.converged) << s.status << "; worst: " << (s.worst_row >= 0 ? program.describe(s.worst_row) : "");
  const PhaseTrajectory& t = s.phases[0];
  EXPECT_GE(t.duration, 0.25 - 1e-9);
  EXPECT_LE(t.duration, 0.75 + 1e-9);
  const Model& m = d.problem.system.model;
  // average speed 0.75 m/s: the hip's advance over the step's duration
  const double advance = t.q(0, t.q.cols() - 1) - t.q(0, 0);
  const GaitSummary sum = summarize_gait(program, s);
  EXPECT_NEAR(sum.speed, 0.75, 1e-8);
  EXPECT_NEAR(advance / t.duration, 0.75, 1e-5);  // the hip's: the stance toe drifts by the scheme's error
  EXPECT_GT(sum.cost_of_transport, 0);
  EXPECT_LE(t.u.cwiseAbs().maxCoeff(), 100 + 1e-6);
  // the ground pushes and holds the toe inside mu = 0.6
  for (Eigen::Index k = 0; k < t.contact_force.cols(); ++k) {
    const double tangential = t.contact_force(0, k), normal = t.contact_force(1, k);
    EXPECT_GE(normal, -1e-6);
    EXPECT_LE(std::abs(tangential), 0.6 * normal + 1e-6);
  }
  // the impact's impulse pushes and stays inside the cone (rows of the program)
  Data data(m);
  {
    const Eigen::Index last = t.q.cols() - 1;
    compute_impact(m, data, t.q.col(last), t.qd.col(last), m.contacts({"left_toe"}));
    const double tangential = data.contact_impulse[m.contact_row[1]], normal = data.contact_impulse[m.contact_row[1] + 1];
    EXPECT_GT(normal, 0);
    EXPECT_LE(std::abs(tangential), 0.6 * normal * (1 + 1e-6));
  }
  // mid-step clearance of the swing toe
  const Eigen::Index mid = t.q.cols() / 2;
  compute_contact_kinematics(m, data, t.q.col(mid), t.qd.col(mid));
  EXPECT_GE(data.contact_p_W(1, 1), 0.1 - 1e-6);
  std::cout << "RABBIT: cost " << s.cost << ", duration " << t.duration << " s, step " << advance << " m, " << s.iterations << " iterations, "
            << s.seconds << " s\n";

  const std::string path = write("rabbit_gait.yaml", "");
  std::ofstream(path) << hzd_hybrid_yaml(source, program, s, path);
  const HybridFile h = read_hybrid_yaml(path);
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  EXPECT_TRUE(g.stable);
  test::expect_walks(h, g, kSanitized ? 5 : 20);  // eom simulate walks it, every check on
  // the outputs vanish at the nodes, not between them: the controller's gait
  // is the optimum's up to the mesh (docs/optimization.md)
  EXPECT_NEAR(g.period, t.duration, t.duration * (kSanitized ? 2e-2 : 1e-2));
  EXPECT_NEAR(g.step_length, advance, advance * 2e-2);
  std::cout << "RABBIT's written controller: period " << g.period << " (optimiser " << t.duration << "), spectral radius "
            << g.spectral_radius << "\n";
}

}  // namespace
}  // namespace eom::rabbit_test
