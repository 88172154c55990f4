// Tests symbolic/change_of_coordinates.hpp: seed 000 problem 1.2 (a)-(f) at
// both configurations (with the seed's misprints asserted correctly), the
// transformed closed forms equal a direct derivation in absolute coordinates,
// and identities for a nonlinear map: Dt definite, Dt-dot - 2 Ct skew, the
// transformed equations of motion equal J^T times the old, energy invariant.
#include <gtest/gtest.h>

#include <numbers>


#include "eom/algorithm/eigenvalues.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/change_of_coordinates.hpp"
#include "eom/symbolic/derive.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/symbolic_eval.hpp"

namespace eom {
namespace {

constexpr double kPrintedDigits = 0.5e-4 + 1e-12;
const std::string kSeedMap = "x, y, th1 = q1 + q3 - pi, th2 = pi - q2 - q3, th3 = q3";

struct Biped {
  ModelSpec spec = read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  Model model = build_model(spec);
  std::vector<GiNaC::symbol> q;
  Biped() {
    for (const auto& c : model.coordinate_name) q.push_back(spec.coordinate_symbols.at(c));
  }
};

TEST(ChangeOfCoordinates, SeedMapIsAffineWithDeterminantMinusOne) {  // 1.2 (a), DISCREPANCIES #3, #4
  const Biped b;
  const CoordinateMap map = parse_coordinate_map(kSeedMap, b.q, {});
  ASSERT_TRUE(map.affine);
  EXPECT_TRUE((map.T.determinant() + 1).is_zero()) << "det T is -1, not 1 as the seed says";
  const int T[5][5] = {{1, 0, 0, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 1}, {0, 0, 0, -1, -1}, {0, 0, 0, 0, 1}};
  const int Ti[5][5] = {{1, 0, 0, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, -1}, {0, 0, 0, -1, -1}, {0, 0, 0, 0, 1}};
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      EXPECT_TRUE((map.T(r, c) - T[r][c]).is_zero());
      EXPECT_TRUE((map.T_inverse(r, c) - Ti[r][c]).is_zero());
    }
  // q = T^-1 qt + (0, 0, pi, pi, 0): +pi in q1, where the seed's display has -pi
  EXPECT_TRUE((map.inverse[2] - (map.new_q[2] - map.new_q[4] + GiNaC::Pi)).expand().is_zero()) << map.inverse[2];
  EXPECT_TRUE((map.inverse[3] - (GiNaC::Pi - map.new_q[3] - map.new_q[4])).expand().is_zero()) << map.inverse[3];
}

struct SeedState {
  const char* name;
  std::vector<double> q, qd, qt, qtd;
  Eigen::MatrixXd D, C;
  Eigen::VectorXd G, Cqd;
};
void PrintTo(const SeedState& s, std::ostream* os) { *os << s.name; }

Eigen::MatrixXd rows(std::initializer_list<std::initializer_list<double>> r) { return test::matrix(r); }

const double kDegree = std::numbers::pi / 180;

class SeedTransform : public ::testing::TestWithParam<SeedState> {};

// 1.2 (c), (d), (f): C~ at qt-dot (the listing's C~(qdot) is wrong, DISCREPANCIES #6)
TEST_P(SeedTransform, NumbersAtTheSeedsStates) {
  const SeedState& s = GetParam();
  const Biped b;
  const CoordinateMap map = parse_coordinate_map(kSeedMap, b.q, {});
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.q.data(), 5), qd = Eigen::Map<const Eigen::VectorXd>(s.qd.data(), 5);
  const TransformedState t = transform_at_state(b.model, map, q, qd);
  EXPECT_MATRIX_NEAR(t.qt, Eigen::Map<const Eigen::VectorXd>(s.qt.data(), 5), kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.qtd, Eigen::Map<const Eigen::VectorXd>(s.qtd.data(), 5), kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.D, s.D, kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.C, s.C, kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.G, s.G, kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.Cqd, s.Cqd, kPrintedDigits);
  EXPECT_MATRIX_NEAR(t.B, rows({{0, 0}, {0, 0}, {1, 0}, {0, -1}, {-1, -1}}), 1e-15);
  // 1.2 (e), (f) as the seed writes them for this affine map: T^-T D T^-1, T^-T G, T^-T B
  Data data(b.model);
  const Eigen::MatrixXd Ti = t.J;
  EXPECT_MATRIX_NEAR(t.D, Eigen::MatrixXd(Ti.transpose() * compute_mass_matrix(b.model, data, q) * Ti), 1e-12);
  // the seed's printed C~ = T^-1 C T^-1 agrees here only by accident (DISCREPANCIES #5)
  const Eigen::MatrixXd C = compute_coriolis_matrix(b.model, data, q, qd);
  EXPECT_MATRIX_NEAR(t.C, Eigen::MatrixXd(Ti.transpose() * C * Ti), 1e-12);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(Ti * C * Ti), Eigen::MatrixXd(Ti.transpose() * C * Ti), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Seed000, SeedTransform,
    ::testing::Values(
        SeedState{"config_i",
                  {0.5, std::sqrt(3.0) / 2, 150 * kDegree, 120 * kDegree, 30 * kDegree},
                  {-0.8049, -0.4430, 0.0938, 0.9150, 0.9298},
                  {0.5, 0.8660, 0, 0.5236, 0.5236},
                  {-0.8049, -0.4430, 1.0236, -1.8448, 0.9298},
                  rows({{20, 0, -2.5, 2.1651, 2.1651}, {0, 20, 0, 1.25, -1.25}, {-2.5, 0, 1.75, 0, 0}, {2.1651, 1.25, 0, 1.75, 0}, {2.1651, -1.25, 0, 0, 1.625}}),
                  rows({{0, 0, 0, 2.3060, -1.1623}, {0, 0, 2.5590, -3.9941, -2.0131}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}),
                  rows({{0}, {196.2}, {0}, {12.2625}, {-12.2625}}),
                  rows({{-5.3348}, {8.1160}, {0}, {0}, {0}})},
        SeedState{"config_ii",
                  {0.3420, 0.9397, 170 * kDegree, 20 * kDegree, 30 * kDegree},
                  {-0.1225, -0.2369, 0.5310, 0.5904, 0.6263},
                  {0.3420, 0.9397, 0.3491, 2.2689, 0.5236},
                  {-0.1225, -0.2369, 1.1573, -1.2167, 0.6263},
                  rows({{20, 0, -2.3492, -1.6070, 2.1651}, {0, 20, 0.8551, 1.9151, -1.25}, {-2.3492, 0.8551, 1.75, 0, 0}, {-1.6070, 1.9151, 0, 1.75, 0}, {2.1651, -1.25, 0, 0, 1.625}}),
                  rows({{0, 0, 0.9895, 2.3301, -0.7829}, {0, 0, 2.7188, 1.9552, -1.3560}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}),
                  rows({{0}, {196.2}, {8.3880}, {18.7872}, {-12.2625}}),
                  rows({{-2.1802}, {-0.0817}, {0}, {0}, {0}})}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ChangeOfCoordinates, ClosedFormsEqualDirectAbsoluteDerivation) {
  const Biped b;
  const CoordinateMap map = parse_coordinate_map(kSeedMap, b.q, {});
  const SymbolicModel sm = build_symbolic_model(b.spec, {});
  const Equations transformed = transform_equations(derive_equations(sm), map);
  const SymbolicModel absolute = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/three_link_absolute.yaml"), {});
  const Equations direct = derive_equations(absolute);
  std::mt19937 rng(12);
  for (int s = 0; s < 30; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, 5, 3), qd = test::random_vector(rng, 5, 2);
    const std::vector<double> qv(q.data(), q.data() + 5), qdv(qd.data(), qd.data() + 5);
    const GiNaC::lst a = transformed.point(qv, qdv), d = direct.point(qv, qdv);
    for (const char* t : {"T", "U", "D", "C", "Cqd", "G", "B"}) {
      const Eigen::MatrixXd x = test::value_of(transformed.terms.at(t), a), y = test::value_of(direct.terms.at(t), d);
      EXPECT_MATRIX_NEAR(x, y, 1e-12 * (1 + y.cwiseAbs().maxCoeff())) << t;
    }
  }
}

// A nonlinear map on a random tree: qt_k = q_k + 0.3 sin(q_{k-1}) (invertible: triangular).
TEST(ChangeOfCoordinates, NonlinearMapIdentities) {
  for (int nlink = 2; nlink <= 6; ++nlink) {
    const unsigned seed = 900u + static_cast<unsigned>(nlink);
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const ModelSpec spec = test::random_model_spec(rng, nlink);
    const Model model = build_model(spec);
    if (model.nq < 2) continue;
    std::vector<GiNaC::symbol> q;
    for (const auto& c : model.coordinate_name) q.push_back(spec.coordinate_symbols.at(c));
    std::string to = "r0 = " + q[0].get_name();
    for (int k = 1; k < model.nq; ++k) to += ", r" + std::to_string(k) + " = " + q[k].get_name() + " + 0.3*sin(" + q[k - 1].get_name() + ")";
    const CoordinateMap map = parse_coordinate_map(to, q, {});
    EXPECT_FALSE(map.affine);
    const Eigen::VectorXd qv = test::random_vector(rng, model.nq, 2), qd = test::random_vector(rng, model.nv, 1.5),
                          qdd = test::random_vector(rng, model.nv, 1.5);
    const TransformedState t = transform_at_state(model, map, qv, qd);
    // Dt symmetric positive definite, and the same kinetic energy
    EXPECT_GT(symmetric_eigenvalues(t.D)[0], 0);
    EXPECT_NEAR(0.5 * t.qtd.dot(t.D * t.qtd), t.T_energy, 1e-10 * (1 + t.T_energy));
    // Dt-dot - 2 Ct skew, Dt-dot by central differences along the motion
    const double h = 1e-6;
    const Eigen::MatrixXd Ddot = (transform_at_state(model, map, qv + h * qd, qd).D - transform_at_state(model, map, qv - h * qd, qd).D) / (2 * h);
    const Eigen::MatrixXd N = Ddot - 2 * t.C;
    EXPECT_MATRIX_NEAR(N, Eigen::MatrixXd(-N.transpose()), 1e-6 * (1 + Ddot.cwiseAbs().maxCoeff()));
    // Dt qt-ddot + Ct qt-dot + Gt = J^T (D qdd + C qd + G), with qt-ddot = T qdd + T-dot qd
    Eigen::MatrixXd Tdot = (transform_at_state(model, map, qv + h * qd, qd).T - transform_at_state(model, map, qv - h * qd, qd).T) / (2 * h);
    const Eigen::VectorXd qtdd = t.T * qdd + Tdot * qd;
    Data data(model);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, qv, qd, qdd);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(t.D * qtdd + t.Cqd + t.G), Eigen::VectorXd(t.J.transpose() * tau), 1e-6 * (1 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST(ChangeOfCoordinates, BadMaps) {
  const Biped b;
  const auto message = [&](const std::string& to) {
    try {
      parse_coordinate_map(to, b.q, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("x, y, a = q1 + q2, c = 2*q1 + 2*q2, th3 = q3").find("not invertible"), std::string::npos);
  EXPECT_NE(message("x, y, q1").find("expected 5 new coordinates"), std::string::npos);
  EXPECT_NE(message("x, y, a = q1, a = q2, th3 = q3").find("named twice"), std::string::npos);
  EXPECT_NE(message("x, y, a = q1 +, b = q2, c = q3").find("--to: 'q1 +'"), std::string::npos) << message("x, y, a = q1 +, b = q2, c = q3");
  // invertible map, singular at a state: a = q1^3 at q1 = 0
  const CoordinateMap cubic = parse_coordinate_map("x, y, a = q1^3, b = q2, c = q3", b.q, {});
  EXPECT_THROW(transform_at_state(b.model, cubic, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5)), InputError);
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

TEST(ChangeOfCoordinates, StatesMapBothWays) {
  const Biped b;
  // affine: exact
  const CoordinateMap affine = parse_coordinate_map(kSeedMap, b.q, {});
  Eigen::VectorXd q(5), qd(5), back_q, back_qd;
  q << 0.5, 0.8, 2.6, 2.1, 0.5;
  qd << -0.8, -0.4, 0.1, 0.9, 0.9;
  const TransformedState t = transform_at_state(b.model, affine, q, qd);
  old_state(affine, t.qt, t.qtd, Eigen::VectorXd::Zero(5), back_q, back_qd);
  EXPECT_MATRIX_NEAR(back_q, q, 1e-13);
  EXPECT_MATRIX_NEAR(back_qd, qd, 1e-13);
  // nonlinear: Newton's method
  const CoordinateMap curved = parse_coordinate_map("x, y, a = q1 + 0.3*sin(q3), b = q2 - 0.2*cos(q1), c = q3", b.q, {});
  const TransformedState u = transform_at_state(b.model, curved, q, qd);
  old_state(curved, u.qt, u.qtd, Eigen::VectorXd::Zero(5), back_q, back_qd);
  EXPECT_MATRIX_NEAR(back_q, q, 1e-10);
  EXPECT_MATRIX_NEAR(back_qd, qd, 1e-10);
}

}  // namespace
}  // namespace eom
