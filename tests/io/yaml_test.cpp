// Tests io/yaml.hpp and io/build_model.hpp: a valid file becomes the right
// model; every kind of bad file gives one message at the right line.
#include <gtest/gtest.h>

#include <numbers>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/files/yaml.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

// A double pendulum swinging in the x-z plane about y, hanging down at q = 0.
const std::string kPendulum = R"(name: double_pendulum
parameters:
  m: 2
  l: 0.5
gravity: [0, 0, -9.81]
actuated: [shoulder, elbow]
links:
  - name: upper
    parent: world
    joint: {type: revolute, axis: [0, 1, 0], coordinate: shoulder}
    mass: m
    com: [0, 0, -l]
    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
  - name: lower
    parent: upper
    joint:
      type: revolute
      axis: [0, 1, 0]
      coordinate: elbow
      origin: {xyz: [0, 0, -2*l]}
    mass: m
    com: [0, 0, -l]
    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
)";

Model build(const std::string& text, const ParameterValues& overrides = {}) {
  return build_model(read_model_yaml_string(text, "model.yaml"), overrides);
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The error a file gives: "file:line: message".
std::string error_of(const std::string& text) {
  try {
    build(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlModel, DoublePendulumMatchesClosedForm) {
  const Model model = build(kPendulum);
  ASSERT_EQ(model.nq, 2);
  Data data(model);
  // point masses plus small rotors: D11 = I1 + I2 + m l^2 + m (4 l^2 + l^2 + 4 l^2 cos q2)
  const double m = 2, l = 0.5, I = 0.01, q2 = 0.7;
  const Eigen::Vector2d q(0.3, q2);
  const Eigen::MatrixXd& D = compute_mass_matrix(model, data, q);
  EXPECT_NEAR(D(0, 0), 2 * I + m * l * l + m * (5 * l * l + 4 * l * l * std::cos(q2)), 1e-12);
  EXPECT_NEAR(D(0, 1), I + m * (l * l + 2 * l * l * std::cos(q2)), 1e-12);
  EXPECT_NEAR(D(1, 1), I + m * l * l, 1e-12);
  // hanging straight down is an equilibrium
  EXPECT_MATRIX_NEAR(compute_gravity(model, data, Eigen::Vector2d::Zero()), Eigen::Vector2d::Zero(), 1e-12);
}

TEST(YamlModel, OverridesReplaceParameters) {
  const Model model = build(kPendulum, {{"m", 3.0}});
  EXPECT_DOUBLE_EQ(model.total_mass(), 6.0);
  EXPECT_NE(std::string(error_of(kPendulum)), "");
  try {
    build(kPendulum, {{"mass", 3.0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'mass'"), std::string::npos) << e.what();
  }
}

struct BadFile {
  const char* name;
  std::string text;
  int line;
  const char* message;
};
void PrintTo(const BadFile& c, std::ostream* os) { *os << c.name; }


class YamlBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(YamlBadFile, OneMessageAtTheLine) {
  const BadFile& bad = GetParam();
  const std::string error = error_of(bad.text);
  EXPECT_EQ(error.rfind("model.yaml:" + std::to_string(bad.line) + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(bad.message), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, YamlBadFile,
    ::testing::Values(
        BadFile{"malformed_yaml", replace(kPendulum, "axis: [0, 1, 0], coordinate: shoulder}", "axis: [0, 1, 0"), 11,
                "malformed YAML"},
        BadFile{"unknown_key", replace(kPendulum, "    mass: m\n    com: [0, 0, -l]\n    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name: lower",
                                       "    mas: m\n  - name: lower"),
                11, "unknown key 'mas' in a link (did you mean 'mass'?)"},
        BadFile{"unknown_top_key", replace(kPendulum, "gravity:", "gravty:"), 5, "did you mean 'gravity'?"},
        BadFile{"unknown_joint_type", replace(kPendulum, "type: revolute, axis", "type: revolut, axis"), 10,
                "unknown joint type 'revolut' (did you mean 'revolute'?)"},
        BadFile{"missing_parent_key", replace(kPendulum, "    parent: upper\n", ""), 14, "has no 'parent'"},
        BadFile{"unknown_parent", replace(kPendulum, "parent: upper", "parent: uper"), 15,
                "parent 'uper' of link 'lower' is not a link (did you mean 'upper'?)"},
        BadFile{"repeated_parent", replace(kPendulum, "    parent: upper\n", "    parent: upper\n    parent: world\n"), 16,
                "repeated key 'parent'"},
        BadFile{"cycle", replace(replace(kPendulum, "parent: world", "parent: lower"), "parent: upper", "parent: upper"), 9,
                "cycle"},
        BadFile{"duplicate_name", replace(kPendulum, "name: lower", "name: upper"), 14, "link name 'upper' is used twice"},
        BadFile{"zero_mass", replace(kPendulum, "    mass: m\n    com: [0, 0, -l]\n    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name: lower",
                                     "    mass: 0\n    com: [0, 0, -l]\n    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name: lower"),
                11, "mass must be positive"},
        BadFile{"negative_mass", replace(kPendulum, "parameters:\n  m: 2", "parameters:\n  m: -2"), 11,
                "mass must be positive"},
        BadFile{"not_positive_definite", replace(kPendulum, "{ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name", "{ixx: 0.01, iyy: -0.01, izz: 0.01}\n  - name"),
                13, "not positive definite"},
        BadFile{"triangle_inequality", replace(kPendulum, "{ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name", "{ixx: 0.01, iyy: 0.01, izz: 0.05}\n  - name"),
                13, "triangle inequality"},
        BadFile{"undefined_parameter", replace(kPendulum, "com: [0, 0, -l]\n    inertia", "com: [0, 0, -len]\n    inertia"), 12,
                "unknown symbol 'len'"},
        BadFile{"nan_value", replace(kPendulum, "m: 2", "m: .nan"), 3, "parameter 'm'"},
        BadFile{"unknown_unit", replace(kPendulum, "l: 0.5", "l: 0.5mm"), 4, "unknown unit 'mm'"},
        BadFile{"zero_axis", replace(kPendulum, "axis: [0, 1, 0], coordinate", "axis: [0, 0, 0], coordinate"), 10,
                "joint axis is zero"},
        BadFile{"axis_not_three", replace(kPendulum, "axis: [0, 1, 0], coordinate", "axis: [0, 1], coordinate"), 10,
                "list of 3 values"},
        BadFile{"actuated_unknown", replace(kPendulum, "actuated: [shoulder, elbow]", "actuated: [shoulder, elbw]"), 6,
                "unknown symbol 'elbw' (did you mean 'elbow'?)"},
        BadFile{"actuated_nonlinear", replace(kPendulum, "actuated: [shoulder, elbow]", "actuated: [sin(shoulder)]"), 6,
                "not affine"},
        BadFile{"coordinate_twice", replace(kPendulum, "coordinate: elbow", "coordinate: shoulder"), 16,  // the 'joint:' line
                "belongs to two joints"},
        BadFile{"world_is_reserved", replace(kPendulum, "name: lower", "name: world"), 14, "reserved"},
        // an indented block is reported at its key's line, not at its first entry's
        BadFile{"block_joint_without_axis", replace(kPendulum, "      axis: [0, 1, 0]\n      coordinate: elbow", "      coordinate: elbow"), 16,
                "the revolute joint of link 'lower' has no 'axis'"},
        BadFile{"block_com_too_short", replace(kPendulum, "    com: [0, 0, -l]\n", "    com:\n      - 0\n      - 0\n"), 12,
                "com must be a list of 3 values"},
        BadFile{"izz_only_spatial", replace(kPendulum, "    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}\n  - name", "    inertia: {izz: 0.01}\n  - name"), 13,
                "only izz is given, which is enough for a planar model; this one moves out of the x-y plane"}),
    [](const auto& info) { return std::string(info.param.name); });

// Textbook walkers: point masses (mass, no inertia) and planar links with izz
// alone. The planar double pendulum of point masses, in the x-y plane about z,
// has D11 = m1 l1^2 + m2 (l1^2 + l2^2 + 2 l1 l2 cos q2) + I2, D22 = m2 l2^2 + I2.
TEST(YamlModel, PointMassesAndPlanarIzz) {
  const std::string text = R"(name: planar
gravity: [0, -9.81, 0]
links:
  - name: a
    parent: world
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: 3
    com: [0.7, 0, 0]
  - name: b
    parent: a
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2, origin: {xyz: [0.7, 0, 0]}}
    mass: 2
    com: [0.4, 0, 0]
    inertia: {izz: 0.05}
)";
  const Model model = build(text);
  EXPECT_EQ(model.link_inertia[0], Mat3<double>::Zero());
  EXPECT_EQ(model.link_inertia[1](0, 0), 0.05);  // ixx = iyy = izz: physical
  Data data(model);
  const double q2 = 0.9;
  const Eigen::MatrixXd& D = compute_mass_matrix(model, data, Eigen::Vector2d(0.2, q2));
  EXPECT_NEAR(D(0, 0), 3 * 0.49 + 2 * (0.49 + 0.16 + 2 * 0.7 * 0.4 * std::cos(q2)) + 0.05, 1e-12);
  EXPECT_NEAR(D(1, 1), 2 * 0.16 + 0.05, 1e-12);
  EXPECT_NEAR(D(0, 1), 2 * (0.16 + 0.7 * 0.4 * std::cos(q2)) + 0.05, 1e-12);
}

TEST(YamlModel, CoordinatesListMustMatchJoints) {
  const std::string text = replace(kPendulum, "actuated:", "coordinates: [elbow, shoulder, wrist]\nactuated:");
  EXPECT_NE(error_of(text).find("coordinate 'wrist' belongs to no joint"), std::string::npos) << error_of(text);
  const std::string missing = replace(kPendulum, "actuated:", "coordinates: [elbow]\nactuated:");
  EXPECT_NE(error_of(missing).find("missing from 'coordinates'"), std::string::npos) << error_of(missing);
  const std::string reordered = replace(kPendulum, "actuated:", "coordinates: [elbow, shoulder]\nactuated:");
  const Model model = build(reordered);
  EXPECT_EQ(model.coordinate_name, (std::vector<std::string>{"elbow", "shoulder"}));
  EXPECT_DOUBLE_EQ(model.input_matrix(1, 0), 1.0);  // u1 acts on shoulder, now q[1]
}

TEST(YamlModel, AffineInputsGiveConstantB) {
  const std::string text = replace(kPendulum, "actuated: [shoulder, elbow]", "actuated: [\"elbow - shoulder + pi\"]");
  const Model model = build(text);
  EXPECT_DOUBLE_EQ(model.input_matrix(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(model.input_matrix(1, 0), 1.0);
}

TEST(YamlModel, MissingFileIsAnInputError) {
  EXPECT_THROW(read_model_yaml("/nonexistent/model.yaml"), InputError);
  EXPECT_THROW(read_model_spec("model.txt"), InputError);
}

}  // namespace
}  // namespace eom
