// Tests `eom inertia`, `eom jacobian` and `eom derive --form craig` from the
// command line: seed 002's numbers and forms, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kRp = std::string(EOM_SOURCE_DIR) + "/examples/rp_manipulator.yaml";
const std::string kSeedTransform =
    "--transform \"1/sqrt(2) -1/sqrt(2) 0 1; 1/sqrt(2) 1/sqrt(2) 0 1; 0 0 1 2; 0 0 0 1\"";

nlohmann::json json_of(const std::string& args) {
  const test::CommandResult r = test::run_eom(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(InertiaCli, SeedBox) {
  const nlohmann::json j = json_of("inertia --format json box --mass 12 --size \"4 6 2\"");
  EXPECT_EQ(j["inertia"], nlohmann::json({{40, 0, 0}, {0, 20, 0}, {0, 0, 52}}));
}

TEST(InertiaCli, AcceptanceTransformGivesSeedTensor) {
  const nlohmann::json j = json_of("inertia --format json transform --mass 12 --inertia \"40 0 0; 0 20 0; 0 0 52\" " + kSeedTransform);
  const std::vector<std::vector<double>> expected = {{90, -2, -24}, {-2, 90, -24}, {-24, -24, 76}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["inertia"][r][c].get<double>(), expected[r][c], 1e-12);
  const std::vector<double> diagonal = {30, 30, 52};
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(j["rotated"][r][r].get<double>(), diagonal[r], 1e-12);
  // the same with rpy and a translation, and back with --inverse
  const nlohmann::json k = json_of("inertia --format json transform --mass 12 --inertia \"40 20 52\" --rpy \"0 0 45deg\" --translation \"1 1 2\"");
  EXPECT_NEAR(k["inertia"][0][1].get<double>(), -2, 1e-12);
  const nlohmann::json back = json_of("inertia --format json transform --inverse --mass 12 --inertia \"90 -2 -24; -2 90 -24; -24 -24 76\" " + kSeedTransform);
  EXPECT_NEAR(back["inertia"][0][0].get<double>(), 40, 1e-12);
  EXPECT_NEAR(back["inertia"][1][1].get<double>(), 20, 1e-12);
  EXPECT_NEAR(back["inertia"][0][1].get<double>(), 0, 1e-12);
}

TEST(InertiaCli, SymbolicLinkInertiaOfSeedTwoD) {
  const test::CommandResult r = test::run_eom("inertia box --mass m1 --size \"L1 h h\"");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1/6*m1*h^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1/12*m1*(L1^2+h^2)"), std::string::npos) << r.out;
}

TEST(InertiaCli, Composite) {
  const nlohmann::json j = json_of("inertia --format json composite --part \"1 | 1 0 0 | 0 0 0\" --part \"1 | -1 0 0 | 0 0 0\"");
  EXPECT_EQ(j["mass"], 2);
  EXPECT_EQ(j["inertia"][1][1], 2);
}

TEST(CraigCli, AcceptanceRpManipulator) {
  const test::CommandResult r = test::run_eom("derive " + kRp + " --form craig --keep-symbolic all");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("M[1,1] = 1/3*m1*L1^2+1/12*m1*h^2+m2*L1^2+1/6*m2*h^2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("M[2,2] = m2\n"), std::string::npos);
  EXPECT_NE(r.out.find("centrifugal (centrifugal matrix: coefficients of qd_j^2; 2x2, all entries 0)"), std::string::npos);
  EXPECT_NE(r.out.find("coriolis (Coriolis matrix: coefficients of the products in coriolis_pairs; 2x1, all entries 0)"), std::string::npos);
  EXPECT_NE(r.out.find("G[2] = m2*g\n"), std::string::npos);
  const nlohmann::json j = json_of("derive " + kRp + " --form craig --format json --partials");
  for (const char* key : {"M", "centrifugal", "coriolis", "coriolis_pairs", "G", "dM_dtheta1", "dM_dd2"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["coriolis_pairs"], nlohmann::json({"theta1dot*d2dot"}));
}

TEST(CraigCli, TwoLinkArmHasCraigsCentrifugalAndCoriolisTerms) {
  const test::CommandResult r = test::run_eom("derive " + std::string(EOM_SOURCE_DIR) + "/examples/two_link_arm.yaml --form craig --keep-symbolic all");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("centrifugal[1,2] = -m2*l1*lc2*sin(q2)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("centrifugal[2,1] = m2*l1*lc2*sin(q2)\n"), std::string::npos);
  EXPECT_NE(r.out.find("coriolis[1] = -2*m2*l1*lc2*sin(q2)\n"), std::string::npos);
}

TEST(JacobianCli, SeedRpJacobians) {
  const test::CommandResult r = test::run_eom("jacobian " + kRp + " --body link2 --keep-symbolic all");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"Jv[1,1] = -L1*sin(theta1)\n", "Jv[2,1] = L1*cos(theta1)\n", "Jv[3,2] = 1\n", "Jw[3,1] = 1\n", "Jw[3,2] = 0\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
  }
  const nlohmann::json j = json_of("jacobian " + kRp + " --body link1 --q \"0.7 0.3\" --format json");
  EXPECT_NEAR(j["Jv"][0][0].get<double>(), -0.25 * std::sin(0.7), 1e-14);
  // in C1's frame, Jw is (0, 0, 1) for theta1: the seed's C1_Jw1
  const nlohmann::json k = json_of("jacobian " + kRp + " --body link1 --frame link1 --q \"0.7 0.3\" --format json");
  EXPECT_NEAR(k["Jw"][2][0].get<double>(), 1.0, 1e-14);
  EXPECT_NEAR(k["Jv"][1][0].get<double>(), 0.25, 1e-14);
}

using test::BadRun;
class MechanicsBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(MechanicsBadInput, ExitTwoOneLineNoOutput) { test::expect_clean_failure(GetParam()); }

const std::string kBadDh = test::write_temp_file("bad_dh.yaml", "dh:\n  convention: modified\n  rows:\n    - {name: a, joint: [revolute, 0, 0]}\n");

INSTANTIATE_TEST_SUITE_P(
    Cases, MechanicsBadInput,
    ::testing::Values(
        BadRun{"triangle", "inertia transform --mass 1 --inertia \"1 1 3\" --rpy \"0 0 0\"", "triangle inequality"},
        BadRun{"negative_definite", "inertia check --inertia \"1 -1 1\"", "not positive definite"},
        BadRun{"not_a_rotation", "inertia transform --mass 1 --inertia \"1 1 1\" --rotation \"1 0 0; 0 2 0; 0 0 1\"", "not a rotation"},
        BadRun{"zero_mass", "inertia box --mass 0 --size \"1 1 1\"", "--mass: error: must be positive"},
        BadRun{"bad_transform_row", "inertia transform --mass 1 --inertia \"1 1 1\" --transform \"1 0 0 0; 0 1 0 0; 0 0 1 0; 1 0 0 1\"", "0 0 0 1"},
        BadRun{"dh_columns", "derive " + kBadDh, "bad_dh.yaml:4: error: DH row 'a': 'joint' needs 5 columns"},
        BadRun{"unknown_body", "jacobian " + kRp + " --body link3", "no link 'link3'"},
        BadRun{"partials_without_craig", "derive " + kRp + " --partials", "--partials: error: goes with --form craig"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom

namespace eom {
namespace {

const std::string kBiped3 = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";
const std::string kTo = "--to \"x, y, th1 = q1 + q3 - pi, th2 = pi - q2 - q3, th3 = q3\"";

TEST(TransformCli, AcceptanceSeedStates) {
  const nlohmann::json j = json_of("transform " + kBiped3 + " " + kTo +
                                   " --q \"0.3420 0.9397 170deg 20deg 30deg\" --qd \"-0.1225 -0.2369 0.5310 0.5904 0.6263\" --format json");
  const std::vector<double> qt = {0.3420, 0.9397, 0.3491, 2.2689, 0.5236}, qtd = {-0.1225, -0.2369, 1.1573, -1.2167, 0.6263};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(j["qt"][k].get<double>(), qt[k], 0.5e-4);
    EXPECT_NEAR(j["qtdot"][k].get<double>(), qtd[k], 0.5e-4);
  }
  EXPECT_NEAR(j["D"][0][3].get<double>(), -1.6070, 0.5e-4);
  EXPECT_NEAR(j["G"][3].get<double>(), 18.7872, 0.5e-4);
  EXPECT_NEAR(j["Cqd"][0].get<double>(), -2.1802, 0.5e-4);
  EXPECT_EQ(j["B"][4], nlohmann::json({-1.0, -1.0}));
  EXPECT_EQ(j["affine"], true);
}

TEST(TransformCli, ClosedFormsAndEnergyFileRoundTrip) {
  const std::string file = test::write_temp_file("absolute.yaml", "");
  const test::CommandResult r = test::run_eom("transform " + kBiped3 + " " + kTo + " --write " + file);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("det A = -1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("q1 = pi+th1-th3\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("D[1,4] = 5/2*cos(th2)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("G[5] = -981/40*sin(th3)\n"), std::string::npos) << r.out;
  // the written energy file works with lagrange and eval
  const test::CommandResult l = test::run_eom("lagrange " + file);
  ASSERT_EQ(l.status, 0) << l.err;
  EXPECT_NE(l.out.find("D[1,4] = 5/2*cos(th2)\n"), std::string::npos) << l.out;
  EXPECT_NE(l.out.find("B[5,2] = -1\n"), std::string::npos) << l.out;
  const nlohmann::json e = json_of("eval " + file + " --q \"0.5 sqrt(3)/2 0 30deg 30deg\" --qd \"-0.8049 -0.4430 1.0236 -1.8448 0.9298\" --format json");
  EXPECT_NEAR(e["D"][0][3].get<double>(), 2.1651, 0.5e-4);
  EXPECT_NEAR(e["T"].get<double>(), 18.2289, 0.5e-4);
}

TEST(TransformCli, BadMapsExitTwo) {
  for (const std::string& args : {"transform " + kBiped3 + " --to \"x, y, a = q1 + q2, b = 2*q1 + 2*q2, c = q3\"",
                                  "transform " + kBiped3 + " --to \"x, y, a = q1^3, b = q2, c = q3\" --q \"0 0 0 1 1\"",
                                  "transform " + kBiped3 + " --to \"x, y, a = q1^3, b = q2, c = q3\""}) {
    const test::CommandResult r = test::run_eom(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}

}  // namespace
}  // namespace eom

namespace eom {
namespace {

TEST(TrajectoryCli, AcceptanceCubicWithPlot) {
  const std::string svg = test::write_temp_file("t.svg", "");
  const test::CommandResult r = test::run_eom("trajectory cubic --q0 0 --qf 1 --qd0 0 --qdf 0 --tf 2 --plot " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"f0(t) = 1-3*t^2+2*t^3\n", "f2(t) = t-2*t^2+t^3\n", "g3(t) = -t^2/tf+t^3/tf^2\n", "a0 = th0\n", "a1 = thd0\n",
                           "a2 = 0.75  a3 = -0.25"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
  }
  // the plot is well-formed SVG with labelled axes and three panels
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  for (const char* label : {"t (s)", "position q (rad or m)", "velocity dq/dt (per s)", "acceleration (per s^2)", "q1"}) {
    EXPECT_NE(text.find(label), std::string::npos) << label;
  }
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 10, true);
  EXPECT_NE(r.err.find("plot written to " + svg), std::string::npos) << r.err;  // a message, not a result
  EXPECT_EQ(r.out.find("plot written"), std::string::npos);
  if (std::system("/usr/bin/python3 -c 'import xml.etree.ElementTree' 2>/dev/null") == 0) {
    EXPECT_EQ(std::system(("/usr/bin/python3 -c 'import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
                           "sys.exit(0 if len(r.findall(\"{http://www.w3.org/2000/svg}polyline\")) == 3 else 1)' " + svg).c_str()),
              0);
  }
}

TEST(TrajectoryCli, SamplesAsCsvAndJson) {
  const test::CommandResult csv = test::run_eom("trajectory cubic --q0 \"0 1\" --qf \"1 -1\" --tf 2 --format csv --samples 5");
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("t,q1,q1dot,q1ddot,q2,q2dot,q2ddot\n0,0,0,1.5,1,0,-3\n", 0), 0u) << csv.out;
  // round-off is printed as the zero it is, names label the columns, and
  // --samples leaves the plot's resolution alone
  const std::string svg = test::write_temp_file("few.svg", "");
  const test::CommandResult named = test::run_eom("trajectory spline --times \"0 1 3\" --points \"0 1 0\" --natural --format csv --samples 7 --names elbow --plot " + svg);
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_EQ(named.out.rfind("t,elbow,elbowdot,elbowddot\n", 0), 0u) << named.out;
  EXPECT_EQ(named.out.find("e-1"), std::string::npos) << named.out;  // no 2.2e-16
  std::ifstream in(svg);
  const std::string plot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(plot.find("elbow"), std::string::npos);
  EXPECT_GT(std::count(plot.begin(), plot.end(), ','), 3 * 400);  // 501 points a curve, not 7
  const nlohmann::json j = json_of("trajectory spline --times \"0 1 3\" --points \"0 1 0\" --natural --format json --samples 3");
  EXPECT_EQ(j["segments"][0].size(), 2u);
  EXPECT_NEAR(j["qdd"][0][0].get<double>(), 0, 1e-12);
  EXPECT_NEAR(j["q"][0][2].get<double>(), 0, 1e-12);
}

TEST(TrajectoryCli, BadInputExitTwo) {
  for (const std::string& args : {std::string("trajectory cubic --q0 0 --qf 1 --tf 0"), std::string("trajectory cubic --q0 0 --qf 1 --tf -2"),
                                  std::string("trajectory spline --times \"0 2 1\" --points \"0 1 2\" --natural"),
                                  std::string("trajectory spline --times \"0 1 2\" --points \"0 1 2\""),
                                  std::string("trajectory cubic --q0 \"0 1\" --qf 1 --tf 1")}) {
    const test::CommandResult r = test::run_eom(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}

}  // namespace
}  // namespace eom
