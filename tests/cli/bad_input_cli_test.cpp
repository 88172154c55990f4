// Tests that bad input to `eom eval` gives exit status 2, one line on stderr
// saying what and where, and nothing on stdout.
#include <gtest/gtest.h>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kModel = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";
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

INSTANTIATE_TEST_SUITE_P(
    Cases, EvalBadInput,
    ::testing::Values(
        BadRun{"wrong_count", "eval " + kModel + " --q \"1 2 3 4\"", "--q: error: expected 5 values (x y q1 q2 q3), got 4"},
        BadRun{"nan", "eval " + kModel + " --q \"1 2 nan 4 5\"", "not a finite number"},
        BadRun{"infinite", "eval " + kModel + " --q \"1 2 1e999 4 5\"", "out of range"},
        BadRun{"unknown_unit", "eval " + kModel + " --q \"1 2 150dg 4 5\"", "unknown unit 'dg'"},
        BadRun{"bad_expression", "eval " + kModel + " --q \"1 2 sqrt(3 4 5\"", "--q"},
        BadRun{"qd_count", "eval " + kModel + " " + kQ + " --qd \"1 2\"", "--qd: error: expected 5 values"},
        BadRun{"u_count", "eval " + kModel + " " + kQ + " --u \"1 2 3\"", "--u: error: expected 2 values"},
        BadRun{"unknown_parameter", "eval " + kModel + " " + kQ + " --set m_lg=3", "did you mean 'm_leg'?"},
        BadRun{"missing_file", "eval /nonexistent.yaml " + kQ, "/nonexistent.yaml: error: cannot open"},
        BadRun{"bad_mass", "eval " + kBadMass + " --q 0", "bad_mass.yaml:6: error: link 'a': mass must be positive"},
        BadRun{"unknown_format", "eval " + kModel + " " + kQ + " --format xml", "--format"},
        BadRun{"no_subcommand", "", "eom: error"},
        BadRun{"unknown_option", "eval " + kModel + " " + kQ + " --qq 1", "--qq"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
