// Tests every number of seed 000 problem 1.1 (a)-(e): the three-link biped
// of examples/three_link.yaml at the seed's two configurations.
//
// The seed prints MATLAB short format (4 decimals, trailing zeros dropped), so
// each value is asserted to within half a unit of its last printed decimal.
// Departures from the print, per ../shared/seeds/DISCREPANCIES.md:
// - C1, C2 are printed as 4x5 matrices: C is 5x5 and rows 3-5 are zero
//   (DISCREPANCIES 000 #2); the test asserts all 25 entries.
// - C qd is not printed; the values asserted are C q̃d from 1.2(d), which must be
//   equal (DISCREPANCIES 000 #7).
// - Configuration (ii) uses the printed decimals x = 0.3420, y = 0.9397 as the
//   seed's code does (DISCREPANCIES 000 #9).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

constexpr double kPrinted = 0.5e-4 + 1e-12;  // half a unit in the 4th decimal
constexpr double kDeg = std::numbers::pi / 180;

struct SeedCase {
  const char* name;
  Eigen::VectorXd q, qd;
  Eigen::MatrixXd P, Pdot;
  double T, U;
  Eigen::MatrixXd D, C;
  Eigen::VectorXd Cqd, G;
};
void PrintTo(const SeedCase& c, std::ostream* os) { *os << c.name; }


Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index k = 0;
  for (double x : v) out[k++] = x;
  return out;
}

Eigen::MatrixXd mat(std::initializer_list<std::initializer_list<double>> r) { return test::matrix(r); }

SeedCase configuration_1() {
  SeedCase s;
  s.name = "(i)";
  s.q = vec({0.5, std::sqrt(3.0) / 2, 150 * kDeg, 120 * kDeg, 30 * kDeg});
  s.qd = vec({-0.8049, -0.4430, 0.0938, 0.9150, 0.9298});
  s.P = mat({{0.5, 0.75, 0.625}, {0.366, 0.433, 1.0825}, {0, 0, 0}});
  s.Pdot = mat({{-1.3167, -1.6037, -0.6036}, {-0.4430, -0.9042, -0.5592}, {0, 0, 0}});
  s.T = 18.2289;
  s.U = 145.3892;
  s.D = mat({{20, 0, -2.5, -2.1651, -2.5},
             {0, 20, 0, -1.25, -2.5},
             {-2.5, 0, 1.75, 0, 1.75},
             {-2.1651, -1.25, 0, 1.75, 1.75},
             {-2.5, -2.5, 1.75, 1.75, 5.125}});
  s.C = mat({{0, 0, 0, -2.3060, -3.4682},
             {0, 0, 2.559, 3.9941, 4.54},
             {0, 0, 0, 0, 0},
             {0, 0, 0, 0, 0},
             {0, 0, 0, 0, 0}});
  s.Cqd = vec({-5.3348, 8.1160, 0, 0, 0});
  s.G = vec({0, 196.2, 0, -12.2625, -24.525});
  return s;
}

SeedCase configuration_2() {
  SeedCase s;
  s.name = "(ii)";
  s.q = vec({0.3420, 0.9397, 170 * kDeg, 20 * kDeg, 30 * kDeg});
  s.qd = vec({-0.1225, -0.2369, 0.5310, 0.5904, 0.6263});
  s.P = mat({{0.171, 0.725, 0.467}, {0.4699, 1.2611, 1.1562}, {0, 0, 0}});
  s.Pdot = mat({{-0.6663, 0.2685, 0.0131}, {-0.0390, -0.7029, -0.3152}, {0, 0, 0}});
  s.T = 3.9277;
  s.U = 198.3268;
  s.D = mat({{20, 0, -2.3492, 1.607, 1.4228},
             {0, 20, 0.8551, -1.9151, -2.3101},
             {-2.3492, 0.8551, 1.75, 0, 1.75},
             {1.607, -1.9151, 0, 1.75, 1.75},
             {1.4228, -2.3101, 1.75, 1.75, 5.125}});
  s.C = mat({{0, 0, 0.9895, -2.3301, -2.1234},
             {0, 0, 2.7188, -1.9552, -0.5924},
             {0, 0, 0, 0, 0},
             {0, 0, 0, 0, 0},
             {0, 0, 0, 0, 0}});
  s.Cqd = vec({-2.1802, -0.0817, 0, 0, 0});
  s.G = vec({0, 196.2, 8.388, -18.7872, -22.6617});
  return s;
}

class SeedThreeLink : public ::testing::TestWithParam<SeedCase> {
 protected:
  Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
};

TEST_P(SeedThreeLink, ModelIsTheSeedsRobot) {
  EXPECT_EQ(model.nq, 5);
  EXPECT_EQ(model.nu, 2);
  EXPECT_EQ(model.coordinate_name, (std::vector<std::string>{"x", "y", "q1", "q2", "q3"}));
  ASSERT_EQ(model.body_link.size(), 3u);
  EXPECT_EQ(model.link_name[model.body_link[0]], "leg1");
  EXPECT_EQ(model.link_name[model.body_link[2]], "torso");
  EXPECT_DOUBLE_EQ(model.total_mass(), 20.0);
}

TEST_P(SeedThreeLink, CentreOfMassPositionsAndVelocities) {  // 1.1 (a), (b)
  const SeedCase& s = GetParam();
  Data data(model);
  compute_velocities(model, data, s.q, s.qd);
  EXPECT_MATRIX_NEAR(data.P, s.P, kPrinted);
  EXPECT_MATRIX_NEAR(data.Pdot, s.Pdot, kPrinted);
}

TEST_P(SeedThreeLink, Energies) {  // 1.1 (c), (d)
  const SeedCase& s = GetParam();
  Data data(model);
  EXPECT_NEAR(compute_kinetic_energy(model, data, s.q, s.qd), s.T, kPrinted);
  EXPECT_NEAR(compute_potential_energy(model, data, s.q), s.U, kPrinted);
}

TEST_P(SeedThreeLink, DynamicalModel) {  // 1.1 (e)
  const SeedCase& s = GetParam();
  Data data(model);
  EXPECT_MATRIX_NEAR(compute_mass_matrix(model, data, s.q), s.D, kPrinted);
  EXPECT_MATRIX_NEAR(compute_coriolis_matrix(model, data, s.q, s.qd), s.C, kPrinted);
  EXPECT_MATRIX_NEAR(compute_coriolis_vector(model, data, s.q, s.qd), s.Cqd, kPrinted);
  EXPECT_MATRIX_NEAR(compute_gravity(model, data, s.q), s.G, kPrinted);
  const Eigen::MatrixXd B = mat({{0, 0}, {0, 0}, {1, 0}, {0, 1}, {0, 0}});
  EXPECT_MATRIX_NEAR(model.input_matrix, B, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Seed000, SeedThreeLink,
                         ::testing::Values(configuration_1(), configuration_2()),
                         [](const auto& info) { return info.index == 0 ? "config_i" : "config_ii"; });

// The seed's closed forms (1.1 (e), as corrected in DISCREPANCIES 000 #1), at
// random states: D(1,3) = 5/2 cos(q1+q3), D(3,3) = 7/4, D(5,5) = 41/8,
// G(2) = 981/5, G(5) = -981/40 (sin(q1+q3) + sin(q2+q3) + sin q3).
TEST(SeedThreeLinkClosedForm, EntriesAtRandomStates) {
  const Model model = load_model(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Data data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-4, 4);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = vec({angle(rng), angle(rng), angle(rng), angle(rng), angle(rng)});
    const double q1 = q[2], q2 = q[3], q3 = q[4];
    const Eigen::MatrixXd& D = compute_mass_matrix(model, data, q);
    EXPECT_NEAR(D(0, 2), 2.5 * std::cos(q1 + q3), 1e-12);
    EXPECT_NEAR(D(0, 3), 2.5 * std::cos(q2 + q3), 1e-12);
    EXPECT_NEAR(D(1, 2), -2.5 * std::sin(q1 + q3), 1e-12);
    EXPECT_NEAR(D(0, 4), 2.5 * (std::cos(q1 + q3) + std::cos(q2 + q3) + std::cos(q3)), 1e-12);
    EXPECT_NEAR(D(2, 2), 1.75, 1e-12);
    EXPECT_NEAR(D(2, 3), 0.0, 1e-12);
    EXPECT_NEAR(D(2, 4), 1.75, 1e-12);
    EXPECT_NEAR(D(4, 4), 41.0 / 8, 1e-12);
    const Eigen::VectorXd& G = compute_gravity(model, data, q);
    EXPECT_NEAR(G(1), 981.0 / 5, 1e-12);
    EXPECT_NEAR(G(2), -981.0 / 40 * std::sin(q1 + q3), 1e-12);
    EXPECT_NEAR(G(4), -981.0 / 40 * (std::sin(q1 + q3) + std::sin(q2 + q3) + std::sin(q3)), 1e-12);
  }
}

}  // namespace
}  // namespace eom
