// Tests DH tables in model files: seed 002's RP manipulator in modified (Craig)
// and in standard (Spong) form give the seed's kinematics and M, G; a
// random 6-row table gives the same forward kinematics as the textbook
// product of DH transforms.
#include <gtest/gtest.h>

#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/files/yaml.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

const double m1 = 2, m2 = 1, L1 = 0.5, h = 0.05, g = 9.81;

Model rp(const std::string& convention) {
  if (convention == "modified") return load_model(EOM_SOURCE_DIR "/examples/rp_manipulator.yaml");
  // the same arm in standard DH: frame {1} at the end of link 1, C1 at -L1/2 along x1
  const std::string text = R"(parameters: {m1: 2, m2: 1, L1: 0.5, L2: 0.4, h: 0.05, g: 9.81}
gravity: [0, 0, -g]
dh:
  convention: standard
  rows:
    - name: link1
      joint: [revolute, L1, 0, 0, 0]
      coordinate: theta1
      mass: m1
      com: [-L1/2, 0, 0]
      inertia: {ixx: m1/6*h^2, iyy: m1/12*(L1^2 + h^2), izz: m1/12*(L1^2 + h^2)}
    - name: link2
      joint: [prismatic, 0, 0, 0, 0]
      coordinate: d2
      mass: m2
      inertia: {ixx: m2/12*(L2^2 + h^2), iyy: m2/12*(L2^2 + h^2), izz: m2/6*h^2}
)";
  return build_model(read_model_yaml_string(text, "rp_standard.yaml"));
}

class RpManipulator : public ::testing::TestWithParam<std::string> {};

TEST_P(RpManipulator, SeedKinematicsAndDynamics) {
  const Model model = rp(GetParam());
  Data data(model);
  const double t1 = 0.7, d2 = 0.3;
  const Eigen::Vector2d q(t1, d2);
  compute_forward_kinematics(model, data, q);
  const int link2 = model.link_index("link2"), link1 = model.link_index("link1");
  // seed 002 2(a): 0_T_C1, 0_T_C2
  EXPECT_MATRIX_NEAR(data.link_com_W[link1], Vec3<double>(L1 / 2 * std::cos(t1), L1 / 2 * std::sin(t1), 0), 1e-14);
  EXPECT_MATRIX_NEAR(data.link_com_W[link2], Vec3<double>(L1 * std::cos(t1), L1 * std::sin(t1), d2), 1e-14);
  EXPECT_MATRIX_NEAR(data.link_R_WL[link2], axis_angle_rotation<double>(Vec3<double>::UnitZ(), t1), 1e-14);
  // 2(b), 2(c): Jacobians
  Eigen::MatrixXd Jv2(3, 2);
  Jv2 << -L1 * std::sin(t1), 0, L1 * std::cos(t1), 0, 0, 1;
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(compute_com_jacobian(model, data, q, link2).topRows<3>()), Jv2, 1e-14);
  // 2(e), 2(h): M and G
  Eigen::Matrix2d M;
  M << m1 * L1 * L1 / 3 + m1 * h * h / 12 + m2 * L1 * L1 + m2 * h * h / 6, 0, 0, m2;
  EXPECT_MATRIX_NEAR(compute_mass_matrix(model, data, q), M, 1e-14);
  EXPECT_MATRIX_NEAR(compute_gravity(model, data, q), Eigen::Vector2d(0, m2 * g), 1e-13);
  EXPECT_MATRIX_NEAR(compute_coriolis_matrix(model, data, q, Eigen::Vector2d(1.3, -0.4)), Eigen::Matrix2d::Zero(), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Seed002, RpManipulator, ::testing::Values("modified", "standard"));

// T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha) (standard) or Rx(alpha) Tx(a) Rz(theta) Tz(d) (modified)
Eigen::Matrix4d dh_transform(bool modified, double a, double alpha, double d, double theta) {
  const auto rot = [](int axis, double angle) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = axis_angle_rotation<double>(Vec3<double>::Unit(axis), angle);
    return T;
  };
  const auto trans = [](int axis, double x) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T(axis, 3) = x;
    return T;
  };
  return modified ? Eigen::Matrix4d(rot(0, alpha) * trans(0, a) * rot(2, theta) * trans(2, d))
                  : Eigen::Matrix4d(rot(2, theta) * trans(2, d) * trans(0, a) * rot(0, alpha));
}

TEST(DhTable, ForwardKinematicsIsTheProductOfTransforms) {
  for (const bool modified : {false, true}) {
    std::mt19937 rng(modified ? 4 : 5);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    std::string text = "dh:\n  convention: " + std::string(modified ? "modified" : "standard") + "\n  rows:\n";
    std::vector<std::array<double, 4>> rows;  // a, alpha, d, theta
    std::vector<bool> revolute;
    for (int i = 0; i < 6; ++i) {
      rows.push_back({u(rng), u(rng), u(rng), u(rng)});
      revolute.push_back(i % 3 != 2);
      const auto& r = rows.back();
      const double c1 = modified ? r[1] : r[0], c2 = modified ? r[0] : r[1];
      text += "    - {name: l" + std::to_string(i) + ", joint: [" + (revolute[i] ? "revolute" : "prismatic") + ", " +
              std::to_string(c1) + ", " + std::to_string(c2) + ", " + std::to_string(r[2]) + ", " + std::to_string(r[3]) +
              "], mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}}\n";
    }
    const Model model = build_model(read_model_yaml_string(text, "dh.yaml"));
    Data data(model);
    Eigen::VectorXd q(6);
    for (int k = 0; k < 6; ++k) q[k] = u(rng);
    compute_forward_kinematics(model, data, q);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 6; ++i) {
      // std::to_string rounds to 6 decimals: use the same numbers
      std::array<double, 4> r = rows[i];
      for (double& x : r) x = std::stod(std::to_string(x));
      const double d = revolute[i] ? r[2] : r[2] + q[i], theta = revolute[i] ? r[3] + q[i] : r[3];
      T = T * dh_transform(modified, r[0], r[1], d, theta);
      const int link = model.link_index("l" + std::to_string(i));
      SCOPED_TRACE((modified ? "modified row " : "standard row ") + std::to_string(i));
      EXPECT_MATRIX_NEAR(data.link_p_WL[link], Vec3<double>(T.topRightCorner<3, 1>()), 1e-12);
      EXPECT_MATRIX_NEAR(data.link_R_WL[link], Mat3<double>(T.topLeftCorner<3, 3>()), 1e-12);
    }
  }
}

TEST(DhTable, WrongColumnCountIsAnError) {
  const std::string text = "dh:\n  convention: modified\n  rows:\n    - {name: a, joint: [revolute, 0, 0, 0]}\n";
  try {
    build_model(read_model_yaml_string(text, "dh.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dh.yaml:4: DH row 'a': 'joint' needs 5 columns"), std::string::npos) << e.what();
  }
  const std::string bad_convention = "dh:\n  convention: craig\n  rows:\n    - {joint: [revolute, 0, 0, 0, 0]}\n";
  EXPECT_THROW(build_model(read_model_yaml_string(bad_convention, "dh.yaml")), InputError);
}

}  // namespace
}  // namespace eom
