// Tests symbolic/recursive_form.hpp and the exact numbers from URDF: the
// recursive form equals the expanded closed forms and the numeric library at
// random states (the seed's biped, UR5, Z1, Panda), URDF right angles are
// snapped with notes and the snapped forms equal the unsnapped numbers, and
// no derived output of the shared robots holds a round-off coefficient.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/exact_numbers.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/recursive_form.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"
#include "support/symbolic_eval.hpp"

namespace eom {
namespace {

// the point with every intermediate's value appended, in evaluation order
GiNaC::lst with_intermediates(const Equations& eq, GiNaC::lst at) {
  for (const Intermediate& a : eq.intermediates) at.append(a.name == test::value_of(a.value, at));
  return at;
}

Eigen::MatrixXd accelerations_point(const Equations& eq, const Eigen::VectorXd& qdd, GiNaC::lst& at) {
  for (std::size_t k = 0; k < eq.qdd.size(); ++k) at.append(eq.qdd[k] == qdd[static_cast<Eigen::Index>(k)]);
  return qdd;
}

std::string robot(const std::string& file) { return test::robots_dir() + "/" + file; }

SymbolicModel snapped(const std::string& path, std::vector<std::string>* notes = nullptr) {
  std::vector<std::string> local;
  return build_symbolic_model(read_model_spec(path, nullptr, {true, notes != nullptr ? notes : &local}), {});
}

void expect_recursive_equals_numeric(const std::string& path, int states, bool expanded) {
  const SymbolicModel sm = snapped(path);
  const Equations rec = derive_recursive(sm, {"D", "Cqd", "G", "tau"});
  const Equations full = expanded ? derive_equations(sm, {"D", "Cqd", "G"}) : Equations{};
  const Model model = load_model(path);  // as written: not snapped
  Data data(model);
  std::mt19937 rng(17);
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0), qd = test::random_vector(rng, model.nv, 2.0),
                          qdd = test::random_vector(rng, model.nv, 2.0);
    GiNaC::lst point = rec.point(test::std_vector(q), test::std_vector(qd));
    accelerations_point(rec, qdd, point);
    const GiNaC::lst at = with_intermediates(rec, point);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    const Eigen::VectorXd Cqd = compute_coriolis_vector(model, data, q, qd), G = compute_gravity(model, data, q);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    // snapped rotations differ from the written ones by < 5e-12 rad on these robots
    const auto tol = [](const Eigen::MatrixXd& m) { return 1e-9 * (1 + m.cwiseAbs().maxCoeff()); };
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("D"), at), D, tol(D));
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("Cqd"), at), Cqd, tol(Cqd));
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("G"), at), G, tol(G));
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("tau"), at), tau, tol(tau));
    if (expanded) {
      const GiNaC::lst x = full.point(test::std_vector(q), test::std_vector(qd));
      // recursive = expanded, both exact: to the double's precision
      EXPECT_MATRIX_NEAR(test::value_of(full.terms.at("D"), x), test::value_of(rec.terms.at("D"), at), 1e-12 * (1 + D.norm()));
      EXPECT_MATRIX_NEAR(test::value_of(full.terms.at("Cqd"), x), test::value_of(rec.terms.at("Cqd"), at), 1e-12 * (1 + Cqd.norm()));
      EXPECT_MATRIX_NEAR(test::value_of(full.terms.at("G"), x), test::value_of(rec.terms.at("G"), at), 1e-12 * (1 + G.norm()));
    }
  }
}

TEST(RecursiveForm, BipedEqualsExpandedAndNumeric) {
  expect_recursive_equals_numeric(EOM_SOURCE_DIR "/examples/three_link.yaml", 20, true);
}

TEST(RecursiveForm, RandomTreesEqualNumeric) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 tree_rng(seed);
    const ModelSpec spec = test::random_model_spec(tree_rng, 5);
    const SymbolicModel sm = build_symbolic_model(spec, {});
    const Equations rec = derive_recursive(sm);
    const Model model = build_model(spec);
    Data data(model);
    std::mt19937 rng(seed);
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0), qd = test::random_vector(rng, model.nv, 2.0);
    const GiNaC::lst at = with_intermediates(rec, rec.point(test::std_vector(q), test::std_vector(qd)));
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("D"), at), compute_mass_matrix(model, data, q), 1e-10);
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("Cqd"), at), compute_coriolis_vector(model, data, q, qd), 1e-10);
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("G"), at), compute_gravity(model, data, q), 1e-10);
  }
}

class SharedArm : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(robot(GetParam()))) GTEST_SKIP() << "the shared robots are absent: " << robot(GetParam());
  }
};

TEST_P(SharedArm, RecursiveEqualsNumeric) {
  const bool expanded = std::string(GetParam()) == "ur5.urdf";  // Z1's takes seconds, Panda's minutes
  expect_recursive_equals_numeric(robot(GetParam()), 5, expanded);
}

INSTANTIATE_TEST_SUITE_P(Robots, SharedArm, testing::Values("ur5.urdf", "z1.urdf", "panda.urdf"),
                         [](const auto& info) { return std::string(info.param).substr(0, std::string(info.param).find('.')); });

TEST(ExactNumbers, SnapsRightAnglesToTheirWrittenPrecision) {
  EXPECT_TRUE(snap_angle("1.5708"));  // 3.7e-6 off, written to 5e-5
  EXPECT_TRUE(snap_angle("3.14159"));
  EXPECT_TRUE(snap_angle("1.57079632679"));
  EXPECT_TRUE(snap_angle("1.5707963267948966"));
  EXPECT_TRUE(snap_angle("-0.7853981633974483"));
  EXPECT_TRUE(snap_angle("6.12323e-17"));
  EXPECT_EQ(angle_name(*snap_angle("-3.14159265359")), "-pi");
  EXPECT_EQ(angle_name(*snap_angle("2.35619")), "3*pi/4");
  EXPECT_FALSE(snap_angle("1.571"));    // 2e-4 off: beyond the 1e-4 cap
  EXPECT_FALSE(snap_angle("1.5707"));   // 6.3e-5 off, written to 5e-5
  EXPECT_FALSE(snap_angle("1.309"));    // 75 degrees is no multiple of pi/4
  EXPECT_FALSE(snap_angle("0.0001"));
  EXPECT_FALSE(snap_angle("pi"));
  EXPECT_EQ(exact_decimal(0.13585), GiNaC::numeric(13585, 100000));
  EXPECT_EQ(exact_decimal(-2.5e-7), GiNaC::numeric(-25, 100000000));
}

TEST(ExactNumbers, UrdfNotesEachSnappedAngleAndNoSnapKeepsThem) {
  if (!std::filesystem::exists(robot("ur5.urdf"))) GTEST_SKIP() << "the shared robots are absent";
  std::vector<std::string> notes;
  const ModelSpec spec = read_model_spec(robot("ur5.urdf"), nullptr, {true, &notes});
  ASSERT_EQ(notes.size(), 5u);  // four joint rpy of +-pi/2 and one of -pi
  EXPECT_NE(notes[0].find("ur5.urdf:"), std::string::npos);
  EXPECT_NE(notes[0].find(": note: rpy "), std::string::npos);
  EXPECT_TRUE(spec.inexact.empty());
  const ModelSpec unsnapped = read_model_spec(robot("ur5.urdf"));
  EXPECT_FALSE(unsnapped.inexact.empty());
}

// Every number of a derived output is an exact rational, and no coefficient
// of a matrix is so much smaller than the largest of that matrix that it can
// only be round-off (the inputs have at most 17 digits).
void collect(const GiNaC::ex& e, std::vector<double>& numbers, bool& rational) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::numeric>(*it)) continue;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(*it);
    rational = rational && n.is_rational();
    if (!n.is_integer()) numbers.push_back(std::abs(n.to_double()));  // exponents and small integers aside
  }
}

void expect_no_roundoff(const Equations& eq, const std::string& what) {
  bool rational = true;
  std::vector<double> ignored;
  for (const Intermediate& a : eq.intermediates) collect(a.value, ignored, rational);
  for (const auto& [name, m] : eq.terms) {
    std::vector<double> numbers;
    for (const GiNaC::ex& e : m.entries) collect(e.expand(), numbers, rational);
    const double largest = numbers.empty() ? 0 : *std::max_element(numbers.begin(), numbers.end());
    for (double c : numbers) EXPECT_GE(c, 1e-12 * largest) << what << " " << name << ": a coefficient " << c << " beside " << largest;
  }
  EXPECT_TRUE(rational) << what << ": a floating-point number";
}

TEST(ExactNumbers, NoRoundoffInTheSharedRobotsOutputs) {
  for (const test::Robot& r : test::shared_robots()) {
    if (!std::filesystem::exists(robot(r.file))) GTEST_SKIP() << "the shared robots are absent";
    const SymbolicModel sm = snapped(robot(r.file));
    expect_no_roundoff(derive_recursive(sm), std::string(r.file) + " recursive");
    // the expanded forms where they take well under a second: arms up to six
    // joints in a chain and the legged robots' three-joint legs
    const std::string name = r.file;
    if (name == "ur5.urdf" || name == "double_pendulum.urdf" || name == "solo12.urdf" || name == "hyq.urdf" ||
        name == "anymal_b.urdf") {
      expect_no_roundoff(derive_equations(sm, {"D", "G"}), name + " D, G");
    }
  }
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

// --keep-symbolic on a URDF: every link's m, m c and inertia about its origin
// are symbols; the closed forms are linear in them (no division by a mass)
// and equal the numbers at the file's values.
TEST(RecursiveForm, UrdfInertialParametersStaySymbolic) {
  const std::string path = robot("ur5.urdf");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "the shared robots are absent: " << path;
  std::vector<std::string> notes;
  const SymbolicModel sm = build_symbolic_model(read_model_spec(path, nullptr, {true, &notes}), {true, {}});
  ASSERT_EQ(sm.parameters.size(), 10u * sm.numeric.body_link.size());
  const Equations rec = derive_recursive(sm, {"D", "G"});
  const Equations full = derive_equations(sm, {"G"});
  for (const GiNaC::ex& e : full.terms.at("G").entries) {
    for (const SymbolicParameter& p : sm.parameters) {
      EXPECT_TRUE(e.expand().diff(p.symbol, 2).is_zero()) << "G is not linear in " << p.name;
    }
  }
  const Model model = load_model(path);
  Data data(model);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -1.2, 0.8, 2.0, -0.4, 1.1).finished();
  const GiNaC::lst at = with_intermediates(rec, rec.point(test::std_vector(q), {}));
  const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
  const Eigen::VectorXd G = compute_gravity(model, data, q);
  EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("D"), at), D, 1e-9 * (1 + D.norm()));
  EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("G"), at), G, 1e-9 * (1 + G.norm()));
  EXPECT_MATRIX_NEAR(test::value_of(full.terms.at("G"), full.point(test::std_vector(q), {})), G, 1e-9 * (1 + G.norm()));
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

// --form recursive --regressor: Y as intermediates equals the library's Y.
TEST(RecursiveForm, RegressorEqualsNumeric) {
  for (const std::string path : {std::string(EOM_SOURCE_DIR "/examples/three_link.yaml"), robot("ur5.urdf")}) {
    if (!std::filesystem::exists(path)) continue;
    const SymbolicModel sm = snapped(path);
    const Equations rec = derive_recursive(sm, {}, true);
    EXPECT_EQ(rec.terms.at("pi").rows, rec.terms.at("Y").cols);
    const Model model = load_model(path, ParameterValues{});  // no lumping: the same bodies
    Data data(model);
    std::mt19937 rng(4);
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 3.0), qd = test::random_vector(rng, model.nv, 2.0),
                          qdd = test::random_vector(rng, model.nv, 2.0);
    GiNaC::lst point = rec.point(test::std_vector(q), test::std_vector(qd));
    accelerations_point(rec, qdd, point);
    const GiNaC::lst at = with_intermediates(rec, point);
    Eigen::MatrixXd Y;
    compute_regressor(model, data, q, qd, qdd, Y);
    EXPECT_MATRIX_NEAR(test::value_of(rec.terms.at("Y"), at), Y, 1e-9 * (1 + Y.norm())) << path;
  }
}

}  // namespace
}  // namespace eom
