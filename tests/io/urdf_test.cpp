// Tests io/urdf.hpp on the real robots in ../shared/robots (read from there,
// never copied; skipped visibly where the folder is absent) and on small
// hand-written URDFs: structure, masses, inertial frames, the identities of
// the dynamics, and located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>


#include "eom/algorithm/eigenvalues.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/io/urdf.hpp"
#include "support/matrix_near.hpp"
#include "support/random_model.hpp"
#include "support/robots.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

using test::Robot;
using test::robots_dir;

class SharedRobot : public ::testing::TestWithParam<Robot> {
 protected:
  void SetUp() override {
    path_ = robots_dir() + "/" + GetParam().file;
    if (!std::filesystem::exists(path_)) GTEST_SKIP() << "robot file not found: " << path_ << " (set EOM_ROBOTS_DIR)";
  }
  std::string path_;
};

TEST_P(SharedRobot, LoadsWithTheReadmesCountsAndMass) {
  std::vector<std::string> warnings;
  ModelSpec spec = read_model_spec(path_, &warnings);
  const Model model = build_model(spec, {}, &warnings);
  EXPECT_EQ(model.nq, GetParam().movable);
  EXPECT_EQ(model.nu, GetParam().movable);
  EXPECT_NEAR(model.total_mass(), GetParam().mass, 0.006);
  for (const std::string& w : warnings) EXPECT_NE(w.find(": warning: "), std::string::npos) << w;
}

TEST_P(SharedRobot, DynamicsIdentities) {
  const Model model = load_model(path_);
  Data data(model);
  std::mt19937 rng(31);
  for (int s = 0; s < 3; ++s) {
    const Eigen::VectorXd q = test::random_vector(rng, model.nq, 1.5), qd = test::random_vector(rng, model.nv, 1.0),
                          qdd = test::random_vector(rng, model.nv, 1.0);
    const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
    EXPECT_MATRIX_NEAR(D, Eigen::MatrixXd(D.transpose()), 0.0);
    EXPECT_GT(symmetric_eigenvalues(D)[0], 0.0);
    const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
    const Eigen::VectorXd G = compute_gravity(model, data, q);
    const Eigen::VectorXd tau = compute_inverse_dynamics(model, data, q, qd, qdd);
    EXPECT_MATRIX_NEAR(Eigen::VectorXd(D * qdd + C * qd + G), tau, 1e-10 * (1 + tau.cwiseAbs().maxCoeff()));
    // Ddot - 2C skew, Ddot by central differences
    const double h = 1e-6;
    const Eigen::MatrixXd Dp = compute_mass_matrix(model, data, q + h * qd);  // copies: both calls return data.D
    const Eigen::MatrixXd Dm = compute_mass_matrix(model, data, q - h * qd);
    const Eigen::MatrixXd Ddot = (Dp - Dm) / (2 * h);
    const Eigen::MatrixXd N = Ddot - 2 * C;
    EXPECT_MATRIX_NEAR(N, Eigen::MatrixXd(-N.transpose()), 1e-6 * (1 + Ddot.cwiseAbs().maxCoeff()));
    const Eigen::VectorXd back = compute_forward_dynamics_tau(model, data, q, qd, tau);
    EXPECT_MATRIX_NEAR(back, qdd, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, SharedRobot,
                         ::testing::ValuesIn(test::shared_robots()),
                         [](const auto& info) { return test::robot_name(info.param); });

std::string write(const std::string& name, const std::string& text) { return test::write_temp_file(name, text); }

TEST(Urdf, InertialOriginRotatesTheTensorAndContinuousIsRevolute) {
  const std::string path = write("rotated.urdf", R"(<robot name="r">
  <link name="world"/>
  <link name="a">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="world"/>
    <child link="a"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>)");
  const Model model = load_model(path);
  ASSERT_EQ(model.nlink, 1);  // the "world" root stands for the world
  EXPECT_EQ(model.joint_type[0], JointType::kRevolute);
  EXPECT_EQ(model.coordinate_name, (std::vector<std::string>{"spin"}));
  EXPECT_MATRIX_NEAR(model.link_com[0], Vec3<double>(0.1, 0.2, 0.3), 1e-15);
  // a quarter turn about z swaps ixx and iyy
  EXPECT_MATRIX_NEAR(model.link_inertia[0], Mat3<double>(Vec3<double>(2, 1, 3).asDiagonal()), 1e-12);
  EXPECT_MATRIX_NEAR(model.joint_placement[0].p, Vec3<double>(1, 0, 0), 0.0);
}

TEST(Urdf, LimitsAreKeptAndFloatingJointsFloat) {
  const std::string path = write("limits.urdf", R"(<robot name="r">
  <link name="base"><inertial><mass value="3"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="wheel"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="drone"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2" velocity="3" effort="40"/></joint>
  <joint name="spin" type="continuous"><parent link="arm"/><child link="wheel"/><limit velocity="9" effort="5"/></joint>
  <joint name="fly" type="floating"><parent link="base"/><child link="drone"/></joint>
</robot>)");
  const Model model = load_model(path);
  // the floating joint between links is a free joint: its 7 coordinates come first
  ASSERT_EQ(model.nq, 9);
  ASSERT_EQ(model.nv, 8);
  EXPECT_EQ(model.coordinate_name[0], "fly_x");
  EXPECT_EQ(model.coordinate_name[6], "fly_qw");
  EXPECT_EQ(model.velocity_name[5], "fly_wz");
  EXPECT_EQ(model.nu, 2);  // the free joint is not actuated
  const int k = model.coordinate_index("shoulder"), c = model.coordinate_index("spin");
  EXPECT_EQ(model.position_lower[k], -1.5);
  EXPECT_EQ(model.position_upper[k], 2.0);
  EXPECT_EQ(model.velocity_limit[model.velocity_index("shoulderdot")], 3.0);
  EXPECT_EQ(model.effort_limit[model.velocity_index("shoulderdot")], 40.0);
  EXPECT_TRUE(std::isinf(model.position_lower[c]) && std::isinf(model.position_upper[c]));  // continuous
  EXPECT_EQ(model.velocity_limit[model.velocity_index("spindot")], 9.0);
  EXPECT_TRUE(std::isinf(model.position_upper[0]));  // free joints have none
}

// The library as a controller uses it: one call, options, warnings, joints by name.
TEST(Urdf, LoadModelForNumericUse) {
  const std::string path = write("controller.urdf", R"(<robot name="r">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool"><inertial><mass value="1e-6"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="1e-6" ixz="1e-6" iyz="1e-6"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="weld" type="fixed"><parent link="l1"/><child link="tool"/><origin xyz="0.1 0 0"/></joint>
</robot>)");
  std::vector<std::string> warnings;
  LoadOptions options;
  options.floating_base = true;
  const Model model = load_urdf(path, options, &warnings);
  ASSERT_EQ(warnings.size(), 1u);  // the placeholder tensor of 'tool'
  EXPECT_NE(warnings[0].find("controller.urdf:4: warning: link 'tool'"), std::string::npos) << warnings[0];
  EXPECT_EQ(model.nlink, 2);                     // tool lumped into l1
  EXPECT_GE(model.frame_index("tool"), 0);       // and kept as a frame
  EXPECT_EQ(model.nq, 8);
  const JointRef j1 = model.joint("j1");
  EXPECT_EQ(j1.q_index, 7);
  EXPECT_EQ(j1.nq, 1);
  EXPECT_EQ(j1.v_index, 6);
  EXPECT_EQ(j1.nv, 1);
  EXPECT_EQ(model.joint("base").nq, 7);          // the free joint, by the prefix of its coordinates
  try {
    model.joint("j_1");
    FAIL() << "no error";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("no joint 'j_1' in model 'r' (did you mean 'j1'?)"), std::string::npos) << e.what();
  }
  // the full library's load_model does the same for URDF and model files
  EXPECT_EQ(load_model(path, options).nlink, 2);
  options.lump_fixed_links = false;
  EXPECT_EQ(load_model(path, options).nlink, 3);
  options.strict = true;
  EXPECT_THROW(load_model(path, options), InputError);
}

TEST(Urdf, FloatingBaseNeedsOneWeldedRoot) {
  const std::string path = write("two_roots.urdf", R"(<robot name="r">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ja" type="fixed"><parent link="world"/><child link="a"/></joint>
  <joint name="jb" type="continuous"><parent link="world"/><child link="b"/><axis xyz="0 0 1"/></joint>
</robot>)");
  ModelSpec spec = read_model_spec(path);
  try {
    add_floating_base(spec);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one link attached to the world; this model has 2 (a, b)"), std::string::npos)
        << e.what();
  }
}

TEST(Urdf, DegenerateInertiaWarnsUnlessStrict) {
  const std::string path = write("placeholder.urdf", R"(<robot name="r">
  <link name="base">
    <inertial><mass value="1e-6"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="1e-6" ixz="1e-6" iyz="1e-6"/></inertial>
  </link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  std::vector<std::string> warnings;
  ModelSpec spec = read_model_spec(path, &warnings);
  build_model(spec, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("placeholder.urdf:2: warning: link 'base'"), std::string::npos) << warnings[0];
  spec.degenerate_inertia_is_warning = false;
  EXPECT_THROW(build_model(spec), InputError);
  // a negative eigenvalue is never accepted
  const std::string negative = write("negative.urdf", R"(<robot name="r">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="-1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>)");
  EXPECT_THROW(load_model(negative), InputError);
}

struct BadUrdf {
  const char* name;
  std::string text;
  const char* message;
};
void PrintTo(const BadUrdf& b, std::ostream* os) { *os << b.name; }
class UrdfBadFile : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(UrdfBadFile, ExitTwoOneLine) {
  const std::string path = write(std::string(GetParam().name) + ".urdf", GetParam().text);
  const test::CommandResult r = test::run_eom("info " + path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, UrdfBadFile,
    ::testing::Values(
        BadUrdf{"missing_parent",
                "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\">\n<parent link=\"nothere\"/><child link=\"b\"/></joint>\n</robot>\n",
                "missing_parent.urdf:4: error: malformed URDF: Failed to build tree: parent link [nothere] of joint [j] not found."},
        BadUrdf{"bad_number",
                "<robot name=\"r\">\n<link name=\"a\">\n<inertial><mass value=\"1.x\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n</link>\n</robot>\n",
                "bad_number.urdf:3: error: '1.x' in value=\"1.x\" of <mass> is not a finite number"},
        BadUrdf{"cycle",
                "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<link name=\"c\"/>\n<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n<joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n</robot>\n",
                "closed loop"},
        BadUrdf{"malformed_xml", "<robot name=\"r\">\n<link name=\"a\">\n</lin>\n</robot>\n", "malformed_xml.urdf:3: error: malformed XML"},
        BadUrdf{"planar_joint",
                "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"slide\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n",
                "urdf:4: error: joint 'slide' is planar"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
