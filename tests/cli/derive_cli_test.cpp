// Tests `eom derive` and `eom lagrange` from the command line: the issue's
// acceptance commands, every output format (the Python runs, the JSON parses
// in SymPy, the LaTeX compiles where a TeX engine exists), and bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kBiped = std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml";
const std::string kEnergy = std::string(EOM_SOURCE_DIR) + "/examples/three_link_absolute_energy.yaml";
const std::string kState = "--q \"0.3 0.9 2.5 2.1 0.4\" --qd \"-0.2 0.1 0.5 -0.7 0.3\"";

bool has_python_with(const std::string& modules) {
  return std::system(("/usr/bin/python3 -c 'import " + modules + "' >/dev/null 2>&1").c_str()) == 0;
}

TEST(DeriveCli, AcceptanceTextHasTheSeedsEntries) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --format text");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"D[1,3] = 5/2*cos(q1+q3)\n", "G[2] = 981/5\n", "D[3,3] = 7/4\n", "D[5,5] = 41/8\n",
                           "G[3] = -981/40*sin(q1+q3)\n", "B[3,1] = 1\n", "B[4,2] = 1\n",
                           "C[1,3] = -5/2*sin(q1+q3)*(q1dot+q3dot)\n", "U = 981/5*y+981/40*cos(q1+q3)+981/40*cos(q2+q3)+981/40*cos(q3)\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << "missing: " << line << "\n" << r.out;
  }
}

TEST(DeriveCli, OnlyAndKeepSymbolic) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --only D --keep-symbolic m_leg,l_leg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("D[1,1] = 10+2*m_leg\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("D[1,3] = 1/2*m_leg*l_leg*cos(q1+q3)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("G["), std::string::npos);
}

TEST(LagrangeCli, AcceptanceReproducesSeedAbsoluteForms) {
  const test::CommandResult r = test::run_eom("lagrange " + kEnergy);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* line : {"D[1,3] = -5/2*cos(th1)\n", "D[1,4] = 5/2*cos(th2)\n", "D[5,5] = 13/8\n",
                           "G[4] = 981/40*sin(th2)\n", "G[5] = -981/40*sin(th3)\n", "B[4,2] = -1\n", "B[5,1] = -1\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << "missing: " << line << "\n" << r.out;
  }
}

// The JSON's strings, parsed by SymPy and evaluated, equal `eom eval`.
TEST(DeriveCli, JsonParsesInSympyAndMatchesEval) {
  if (!has_python_with("sympy")) GTEST_SKIP() << "python3 with sympy not installed";
  const std::string json = test::write_temp_file("biped.json", test::run_eom("derive " + kBiped + " --format json").out);
  const std::string script = test::write_temp_file("check.py", R"(
import json, sys, sympy
d = json.load(open(sys.argv[1]))
q = [0.3, 0.9, 2.5, 2.1, 0.4]; qd = [-0.2, 0.1, 0.5, -0.7, 0.3]
at = {sympy.Symbol(n): v for n, v in zip(d["coordinates"] + d["velocities"], q + qd)}
val = lambda s: float(sympy.sympify(s).subs(at))
print(json.dumps({"D": [[val(x) for x in row] for row in d["D"]], "G": [val(x) for x in d["G"]],
                  "T": val(d["T"]), "Cqd": [val(x) for x in d["Cqd"]]}))
)");
  const test::CommandResult py = [&] {
    test::CommandResult out;
    const std::string cmd = "/usr/bin/python3 " + script + " " + json + " > " + json + ".out 2>&1";
    out.status = std::system(cmd.c_str());
    return out;
  }();
  ASSERT_EQ(py.status, 0);
  std::ifstream in(json + ".out");
  const nlohmann::json sym = nlohmann::json::parse(in);
  const nlohmann::json num = nlohmann::json::parse(test::run_eom("eval " + kBiped + " " + kState + " --format json").out);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(sym["D"][r][c].get<double>(), num["D"][r][c].get<double>(), 1e-12);
    EXPECT_NEAR(sym["G"][r].get<double>(), num["G"][r].get<double>(), 1e-12);
    EXPECT_NEAR(sym["Cqd"][r].get<double>(), num["Cqd"][r].get<double>(), 1e-12);
  }
  EXPECT_NEAR(sym["T"].get<double>(), num["T"].get<double>(), 1e-12);
}

TEST(DeriveCli, PythonModuleRunsAndMatchesEval) {
  if (!has_python_with("numpy")) GTEST_SKIP() << "python3 with numpy not installed";
  const std::string module = test::write_temp_file("biped_eom.py", "");
  ASSERT_EQ(test::run_eom("derive " + kBiped + " --format python -o " + module).status, 0);
  const std::string out = module + ".out";
  const std::string cmd = "cd $(dirname " + module + ") && /usr/bin/python3 -c 'import json, numpy as np, biped_eom as m; "
                          "q = np.array([0.3, 0.9, 2.5, 2.1, 0.4]); qd = np.array([-0.2, 0.1, 0.5, -0.7, 0.3]); "
                          "print(json.dumps({\"D\": m.mass_matrix(q).tolist(), \"C\": m.coriolis_matrix(q, qd).tolist(), "
                          "\"G\": m.gravity(q).tolist(), \"T\": m.kinetic_energy(q, qd)}))' > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const nlohmann::json py = nlohmann::json::parse(in);
  const nlohmann::json num = nlohmann::json::parse(test::run_eom("eval " + kBiped + " " + kState + " --format json").out);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      EXPECT_NEAR(py["D"][r][c].get<double>(), num["D"][r][c].get<double>(), 1e-12);
      EXPECT_NEAR(py["C"][r][c].get<double>(), num["C"][r][c].get<double>(), 1e-12);
    }
    EXPECT_NEAR(py["G"][r].get<double>(), num["G"][r].get<double>(), 1e-12);
  }
  EXPECT_NEAR(py["T"].get<double>(), num["T"].get<double>(), 1e-12);
}

// The recursive form as a Python module runs and equals eom eval; its JSON
// lists the intermediates in order and the operation counts.
TEST(DeriveCli, RecursivePythonAndJsonMatchEval) {
  if (!has_python_with("numpy, sympy")) GTEST_SKIP() << "python3 with numpy and sympy not installed";
  const std::string module = test::write_temp_file("biped_rec.py", "");
  ASSERT_EQ(test::run_eom("derive " + kBiped + " --form recursive --format python -o " + module).status, 0);
  const std::string json = test::write_temp_file("biped_rec.json", test::run_eom("derive " + kBiped + " --form recursive --format json").out);
  const std::string out = module + ".out";
  const std::string script = test::write_temp_file("check_rec.py", R"(
import json, sys, sympy, numpy as np
sys.path.insert(0, sys.argv[1].rsplit('/', 1)[0])
import biped_rec as m
q = np.array([0.3, 0.9, 2.5, 2.1, 0.4]); qd = np.array([-0.2, 0.1, 0.5, -0.7, 0.3])
d = json.load(open(sys.argv[2]))
at = {sympy.Symbol(n): v for n, v in zip(d["coordinates"] + d["velocities"], list(q) + list(qd))}
for name, value in d["intermediates"]:
    at[sympy.Symbol(name)] = float(sympy.sympify(value).subs(at))
D = [[float(sympy.sympify(e).subs(at)) for e in row] for row in d["D"]]
print(json.dumps({"D": m.mass_matrix(q).tolist(), "Cqd": m.coriolis_vector(q, qd).tolist(), "G": m.gravity(q).tolist(),
                  "D_json": D, "operations": d["operations"]}))
)");
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + module + " " + json + " > " + out + " 2>&1").c_str()), 0)
      << test::read_file(out);
  std::ifstream in(out);
  const nlohmann::json py = nlohmann::json::parse(in);
  const nlohmann::json num = nlohmann::json::parse(test::run_eom("eval " + kBiped + " " + kState + " --format json").out);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      EXPECT_NEAR(py["D"][r][c].get<double>(), num["D"][r][c].get<double>(), 1e-12);
      EXPECT_NEAR(py["D_json"][r][c].get<double>(), num["D"][r][c].get<double>(), 1e-12);
    }
    EXPECT_NEAR(py["Cqd"][r].get<double>(), num["Cqd"][r].get<double>(), 1e-12);
    EXPECT_NEAR(py["G"][r].get<double>(), num["G"][r].get<double>(), 1e-12);
  }
  EXPECT_GT(py["operations"]["multiplications"].get<int>(), 10);
}

// The issue's acceptance: UR5's D and G carry no round-off term (its URDF's
// rpy 1.57079632679 is pi/2 to the 11 decimals written), one note per snapped
// angle; --no-snap brings the 1e-12 terms back.
TEST(DeriveCli, Ur5ClosedFormsHaveNoRoundoff) {
  const std::string ur5 = std::string(EOM_ROBOTS_DIR) + "/ur5.urdf";
  if (!std::ifstream(ur5)) GTEST_SKIP() << "the shared robots are absent: " << ur5;
  const test::CommandResult r = test::run_eom("derive " + ur5 + " --only D,G");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("e-"), std::string::npos) << "a number in exponent form (round-off) in\n" << r.out.substr(0, 3000);
  EXPECT_NE(r.out.find("D[1,1] = 1.726546021315875+0.877509769205*cos(2*shoulder_lift_joint)"), std::string::npos)
      << r.out.substr(0, 600);
  std::size_t notes = 0;
  for (std::size_t at = r.err.find(": note: rpy "); at != std::string::npos; at = r.err.find(": note: rpy ", at + 1)) ++notes;
  EXPECT_EQ(notes, 5u) << r.err;
  const test::CommandResult raw = test::run_eom("derive " + ur5 + " --only D,G --no-snap");
  ASSERT_EQ(raw.status, 0) << raw.err;
  EXPECT_NE(raw.out.find("e-12*sin(2*shoulder_lift_joint)"), std::string::npos) << raw.out.substr(0, 600);
  EXPECT_EQ(raw.err.find("note"), std::string::npos) << raw.err;
}

TEST(DeriveCli, BaseParametersOfTheBiped) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --regressor --base-parameters");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("beta (the 10 base parameters"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beta[1] = m_leg1+m_leg2+m_torso\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beta_value[1] = 20\n"), std::string::npos) << r.out;
}

TEST(DeriveCli, LatexIsACompleteDocument) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --format latex");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\\documentclass"), std::string::npos);
  EXPECT_NE(r.out.find("\\begin{bmatrix}"), std::string::npos);
  EXPECT_NE(r.out.find("\\frac{5}{2} \\cos\\left(q_{1} + q_{3}\\right)"), std::string::npos) << r.out;
  // an entry of C qdot is (C qdot)_2, never C \dot q_2 (C times qdot_2)
  EXPECT_NE(r.out.find("\\left(C(q, \\dot q)\\, \\dot q\\right)_{2} &="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\\end{document}"), std::string::npos);
}

// Every LaTeX document eom writes typesets: pdflatex (installed by
// scripts/install-deps.sh) compiles it without errors and without overfull
// boxes, and no plain-text notation (qd_j^2, coriolis_pairs) is left in it.
struct LatexCase {
  const char* name;
  std::string args;
};
void PrintTo(const LatexCase& c, std::ostream* os) { *os << c.name; }
class LatexDocument : public ::testing::TestWithParam<LatexCase> {};

TEST_P(LatexDocument, CompilesCleanly) {
  const test::CommandResult r = test::run_eom(GetParam().args + " --format latex");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* plain : {"qd\\_", "coriolis\\_pairs", "\\textless{}", "C \\dot q_"}) {
    EXPECT_EQ(r.out.find(plain), std::string::npos) << plain << " in\n" << r.out;
  }
  ASSERT_EQ(std::system("which pdflatex >/dev/null 2>&1"), 0) << "pdflatex is missing: run scripts/install-deps.sh";
  const std::string name = std::string(GetParam().name);
  const std::string tex = test::write_temp_file(name + ".tex", r.out);
  const std::string dir = tex.substr(0, tex.rfind('/'));
  const std::string cmd = "cd " + dir + " && pdflatex -interaction=nonstopmode -halt-on-error " + name + ".tex >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "pdflatex failed; see " << dir << "/" << name << ".log";
  std::ifstream log(dir + "/" + name + ".log");
  std::string line;
  while (std::getline(log, line)) {
    EXPECT_EQ(line.rfind("!", 0), std::string::npos) << line;
    EXPECT_EQ(line.find("Overfull"), std::string::npos) << line;
  }
}

const std::string kRpArmModel = std::string(EOM_SOURCE_DIR) + "/examples/rp_manipulator.yaml";
INSTANTIATE_TEST_SUITE_P(
    Documents, LatexDocument,
    ::testing::Values(LatexCase{"biped", "derive " + kBiped},
                      LatexCase{"biped_symbolic", "derive " + kBiped + " --keep-symbolic all"},
                      LatexCase{"craig", "derive " + kRpArmModel + " --form craig --partials"},
                      LatexCase{"tau", "derive " + kRpArmModel + " --only tau"},
                      LatexCase{"regressor", "derive " + kRpArmModel + " --regressor"},
                      LatexCase{"lagrange", "lagrange " + std::string(EOM_SOURCE_DIR) + "/examples/three_link_absolute_energy.yaml"},
                      LatexCase{"transform", "transform " + kBiped + " --to \"x, y, th1 = q1 + q3 - pi, th2 = pi - q2 - q3, th3 = q3\""},
                      LatexCase{"pose", "pose " + kRpArmModel + " --frame link1@com,link2@com"},
                      LatexCase{"impact_map", "derive " + kBiped + " --contact foot2"},
                      LatexCase{"recursive", "derive " + kBiped + " --form recursive --only D,Cqd,G,tau"},
                      LatexCase{"recursive_symbolic", "derive " + kRpArmModel + " --form recursive --keep-symbolic all"},
                      LatexCase{"base_parameters", "derive " + kBiped + " --regressor --base-parameters"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(DeriveCli, MatlabIsAFunctionFile) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --format matlab");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("function [D, C, G, B, P, Pdot, T, U, Cqd] = three_link_biped_dynamics(q, qd)\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("D(1,3) = 5/2*"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nend\n"), std::string::npos);
}

// --name names the function; a partial parameter struct keeps the file's
// values for the fields it leaves out
TEST(DeriveCli, MatlabNameAndParameterDefaults) {
  const test::CommandResult r = test::run_eom("derive " + kBiped + " --format matlab --keep-symbolic m_leg,l_leg --name biped_eom");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("function [D, C, G, B, P, Pdot, T, U, Cqd] = biped_eom(q, qd, p)\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("if nargin < 3\n  p = struct();\nend\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("if ~isfield(p, 'm_leg'), p.m_leg = 5; end\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("if ~isfield(p, 'l_leg'), p.l_leg = 1; end\n"), std::string::npos) << r.out;
  const test::CommandResult bad = test::run_eom("derive " + kBiped + " --name f");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--name: error: names the MATLAB function; it goes with --format matlab"), std::string::npos) << bad.err;
}

TEST(DeriveCli, OutputFileIsWholeOrAbsent) {
  const std::string path = test::write_temp_file("absent.txt", "") + ".new";
  const test::CommandResult bad = test::run_eom("derive " + kBiped + " --only X -o " + path);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(std::system(("test -e " + path).c_str()), 0) << "a failed run left " << path;
  const test::CommandResult good = test::run_eom("derive " + kBiped + " --only G -o " + path);
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(good.out, "");
  EXPECT_EQ(std::system(("grep -q 'G\\[2\\] = 981/5' " + path).c_str()), 0);
}

using test::BadRun;

class SymbolicBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(SymbolicBadInput, ExitTwoOneLineNoOutput) { test::expect_clean_failure(GetParam()); }

const std::string kBadEnergy = test::write_temp_file("bad_energy.yaml", "coordinates: [a, a]\nkinetic_energy: adot^2\npotential_energy: 0\n");
const std::string kVelocityU = test::write_temp_file("velocity_u.yaml", "coordinates: [a]\nkinetic_energy: adot^2\npotential_energy: adot\n");
const std::string kBadExpr = test::write_temp_file("bad_expr.yaml", "coordinates: [a]\nkinetic_energy: adot^2 +* 2\npotential_energy: 0\n");
const std::string kSevenMasses = test::write_temp_file(
    "seven_masses.yaml", "coordinates: [a, b, c, d, e, f, g]\nkinetic_energy: adot^2 + bdot^2 + cdot^2 + ddot^2 + edot^2 + fdot^2 + gdot^2\n"
                         "potential_energy: a\n");
// a body with a leg: with --floating-base its root gets a free joint (nq = nv + 1)
const std::string kHopper = test::write_temp_file(
    "hopper.urdf",
    "<robot name=\"hopper\">\n"
    "  <link name=\"body\"><inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
    "  <link name=\"leg\"><inertial><origin xyz=\"0 0 -0.2\"/><mass value=\"0.5\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
    "  <joint name=\"hip\" type=\"revolute\"><parent link=\"body\"/><child link=\"leg\"/><axis xyz=\"0 1 0\"/>"
    "<limit effort=\"10\" velocity=\"10\" lower=\"-1\" upper=\"1\"/></joint>\n"
    "</robot>\n");

INSTANTIATE_TEST_SUITE_P(
    Cases, SymbolicBadInput,
    ::testing::Values(
        BadRun{"unknown_term", "derive " + kBiped + " --only D,X", "--only: error: unknown term 'X'"},
        BadRun{"unknown_partial", "derive " + kBiped + " --only dtau_dx", "unknown term 'dtau_dx' (did you mean 'dtau_dq'?)"},
        BadRun{"recursive_partial", "derive " + kBiped + " --form recursive --only dG_dq",
               "--only: error: the recursive form gives D, Cqd, G, B and tau, not 'dG_dq' (the partials are closed forms of the Lagrange form)"},
        BadRun{"floating_partial", "derive " + kHopper + " --floating-base --only dtau_dq",
               "hopper.urdf:2: error: link 'body' has a free (floating-base) joint: closed-form equations need one coordinate per velocity"},
        BadRun{"forward_partial_too_big", "derive " + kSevenMasses + " --only dqdd_dtau",
               "--only: error: the closed-form forward-dynamics partials are for models of at most 6 velocities (this one has 7"},
        BadRun{"unknown_kept", "derive " + kBiped + " --keep-symbolic m_lg", "did you mean 'm_leg'?"},
        BadRun{"unknown_format", "derive " + kBiped + " --format word", "--format"},
        BadRun{"coordinate_twice", "lagrange " + kBadEnergy, "bad_energy.yaml:1: error: coordinate 'a' is named twice"},
        BadRun{"velocity_in_U", "lagrange " + kVelocityU, "velocity_u.yaml:3: error: potential_energy depends on a velocity"},
        BadRun{"unparsable", "lagrange " + kBadExpr, "bad_expr.yaml:2: error: kinetic_energy 'adot^2 +* 2': expected a value before '*' (column 9)"},
        BadRun{"missing_file", "lagrange /nonexistent.yaml", "cannot open"},
        BadRun{"over_budget", "derive " + kBiped + " --budget 10",
               "three_link.yaml: error: expanding the closed forms of three_link_biped exceeds the work budget"},
        BadRun{"base_without_regressor", "derive " + kBiped + " --base-parameters", "--base-parameters: error: goes with --regressor"},
        BadRun{"base_recursive", "derive " + kBiped + " --regressor --base-parameters --form recursive", "does not go with --form recursive"},
        BadRun{"recursive_C", "derive " + kBiped + " --form recursive --only C", "the recursive form gives D, Cqd, G, B and tau"},
        BadRun{"recursive_energy_file", "derive " + kEnergy + " --form recursive", "need a model file, not an energy file"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace eom
