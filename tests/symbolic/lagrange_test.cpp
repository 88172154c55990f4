// Tests symbolic/lagrange.hpp: the energy route reproduces seed 000 problem
// 1.2 (d) (absolute coordinates) at both configurations, agrees with the model
// route in both coordinate sets, and rejects bad energy files at their line.
#include <gtest/gtest.h>

#include <numbers>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/files/energy_file.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/symbolic_eval.hpp"

namespace eom {
namespace {

constexpr double kPrinted = 0.5e-4 + 1e-12;

Eigen::MatrixXd mat(std::initializer_list<std::initializer_list<double>> r) { return test::matrix(r); }

struct AbsoluteCase {
  const char* name;
  std::vector<double> q, qd;  // q̃, q̃dot as the seed's code computes them: T q + d, T qd
  Eigen::MatrixXd D, C, G, B, Cqd;
};

void PrintTo(const AbsoluteCase& c, std::ostream* os) { *os << c.name; }

std::vector<double> absolute(const std::vector<double>& q) {  // q̃ = T q + d
  const double pi = std::numbers::pi;
  return {q[0], q[1], q[2] + q[4] - pi, pi - q[3] - q[4], q[4]};
}
std::vector<double> absolute_rate(const std::vector<double>& qd) {
  return {qd[0], qd[1], qd[2] + qd[4], -qd[3] - qd[4], qd[4]};
}

const double kDeg = std::numbers::pi / 180;
const Eigen::MatrixXd kB = mat({{0, 0}, {0, 0}, {1, 0}, {0, -1}, {-1, -1}});

AbsoluteCase case_1() {
  const std::vector<double> q = {0.5, std::sqrt(3.0) / 2, 150 * kDeg, 120 * kDeg, 30 * kDeg};
  const std::vector<double> qd = {-0.8049, -0.4430, 0.0938, 0.9150, 0.9298};
  return {"config_i", absolute(q), absolute_rate(qd),
          mat({{20, 0, -2.5, 2.1651, 2.1651}, {0, 20, 0, 1.25, -1.25}, {-2.5, 0, 1.75, 0, 0},
               {2.1651, 1.25, 0, 1.75, 0}, {2.1651, -1.25, 0, 0, 1.625}}),
          mat({{0, 0, 0, 2.3060, -1.1623}, {0, 0, 2.5590, -3.9941, -2.0131}, {0, 0, 0, 0, 0},
               {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}),
          mat({{0}, {196.2}, {0}, {12.2625}, {-12.2625}}), kB, mat({{-5.3348}, {8.1160}, {0}, {0}, {0}})};
}

AbsoluteCase case_2() {
  const std::vector<double> q = {0.3420, 0.9397, 170 * kDeg, 20 * kDeg, 30 * kDeg};
  const std::vector<double> qd = {-0.1225, -0.2369, 0.5310, 0.5904, 0.6263};
  return {"config_ii", absolute(q), absolute_rate(qd),
          mat({{20, 0, -2.3492, -1.6070, 2.1651}, {0, 20, 0.8551, 1.9151, -1.25}, {-2.3492, 0.8551, 1.75, 0, 0},
               {-1.6070, 1.9151, 0, 1.75, 0}, {2.1651, -1.25, 0, 0, 1.625}}),
          mat({{0, 0, 0.9895, 2.3301, -0.7829}, {0, 0, 2.7188, 1.9552, -1.3560}, {0, 0, 0, 0, 0},
               {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}),
          mat({{0}, {196.2}, {8.3880}, {18.7872}, {-12.2625}}), kB, mat({{-2.1802}, {-0.0817}, {0}, {0}, {0}})};
}

class SeedAbsolute : public ::testing::TestWithParam<AbsoluteCase> {};

// Seed 000 1.2 (c), (d). C̃ is evaluated at q̃dot, as the printed numbers are
// (the listing's C̃(q̇) is wrong, DISCREPANCIES 000 #6).
TEST_P(SeedAbsolute, EnergyRouteGivesTheSeedsNumbers) {
  const AbsoluteCase& c = GetParam();
  const Equations eq = lagrange_equations(read_energy_yaml(EOM_SOURCE_DIR "/examples/three_link_absolute_energy.yaml"));
  const GiNaC::lst at = eq.point(c.q, c.qd);
  EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("D"), at), c.D, kPrinted);
  EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("C"), at), c.C, kPrinted);
  EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("G"), at), c.G, kPrinted);
  EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("B"), at), c.B, 0.0);
  EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("Cqd"), at), c.Cqd, kPrinted);
}

TEST_P(SeedAbsolute, StateMapIsTheSeeds) {  // 1.2 (c)
  const AbsoluteCase& c = GetParam();
  const std::vector<double> expected_1 = {0.5, 0.8660, 0, 0.5236, 0.5236}, expected_2 = {0.3420, 0.9397, 0.3491, 2.2689, 0.5236};
  const std::vector<double>& expected = std::string(c.name) == "config_i" ? expected_1 : expected_2;
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(c.q[k], expected[k], kPrinted);
}

INSTANTIATE_TEST_SUITE_P(Seed000, SeedAbsolute, ::testing::Values(case_1(), case_2()),
                         [](const auto& info) { return std::string(info.param.name); });

// Energy route and model route give the same D, C, G, B, in both coordinate sets.
void expect_routes_agree(const Equations& energy, const Equations& model, unsigned seed) {
  std::mt19937 rng(seed);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, 5, 3), qd = test::random_vector(rng, 5, 2);
    const std::vector<double> qv(q.data(), q.data() + 5), qdv(qd.data(), qd.data() + 5);
    const GiNaC::lst a = energy.point(qv, qdv), b = model.point(qv, qdv);
    for (const char* t : {"T", "U", "D", "C", "Cqd", "G", "B"}) {
      const Eigen::MatrixXd x = test::value_of(energy.terms.at(t), a), y = test::value_of(model.terms.at(t), b);
      EXPECT_MATRIX_NEAR(x, y, 1e-12 * (1 + y.cwiseAbs().maxCoeff())) << t;
    }
  }
}

TEST(Lagrange, AgreesWithModelRouteInAbsoluteCoordinates) {
  const Equations energy = lagrange_equations(read_energy_yaml(EOM_SOURCE_DIR "/examples/three_link_absolute_energy.yaml"));
  const SymbolicModel sm = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/three_link_absolute.yaml"), {});
  expect_routes_agree(energy, derive_equations(sm), 4);
}

TEST(Lagrange, AgreesWithModelRouteInRelativeCoordinates) {
  // the energies of the model route, fed back through the energy route
  const SymbolicModel sm = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml"), {});
  const Equations model = derive_equations(sm);
  EnergySpec spec;
  spec.name = "three_link";
  spec.q = sm.q;
  spec.qd = sm.qd;
  spec.T = model.terms.at("T")(0, 0);
  spec.U = model.terms.at("U")(0, 0);
  spec.inputs = {{"q1", sm.q[2], {}}, {"q2", sm.q[3], {}}};
  expect_routes_agree(lagrange_equations(spec), model, 5);
}

struct BadEnergy {
  const char* name;
  std::string text;
  int line;
  const char* message;
};
void PrintTo(const BadEnergy& b, std::ostream* os) { *os << b.name; }

class LagrangeBadFile : public ::testing::TestWithParam<BadEnergy> {};

TEST_P(LagrangeBadFile, OneMessageAtTheLine) {
  const BadEnergy& bad = GetParam();
  try {
    lagrange_equations(read_energy_yaml_string(bad.text, "energy.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string error = e.what();
    EXPECT_EQ(error.rfind("energy.yaml:" + std::to_string(bad.line) + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(bad.message), std::string::npos) << error;
  }
}

const std::string kPendulum = "parameters: {m: 1, l: 2, g: 9.81}\n"   // 1
                              "coordinates: [th]\n"                    // 2
                              "kinetic_energy: m*l^2*thdot^2/2\n"      // 3
                              "potential_energy: -m*g*l*cos(th)\n"     // 4
                              "actuated: [th]\n";                      // 5

std::string with(const std::string& from, const std::string& to) {
  std::string s = kPendulum;
  s.replace(s.find(from), from.size(), to);
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LagrangeBadFile,
    ::testing::Values(
        BadEnergy{"unparsable", with("m*l^2*thdot^2/2", "m*l^2*(thdot^2/2"), 3, "unclosed '(' (column 7)"},
        BadEnergy{"unknown_symbol", with("-m*g*l*cos(th)", "-m*g*L*cos(th)"), 4, "unknown symbol 'L' (did you mean 'l'?)"},
        BadEnergy{"coordinate_twice", with("[th]\nkinetic", "[th, th]\nkinetic"), 2, "named twice"},
        BadEnergy{"not_quadratic", with("m*l^2*thdot^2/2", "m*l^2*thdot^2/2 + thdot"), 3, "not a quadratic form"},
        BadEnergy{"velocity_in_U", with("-m*g*l*cos(th)", "-m*g*l*cos(th) + thdot^2"), 4, "depends on a velocity"},
        BadEnergy{"velocity_in_actuated", with("actuated: [th]", "actuated: [th + thdot]"), 5, "depends on a velocity"},
        BadEnergy{"unknown_key", with("actuated:", "actuator:"), 5, "did you mean 'actuated'?"},
        BadEnergy{"not_trig_polynomial", with("-m*g*l*cos(th)", "-m*g*l*cos(th^2)"), 4, "potential_energy"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Lagrange, PendulumClosedForm) {
  const Equations eq = lagrange_equations(read_energy_yaml_string(kPendulum, "pendulum.yaml"), {true, {}});
  const GiNaC::lst at = eq.point({0.7}, {1.3});
  EXPECT_NEAR(test::value_of(eq.terms.at("D")(0, 0), at), 4.0, 1e-14);
  EXPECT_NEAR(test::value_of(eq.terms.at("G")(0, 0), at), 9.81 * 2 * std::sin(0.7), 1e-14);
  EXPECT_NEAR(test::value_of(eq.terms.at("C")(0, 0), at), 0.0, 1e-14);
}

}  // namespace
}  // namespace eom
