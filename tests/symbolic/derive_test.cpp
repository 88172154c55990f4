// Tests symbolic/derive.hpp: the closed forms equal the numeric path at 100
// random states per model (the biped, the two-link arm, random trees), equal
// the seed's and the textbook's printed forms, and the regressor reproduces
// inverse dynamics.
#include <gtest/gtest.h>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/symbolic_eval.hpp"

namespace eom {
namespace {

std::vector<double> std_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

double relative_tolerance(const Eigen::MatrixXd& m) { return 1e-12 * (1 + m.cwiseAbs().maxCoeff()); }

// symbolic = numeric for every term at `states` random states
void expect_symbolic_equals_numeric(const ModelSpec& spec, const KeepSymbolic& keep, int states, unsigned seed) {
  const SymbolicModel sm = build_symbolic_model(spec, keep);
  const Equations eq = derive_equations(sm);
  const Model model = build_model(spec);
  Data data(model);
  std::mt19937 rng(seed);
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    const GiNaC::lst at = eq.point(std_vector(q), std_vector(qd));
    compute_velocities(model, data, q, qd);
    const Eigen::MatrixXd P = data.P, Pdot = data.Pdot;
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("P"), at), P, relative_tolerance(P));
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("Pdot"), at), Pdot, relative_tolerance(Pdot));
    const double T = compute_kinetic_energy(model, data, q, qd), U = compute_potential_energy(model, data, q);
    EXPECT_NEAR(test::value_of(eq.terms.at("T")(0, 0), at), T, 1e-12 * (1 + std::abs(T)));
    EXPECT_NEAR(test::value_of(eq.terms.at("U")(0, 0), at), U, 1e-12 * (1 + std::abs(U)));
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("D"), at), D, relative_tolerance(D));
    const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("C"), at), C, relative_tolerance(C));
    const Eigen::VectorXd Cqd = compute_coriolis_vector(model, data, q, qd);
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("Cqd"), at), Cqd, relative_tolerance(Cqd));
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("G"), at), G, relative_tolerance(G));
    EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("B"), at), model.input_matrix, 1e-15);
  }
}

TEST(Derive, BipedSymbolicEqualsNumeric) {
  expect_symbolic_equals_numeric(read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml"), {}, 100, 1);
}

TEST(Derive, BipedWithAllParametersSymbolicEqualsNumeric) {
  expect_symbolic_equals_numeric(read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml"), {true, {}}, 100, 2);
}

TEST(Derive, TwoLinkArmSymbolicEqualsNumeric) {
  expect_symbolic_equals_numeric(read_model_spec(EOM_SOURCE_DIR "/examples/two_link_arm.yaml"), {true, {}}, 100, 3);
}

TEST(Derive, RandomTreesSymbolicEqualsNumeric) {
  for (int nlink = 1; nlink <= 5; ++nlink) {
    const unsigned seed = 500u + static_cast<unsigned>(nlink);
    SCOPED_TRACE("random tree, seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    expect_symbolic_equals_numeric(test::random_model_spec(rng, nlink), {}, 100 / nlink, seed);
  }
}

// tau = D qdd + C qd + G in closed form equals RNEA; the poses equal forward
// kinematics (random trees, random states)
TEST(Derive, TauAndPosesEqualTheNumericAlgorithms) {
  for (int nlink = 1; nlink <= 4; ++nlink) {
    std::mt19937 rng(700u + static_cast<unsigned>(nlink));
    const ModelSpec spec = test::random_model_spec(rng, nlink);
    const SymbolicModel sm = build_symbolic_model(spec, {});
    Equations eq = derive_equations(sm, {"D", "Cqd", "G"});
    add_inverse_dynamics(eq);
    select_terms(eq, {"tau"});
    ASSERT_EQ(eq.order, std::vector<std::string>{"tau"});
    std::vector<FrameRequest> frames;
    for (const std::string& link : sm.model.link_name) frames.push_back({link, true}), frames.push_back({link, false});
    const Equations poses = derive_poses(sm, frames);
    const Model model = build_model(spec);
    Data data(model);
    for (int s = 0; s < 10; ++s) {
      const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
      const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
      const Eigen::VectorXd qdd = test::random_vector(rng, model.nv, 2.0);
      GiNaC::lst at = eq.point(std_vector(q), std_vector(qd));
      for (int k = 0; k < model.nv; ++k) at.append(eq.qdd[static_cast<std::size_t>(k)] == qdd[k]);
      const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
      EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("tau"), at), tau, relative_tolerance(tau));
      compute_forward_kinematics(model, data, q);
      const GiNaC::lst at_q = poses.point(std_vector(q), {});
      for (const FrameRequest& f : frames) {
        const int i = static_cast<int>(std::find(model.link_name.begin(), model.link_name.end(), f.link) - model.link_name.begin());
        Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
        T.topLeftCorner<3, 3>() = data.link_R_WL[i];
        T.topRightCorner<3, 1>() = f.at_com ? data.link_com_W[i] : data.link_p_WL[i];
        EXPECT_MATRIX_NEAR(test::value_of(poses.terms.at(f.term()), at_q), T, 1e-12);
      }
    }
  }
}

// Canonical comparison: equal as trigonometric polynomials.
bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return TrigPoly::from_ex(a) == TrigPoly::from_ex(b); }

TEST(Derive, TwoLinkArmMassMatrixIsTheTextbookOne) {
  const SymbolicModel sm = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/two_link_arm.yaml"), {true, {}});
  const AngleScope scope(*sm.angles);
  const Equations eq = derive_equations(sm, {"D", "C", "G"});
  std::map<std::string, GiNaC::symbol> p;
  for (const auto& s : eq.parameters) p.emplace(s.name, s.symbol);
  const GiNaC::symbol &m1 = p.at("m1"), &m2 = p.at("m2"), &l1 = p.at("l1"), &lc1 = p.at("lc1"),
                      &lc2 = p.at("lc2"), &I1 = p.at("I1"), &I2 = p.at("I2"), &g = p.at("g");
  const GiNaC::ex q1 = eq.q[0], q2 = eq.q[1], q1d = eq.qd[0], q2d = eq.qd[1];
  // Spong, Hutchinson, Vidyasagar (2006), eq. 7.84 ff.
  const ExMatrix& D = eq.terms.at("D");
  EXPECT_TRUE(same(D(0, 0), m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * GiNaC::cos(q2)) + I1 + I2)) << D(0, 0);
  EXPECT_TRUE(same(D(0, 1), m2 * (lc2 * lc2 + l1 * lc2 * GiNaC::cos(q2)) + I2)) << D(0, 1);
  EXPECT_TRUE(same(D(1, 1), m2 * lc2 * lc2 + I2)) << D(1, 1);
  // D(0,0) is as short as the textbook's: 6 terms once expanded
  EXPECT_EQ(D(0, 0).expand().nops(), 6u) << D(0, 0);
  const GiNaC::ex h = -m2 * l1 * lc2 * GiNaC::sin(q2);
  const ExMatrix& C = eq.terms.at("C");
  EXPECT_TRUE(same(C(0, 0), h * q2d));
  EXPECT_TRUE(same(C(0, 1), h * (q1d + q2d)));
  EXPECT_TRUE(same(C(1, 0), -h * q1d));
  EXPECT_TRUE(same(C(1, 1), 0));
  const ExMatrix& G = eq.terms.at("G");
  EXPECT_TRUE(same(G(0, 0), (m1 * lc1 + m2 * l1) * g * GiNaC::cos(q1) + m2 * lc2 * g * GiNaC::cos(q1 + q2)));
  EXPECT_TRUE(same(G(1, 0), m2 * lc2 * g * GiNaC::cos(q1 + q2)));
}

// The seed's symbolic D, C, G, B of problem 1.1 (e), with D as corrected in
// DISCREPANCIES 000 #1 (the printed D is garbled and not even symmetric).
TEST(Derive, BipedClosedFormsAreTheSeeds) {
  const SymbolicModel sm = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml"), {});
  const AngleScope scope(*sm.angles);
  const Equations eq = derive_equations(sm);
  const GiNaC::ex q1 = eq.q[2], q2 = eq.q[3], q3 = eq.q[4];
  const GiNaC::ex q1d = eq.qd[2], q2d = eq.qd[3], q3d = eq.qd[4];
  using GiNaC::cos;
  using GiNaC::sin;
  const GiNaC::numeric h(5, 2), s(7, 4), w(981, 40);
  const GiNaC::ex D_expected[5][5] = {
      {20, 0, h * cos(q1 + q3), h * cos(q2 + q3), h * (cos(q1 + q3) + cos(q2 + q3) + cos(q3))},
      {0, 20, -h * sin(q1 + q3), -h * sin(q2 + q3), -h * (sin(q1 + q3) + sin(q2 + q3) + sin(q3))},
      {h * cos(q1 + q3), -h * sin(q1 + q3), s, 0, s},
      {h * cos(q2 + q3), -h * sin(q2 + q3), 0, s, s},
      {h * (cos(q1 + q3) + cos(q2 + q3) + cos(q3)), -h * (sin(q1 + q3) + sin(q2 + q3) + sin(q3)), s, s,
       GiNaC::numeric(41, 8)}};
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) EXPECT_TRUE(same(eq.terms.at("D")(r, c), D_expected[r][c])) << "D(" << r << "," << c << ")";
  // C as printed in the seed (correct there), rows 3-5 zero
  const GiNaC::ex C_expected[2][5] = {
      {0, 0, -h * sin(q1 + q3) * (q1d + q3d), -h * sin(q2 + q3) * (q2d + q3d),
       -h * q1d * sin(q1 + q3) - h * q2d * sin(q2 + q3) - q3d * h * (sin(q1 + q3) + sin(q2 + q3) + sin(q3))},
      {0, 0, -h * cos(q1 + q3) * (q1d + q3d), -h * cos(q2 + q3) * (q2d + q3d),
       -q3d * h * (cos(q1 + q3) + cos(q2 + q3) + cos(q3)) - h * q1d * cos(q1 + q3) - h * q2d * cos(q2 + q3)}};
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      EXPECT_TRUE(same(eq.terms.at("C")(r, c), r < 2 ? C_expected[r][c] : GiNaC::ex(0))) << "C(" << r << "," << c << ")";
    }
  const GiNaC::ex G_expected[5] = {0, GiNaC::numeric(981, 5), -w * sin(q1 + q3), -w * sin(q2 + q3),
                                   -w * (sin(q1 + q3) + sin(q2 + q3) + sin(q3))};
  for (int r = 0; r < 5; ++r) EXPECT_TRUE(same(eq.terms.at("G")(r, 0), G_expected[r])) << "G(" << r << ")";
  // U of 1.1 (d): 981 y/5 + 981/40 (cos(q1+q3) + cos(q2+q3) + cos q3)
  EXPECT_TRUE(same(eq.terms.at("U")(0, 0), GiNaC::numeric(981, 5) * eq.q[1] + w * (cos(q1 + q3) + cos(q2 + q3) + cos(q3))));
  // rational coefficients stay exact: 981/40, not 24.525
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(eq.terms.at("G")(1, 0)).is_rational());
}

TEST(Derive, RegressorTimesParametersIsInverseDynamics) {
  const ModelSpec spec = read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  const SymbolicModel sm = build_symbolic_model(spec, {});
  const Equations eq = derive_regressor(sm);
  const Model model = build_model(spec);
  Data data(model);
  std::mt19937 rng(9);
  const ExMatrix& Y = eq.terms.at("Y");
  ASSERT_EQ(Y.cols, 30);
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, 5, 3), qd = test::random_vector(rng, 5, 2), qdd = test::random_vector(rng, 5, 2);
    GiNaC::lst at = eq.point(std_vector(q), std_vector(qd));
    for (int k = 0; k < 5; ++k) at.append(eq.qdd[k] == qdd[k]);
    const Eigen::MatrixXd Yv = test::value_of(Y, at);
    const Eigen::MatrixXd pi = test::value_of(eq.terms.at("pi_value"), at);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(Yv * pi), tau, 1e-10 * (1 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST(Derive, UnknownKeptParameterIsAnError) {
  const ModelSpec spec = read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  EXPECT_THROW(build_symbolic_model(spec, {false, {"m_lg"}}), InputError);
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

// derive_contacts: p, J, dJ/dt qd and the impact maps Delta, Lambda equal the
// numeric contact kinematics and compute_impact at random states, for the
// seed's biped striking with foot 2 (planar) and with both feet.
void expect_contacts_symbolic_equals_numeric(const std::vector<std::string>& names, unsigned seed) {
  const ModelSpec spec = read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  const SymbolicModel sm = build_symbolic_model(spec, {});
  const Equations eq = derive_contacts(sm, names, true);
  const Model model = build_model(spec);
  const ContactSet set = model.contacts(names);
  Data data(model);
  std::mt19937 rng(seed);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0);
    const Eigen::VectorXd qd = test::random_vector(rng, model.nv, 2.0);
    const GiNaC::lst at = eq.point(std_vector(q), std_vector(qd));
    compute_contact_kinematics(model, data, q, qd);
    Eigen::MatrixXd J(0, model.nv);
    for (const std::string& name : names) {
      const int c = model.contact_index(name);
      const Eigen::VectorXd p = data.contact_p_W.col(c).head(2);
      const Eigen::MatrixXd Jc = data.contact_J.middleRows(model.contact_row[c], 2);
      const Eigen::VectorXd b = data.contact_Jdqd.segment(model.contact_row[c], 2);
      EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("p_" + name), at), p, relative_tolerance(p));
      EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("J_" + name), at), Jc, relative_tolerance(Jc));
      EXPECT_MATRIX_NEAR(test::value_of(eq.terms.at("Jdqd_" + name), at), b, relative_tolerance(b));
    }
    compute_impact(model, data, q, qd, set);
    const Eigen::MatrixXd Delta = test::value_of(eq.terms.at("Delta"), at);
    const Eigen::MatrixXd Lambda = test::value_of(eq.terms.at("Lambda"), at);
    EXPECT_MATRIX_NEAR(Delta * qd, data.qd_plus, 1e-10 * (1 + data.qd_plus.cwiseAbs().maxCoeff()));
    Eigen::VectorXd impulse(Lambda.rows());
    int k = 0;
    for (int c = 0; c < model.ncontact; ++c) {
      if (set.contains(c)) impulse.segment(k++ * 2, 2) = data.contact_impulse.segment(model.contact_row[c], 2);
    }
    EXPECT_MATRIX_NEAR(Lambda * qd, impulse, 1e-10 * (1 + impulse.cwiseAbs().maxCoeff()));
  }
}

TEST(Derive, BipedContactsAndImpactMapEqualNumeric) { expect_contacts_symbolic_equals_numeric({"foot2"}, 21); }

TEST(Derive, BipedDoubleImpactMapEqualsNumeric) { expect_contacts_symbolic_equals_numeric({"foot1", "foot2"}, 22); }

TEST(Derive, BipedImpactMapHasOneReadableDenominator) {
  const SymbolicModel sm = build_symbolic_model(read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml"), {});
  const Equations eq = derive_contacts(sm, {"foot2"}, true);
  const ExMatrix& Delta = eq.terms.at("Delta");
  // the angular rows keep the stance-independent structure: Delta[3,3] = 1
  EXPECT_EQ(Delta(2, 2), GiNaC::ex(1));
  // one short denominator, as a textbook prints it (not a page of sines)
  const GiNaC::ex q1 = sm.q[2], q2 = sm.q[3];
  const GiNaC::ex expected = 420 * cos(q2) / (-4747 + 650 * cos(2 * q1 - 2 * q2) + 700 * cos(2 * q2));
  EXPECT_TRUE((Delta(4, 3) - expected).normal().is_zero()) << Delta(4, 3);
}

}  // namespace
}  // namespace eom
