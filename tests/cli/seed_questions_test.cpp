// Every seed question has a command: seed 002 problem 2 (a) the transforms
// 0_T_C1 and 0_T_C2, (i) tau_1 and tau_2 in closed form; and the outputs the
// other commands owe (inertia JSON, lagrange --only, all outputs or none).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kRpArm = std::string(EOM_SOURCE_DIR) + "/examples/rp_manipulator.yaml";

bool has_line(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos;
}

// Seed 002 2(a): 0_T_C1 = [c1 -s1 0 L1 c1/2; s1 c1 0 L1 s1/2; 0 0 1 0; 0 0 0 1],
// 0_T_C2 = [c1 -s1 0 L1 c1; s1 c1 0 L1 s1; 0 0 1 d2; 0 0 0 1].
TEST(SeedQuestions, PoseOfCentreOfMassFramesInClosedForm) {
  const test::CommandResult r = test::run_eom("pose " + kRpArm + " --frame link1@com,link2@com");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"T_link1_com[1,1] = cos(theta1)", "T_link1_com[1,2] = -sin(theta1)", "T_link1_com[1,4] = 1/2*L1*cos(theta1)",
                           "T_link1_com[2,1] = sin(theta1)", "T_link1_com[2,2] = cos(theta1)", "T_link1_com[2,4] = 1/2*L1*sin(theta1)",
                           "T_link1_com[3,3] = 1", "T_link1_com[4,4] = 1", "T_link2_com[1,4] = L1*cos(theta1)",
                           "T_link2_com[2,4] = L1*sin(theta1)", "T_link2_com[3,4] = d2", "T_link2_com[4,4] = 1"}) {
    EXPECT_TRUE(has_line(r.out, line)) << line << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("T_link1_com[3,4]"), std::string::npos);  // zero entries are not listed
}

TEST(SeedQuestions, PoseAtAConfigurationMatchesTheClosedForm) {
  const test::CommandResult r = test::run_eom("pose " + kRpArm + " --frame link1@com,link2 --q \"30deg 0.2\" --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frames"].size(), 2u);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), L1 = 0.5;
  const auto& T1 = j["frames"][0]["T"];
  EXPECT_EQ(j["frames"][0]["term"], "T_link1_com");
  EXPECT_EQ(j["frames"][0]["origin"], "com");
  EXPECT_NEAR(T1[0][0].get<double>(), c, 1e-15);
  EXPECT_NEAR(T1[0][1].get<double>(), -s, 1e-15);
  EXPECT_NEAR(T1[0][3].get<double>(), L1 / 2 * c, 1e-15);
  EXPECT_NEAR(T1[1][3].get<double>(), L1 / 2 * s, 1e-15);
  const auto& T2 = j["frames"][1]["T"];
  EXPECT_NEAR(T2[0][3].get<double>(), L1 * c, 1e-15);
  EXPECT_NEAR(T2[2][3].get<double>(), 0.2, 1e-15);
  EXPECT_EQ(T2[3][3].get<double>(), 1.0);
}

// Seed 002 2(i): tau1 = (m1 L1^2/3 + m1 h^2/12 + m2 L1^2 + m2 h^2/6) theta1ddot, tau2 = m2 d2ddot + m2 g.
TEST(SeedQuestions, TauInClosedForm) {
  const test::CommandResult r = test::run_eom("derive " + kRpArm + " --only tau");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has_line(r.out, "tau[1] = 1/3*m1*L1^2*theta1ddot+1/12*m1*h^2*theta1ddot+m2*L1^2*theta1ddot+1/6*m2*h^2*theta1ddot")) << r.out;
  EXPECT_TRUE(has_line(r.out, "tau[2] = m2*g+m2*d2ddot")) << r.out;
  EXPECT_EQ(r.out.find("\nD ("), std::string::npos);  // only what was asked
}

TEST(SeedQuestions, LagrangeOnly) {
  const test::CommandResult r = test::run_eom("lagrange " + std::string(EOM_SOURCE_DIR) + "/examples/three_link_absolute_energy.yaml --only G");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has_line(r.out, "G[2] = 981/5")) << r.out;
  EXPECT_EQ(r.out.find("\nD ("), std::string::npos);
}

// Seed 002 1(b): the box's tensor diag(40, 20, 52)
TEST(SeedQuestions, InertiaJson) {
  const test::CommandResult r = test::run_eom("inertia box --mass 12 --size \"4 6 2\" --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inertia"][0][0].get<double>(), 40);
  EXPECT_EQ(j["inertia"][1][1].get<double>(), 20);
  EXPECT_EQ(j["inertia"][2][2].get<double>(), 52);
  EXPECT_EQ(j["inertia"][0][1].get<double>(), 0);
}

TEST(SeedQuestions, AllOutputsOrNone) {
  const std::string plot = test::write_temp_file("plot.svg", "");
  std::filesystem::remove(plot);
  const test::CommandResult r =
      test::run_eom("trajectory cubic --q0 0 --qf 1 --tf 1 --plot " + plot + " --format csv -o /nonexistent-dir/samples.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir/samples.csv: error: cannot write the output file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(plot));
  EXPECT_FALSE(std::filesystem::exists(plot + ".eom-partial"));
}

class MoreBadInput : public ::testing::TestWithParam<test::BadRun> {};
TEST_P(MoreBadInput, ExitTwoOneLineNoOutput) { test::expect_clean_failure(GetParam()); }
INSTANTIATE_TEST_SUITE_P(
    Cases, MoreBadInput,
    ::testing::Values(test::BadRun{"zero_axis", "inertia transform --mass 1 --inertia \"1 1 1 0 0 0\" --axis-angle \"0 0 0 1\"", "--axis-angle: error: the axis is zero"},
                      test::BadRun{"tiny_duration", "trajectory cubic --q0 0 --qf 1 --tf 1e-300", "--tf: error: joint 1: the coefficients overflow"},
                      test::BadRun{"unknown_frame", "pose " + kRpArm + " --frame linkk1", "unknown link 'linkk1' (did you mean 'link1'?)"},
                      test::BadRun{"unknown_term", "derive " + kRpArm + " --only taus", "unknown term 'taus' (did you mean 'tau'?)"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
