// Malformed, hostile and huge input: every case is one line on stderr saying
// what and where, exit status 2, nothing on stdout; never a crash, a hang or a
// silent NaN. Inputs are made here, big and deep enough to have crashed eom.
#include <gtest/gtest.h>

#include <filesystem>

#include <fstream>
#include <sstream>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

using test::BadRun;

const std::string kBiped = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";

std::string biped_text() {
  std::ifstream in(kBiped);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

const std::string kInertial =
    R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)";

std::string pendulum_urdf(const std::string& joint_extra, const std::string& link_body) {
  return "<robot name=\"p\">\n<link name=\"base\"/>\n"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 0 1\"/>\n" +
         joint_extra + "\n</joint>\n<link name=\"l1\">\n" + link_body + "\n</link>\n</robot>\n";
}
const std::string kLimit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";

std::string symlink_to_dev_zero() {
  const std::string path = test::write_temp_file("zero.yaml", "");
  std::remove(path.c_str());
  EXPECT_EQ(::symlink("/dev/zero", path.c_str()), 0);
  return path;
}

class Hostile : public ::testing::TestWithParam<BadRun> {};
TEST_P(Hostile, ExitTwoOneLineNoOutput) { test::expect_clean_failure(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Files, Hostile,
    ::testing::Values(
        BadRun{"deep_expression",
               "info " + test::write_temp_file("deep_expr.yaml", replaced(biped_text(), "m_leg: 5 ", "m_leg: " + std::string(50000, '(') + "5" + std::string(50000, ')') + " ")),
               "nested too deeply (more than 200 levels)"},
        BadRun{"long_sign_run",
               "info " + test::write_temp_file("signs.yaml", replaced(biped_text(), "m_leg: 5 ", "m_leg: " + std::string(50000, '-') + "5 ")),
               "too many signs in a row"},
        BadRun{"deep_yaml_flow", "info " + test::write_temp_file("deep_flow.yaml", "name: x\nparameters: " + std::string(50000, '[') + std::string(50000, ']') + "\n"),
               "nested more than 500 levels deep"},
        BadRun{"invalid_utf8", "info " + test::write_temp_file("utf8.yaml", replaced(biped_text(), "three_link_biped", "bip\xff\xfe" "ed")),
               "utf8.yaml:19: error: invalid UTF-8 (byte 0xFF)"},
        BadRun{"nul_byte", "info " + test::write_temp_file("nul.yaml", std::string("name: a\n\0b\n", 11)), "nul.yaml:2: error: contains a NUL byte"},
        BadRun{"directory", "info " + std::string(EOM_SOURCE_DIR) + "/examples", "examples: error: is a directory, not a model file"},
        BadRun{"dev_zero", "info " + symlink_to_dev_zero(), "error: the model file is too large (more than 64 MiB)"},
        BadRun{"huge_com", "eval " + test::write_temp_file("bigcom.yaml", replaced(biped_text(), "com: [0, l_leg/2, 0]", "com: [0, -1e200, 0]")) + " --q \"0 0 0 0 0\"",
               ": error: link 'leg1': mass and centre of mass overflow double precision"},
        BadRun{"huge_mass", "eval " + test::write_temp_file("bigmass.yaml", replaced(biped_text(), "m_leg: 5 ", "m_leg: 1e308 ")) + " --q \"0 0 0 0 0\"",
               "D is not finite (overflow)"},
        BadRun{"massless_leaf",
               "eval " + test::write_temp_file("massless.yaml", "name: m\nactuated: [q1, q2]\nlinks:\n"
                                                                 "  - {name: a, parent: world, joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}, mass: 1, com: [1, 0, 0], inertia: {ixx: 1, iyy: 1, izz: 1}}\n"
                                                                 "  - {name: b, parent: a, joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}}\n") +
                   " --q \"0 0\" --u \"0 0\"",
               "the mass matrix is singular: coordinate 'q2' of link 'b' moves no mass or inertia"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Urdf, Hostile,
    ::testing::Values(
        BadRun{"mass_without_value", "info " + test::write_temp_file("nomass.urdf", pendulum_urdf(kLimit, R"(<inertial><mass/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)")),
               "nomass.urdf:7: error: <mass> of link 'l1' has no value"},
        BadRun{"inverted_limits", "info " + test::write_temp_file("invlim.urdf", pendulum_urdf(R"(<limit lower="3" upper="-3" effort="1" velocity="1"/>)", kInertial)),
               "invlim.urdf:4: error: joint 'j1': lower limit 3 is above upper limit -3"},
        BadRun{"two_inertials", "info " + test::write_temp_file("two.urdf", pendulum_urdf(kLimit, kInertial + "\n" + kInertial)),
               "two.urdf:8: error: link 'l1' has a second <inertial>; URDF allows one (line 7 has the first)"},
        BadRun{"self_parent",
               "info " + test::write_temp_file("self.urdf", "<robot name=\"p\">\n<link name=\"base\"/>\n<link name=\"l2\">" + kInertial +
                                                                "</link>\n<joint name=\"j2\" type=\"fixed\"><parent link=\"l2\"/><child link=\"l2\"/></joint>\n</robot>\n"),
               "self.urdf:4: error: joint 'j2' attaches link 'l2' to itself"},
        BadRun{"malformed_xml", "info " + test::write_temp_file("bad.urdf", "<robot name=\"p\">\n<link name=\"base\">\n</lin>\n</robot>\n"),
               "bad.urdf:3: error: malformed XML"},
        BadRun{"deep_xml", "info " + test::write_temp_file("deep.urdf", "<robot name=\"p\">\n" + [] {
                 std::string s;
                 for (int i = 0; i < 100000; ++i) s += "<a>";
                 return s;
               }()), "deep.urdf:2: error: malformed URDF: elements nested more than 100 levels deep"},
        BadRun{"bad_number", "info " + test::write_temp_file("num.urdf", pendulum_urdf(R"(<limit lower="-1" upper="1e999" effort="1" velocity="1"/>)", kInertial)),
               "num.urdf:4: error: '1e999' in upper=\"1e999\" of <limit> is not a finite number"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    CommandLine, Hostile,
    ::testing::Values(
        BadRun{"tower_of_powers", "eval " + kBiped + " --q \"9^9^9 0 0 0 0\"", "too large to compute exactly"},
        BadRun{"overflowing_state", "eval " + kBiped + " --q \"1e308 0 0 0 0\"", "is not finite (overflow)"},
        BadRun{"invalid_utf8_argument", "eval " + kBiped + " --q \"$(printf '\\377')\"", "eom: error: argument 4 is not valid UTF-8"},
        BadRun{"unknown_command", "evl", "eom: error: unknown command 'evl' for 'eom' (did you mean 'eval'?)"},
        BadRun{"unknown_nested_command", "inertia boxx", "unknown command 'boxx' for 'eom inertia' (did you mean 'box'?)"},
        BadRun{"unknown_option", "eval " + kBiped + " --qq 1", "unknown option '--qq' for 'eom eval' (did you mean '--q'?)"},
        BadRun{"no_inputs_hint",
               "eval " + test::write_temp_file("noinputs.yaml", "name: m\nlinks:\n  - {name: a, parent: world, joint: {type: revolute, axis: [0, 0, 1]}, mass: 1, com: [1, 0, 0], inertia: {ixx: 1, iyy: 1, izz: 1}}\n") +
                   " --q 0 --u 1",
               "the model has no inputs: list the actuated coordinates under 'actuated:'"},
        BadRun{"division_by_zero", "eval " + kBiped + " --q \"0/0 0 0 0 0\"", "--q: error: value 1 (x) '0/0': division by zero in '0/0'"},
        BadRun{"overflowing_inertia", "inertia box --mass 1e308 --size \"1e308 1 1\"",
               "--mass: error: the inertia's entry (2, 2) = 8.3333E922 kg m^2 overflows a double"},
        BadRun{"energy_file_without_kinetic_energy", "eval " + test::write_temp_file("u_only.yaml", "coordinates: [q1]\npotential_energy: 9.81*sin(q1)\n") + " --q 0",
               "u_only.yaml:1: error: the energy file has no 'kinetic_energy'"},
        BadRun{"energy_file_for_a_model_command", "info " + test::write_temp_file("energy.yaml", "coordinates: [q1]\nkinetic_energy: q1dot^2/2\n"),
               "energy.yaml:2: error: 'kinetic_energy': this is an energy file"},
        BadRun{"floating_base_hint",
               "eval " + test::write_temp_file("one.urdf", pendulum_urdf(kLimit, kInertial)) + " --q \"0 0 0 0 0 0 1 0\"",
               "with --floating-base the base's 7 coordinates (x y z qx qy qz qw) come first"}),
    [](const auto& info) { return std::string(info.param.name); });

// Valid but extreme input gives the right answer.
TEST(HostileValid, LongLinkNameLoads) {
  const std::string name(100000, 'a');
  const std::string path = test::write_temp_file("long.urdf", "<robot name=\"r\"><link name=\"" + name + "\">" + kInertial + "</link></robot>");
  const test::CommandResult r = test::run_eom("info " + path + " --format json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(name), std::string::npos);
}

TEST(HostileValid, PowersAssociateToTheRight) {
  const test::CommandResult r = test::run_eom("eval " + kBiped + " --q \"2^3^2/256 0 0 0 0\" --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"q\": [2.0, 0.0,"), std::string::npos) << r.out.substr(0, 400);  // 2^9/256 = 2
}

TEST(HostileValid, LongChainLoadsInTreeOrder) {
  std::string urdf = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  const int n = 2000;
  for (int i = 1; i <= n; ++i) {
    urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
            "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/></joint>\n";
    urdf += "<link name=\"l" + std::to_string(i) + "\">" + kInertial + "</link>\n";
  }
  urdf += "</robot>\n";
  const std::string path = test::write_temp_file("chain.urdf", urdf);
  const test::CommandResult r = test::run_eom("info " + path + " --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"nq\": 2000"), std::string::npos);
  EXPECT_NE(r.out.find("\"j2000\""), std::string::npos);
}

}  // namespace
}  // namespace eom
