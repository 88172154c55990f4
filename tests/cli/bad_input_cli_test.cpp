// Tests that bad input to `eom eval` gives exit status 2, one line on stderr
// saying what and where, and nothing on stdout.
#include <gtest/gtest.h>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kBipedFile = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";
const std::string kQ = "--q \"0.5 sqrt(3)/2 150deg 120deg 30deg\"";

using test::BadRun;

class EvalBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(EvalBadInput, ExitTwoOneLineNoOutput) { test::expect_clean_failure(GetParam()); }

const std::string kBadMass = test::write_temp_file("bad_mass.yaml", R"(name: bad
links:
  - name: a
    parent: world
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: -1
    inertia: {ixx: 1, iyy: 1, izz: 1}
)");

// a two-link URDF written here, so these cases do not need ../shared/robots
const std::string kArmUrdf = test::write_temp_file("arm.urdf", R"(<robot name="arm">
  <link name="base_link"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");

INSTANTIATE_TEST_SUITE_P(
    Cases, EvalBadInput,
    ::testing::Values(
        BadRun{"wrong_count", "eval " + kBipedFile + " --q \"1 2 3 4\"", "--q: error: expected 5 values (x y q1 q2 q3), got 4"},
        BadRun{"nan", "eval " + kBipedFile + " --q \"1 2 nan 4 5\"", "not a finite number"},
        BadRun{"infinite", "eval " + kBipedFile + " --q \"1 2 1e999 4 5\"", "out of range"},
        BadRun{"unknown_unit", "eval " + kBipedFile + " --q \"1 2 150dg 4 5\"", "unknown unit 'dg'"},
        BadRun{"bad_expression", "eval " + kBipedFile + " --q \"1 2 sqrt(3 4 5\"", "--q"},
        BadRun{"qd_count", "eval " + kBipedFile + " " + kQ + " --qd \"1 2\"", "--qd: error: expected 5 values"},
        BadRun{"u_count", "eval " + kBipedFile + " " + kQ + " --u \"1 2 3\"", "--u: error: expected 2 values"},
        BadRun{"unknown_parameter", "eval " + kBipedFile + " " + kQ + " --set m_lg=3", "did you mean 'm_leg'?"},
        BadRun{"missing_file", "eval /nonexistent.yaml " + kQ, "/nonexistent.yaml: error: cannot open"},
        BadRun{"bad_mass", "eval " + kBadMass + " --q 0", "bad_mass.yaml:6: error: link 'a': mass must be positive"},
        BadRun{"unknown_format", "eval " + kBipedFile + " " + kQ + " --format xml", "--format"},
        BadRun{"no_subcommand", "", "eom: error"},
        BadRun{"unknown_option", "eval " + kBipedFile + " " + kQ + " --qq 1", "--qq"},
        BadRun{"floating_zero_quaternion",
               "eval " + kArmUrdf + " --floating-base --q \"0 0 0 0 0 0 0 0.1 0.2\"",
               "free joint 'base_link' is zero"},
        BadRun{"floating_moving_root", "eval " + kBipedFile + " --floating-base " + kQ, "a floating base replaces a fixed one"},
        BadRun{"derive_floating", "derive " + kArmUrdf + " --floating-base",
               "closed-form equations need one coordinate per velocity"},
        BadRun{"codegen_unwritable", "codegen " + kBipedFile + " -o /proc/eom_cannot", "cannot create the output folder"},
        BadRun{"codegen_unknown_function", "codegen " + kBipedFile + " -o /tmp/eom_codegen_never --only mass_matrx",
               "--only: error: unknown function 'mass_matrx' (did you mean 'mass_matrix'?)"},
        BadRun{"codegen_impact_without_contacts", "codegen " + kBipedFile + " -o /tmp/eom_codegen_never --only impact",
               "--only: error: impact needs --contact"},
        BadRun{"codegen_unknown_contact", "codegen " + kBipedFile + " -o /tmp/eom_codegen_never --contact fot1",
               "no contact 'fot1' in model 'three_link_biped' (did you mean 'foot1'?)"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
