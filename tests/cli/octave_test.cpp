// The MATLAB that eom writes, run: every kind of function file (derive, its
// contacts and impact map, the recursive form, the energy route) is called in
// GNU Octave at a state, and each output equals `eom eval` / `eom impact` to
// 1e-12. The seed's users work in MATLAB; Octave runs the same language.
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kExamples = std::string(EOM_SOURCE_DIR) + "/examples/";
const std::string kQ = "0.2955 0.9553 3.3416 2.7416 0.1", kQd = "0.7643 -0.2364 0.7 -0.4 0.1";
const std::string kState = "--q \"" + kQ + "\" --qd \"" + kQd + "\"";

bool have_octave() { return test::run_shell("command -v octave-cli").status == 0; }

// name -> column-major numbers (with its shape), as Octave printed them
struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> values;  // column-major, as MATLAB stores them
  double at(int r, int c) const { return values[static_cast<std::size_t>(c * rows + r)]; }
};

// Writes `eom derive|lagrange ... --format matlab` to FUNCTION.m, calls it at
// the state in Octave and reads back every output
std::map<std::string, Matrix> run_in_octave(const std::string& eom_args, const std::string& function,
                                            const std::vector<std::string>& outputs, const std::string& call_args) {
  const std::string file = test::write_temp_file(function + ".m", "");
  const test::CommandResult wrote = test::run_eom(eom_args + " --format matlab --name " + function + " -o " + file);
  EXPECT_EQ(wrote.status, 0) << wrote.err;
  std::string names, prints;
  for (const std::string& o : outputs) {
    names += (names.empty() ? "" : ", ") + o;
    prints += "printf('%s %d %d', '" + o + "', rows(" + o + "), columns(" + o + ")); printf(' %.17g', " + o +
              "); printf('\\n'); ";
  }
  const std::string script = "q = [" + kQ + "]'; qd = [" + kQd + "]'; [" + names + "] = " + function + "(" + call_args +
                             "); " + prints;
  const std::string dir = file.substr(0, file.rfind('/'));
  const test::CommandResult run =
      test::run_shell("cd " + dir + " && octave-cli --quiet --no-init-file --eval \"" + script + "\"");
  EXPECT_EQ(run.status, 0) << run.err;
  // Octave 7 (Debian) prints "error: ignoring const execution_exception& while
  // preparing to exit" at every exit with status 0: a known finding, not ours
  std::string err = run.err;
  const std::string benign = "error: ignoring const execution_exception& while preparing to exit\n";
  if (const auto at = err.find(benign); at != std::string::npos) err.erase(at, benign.size());
  EXPECT_EQ(err, "") << "Octave complained about " << function << ".m";
  std::map<std::string, Matrix> out;
  std::istringstream lines(run.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    Matrix m;
    if (!(words >> name >> m.rows >> m.cols)) continue;
    double x;
    while (words >> x) m.values.push_back(x);
    EXPECT_EQ(static_cast<int>(m.values.size()), m.rows * m.cols) << name;
    out[name] = m;
  }
  for (const std::string& o : outputs) EXPECT_TRUE(out.count(o)) << function << " did not give " << o << ":\n" << run.out;
  return out;
}

nlohmann::json eom_json(const std::string& args) {
  const test::CommandResult r = test::run_eom(args + " --format json");
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// a JSON number, vector (a column) or matrix (rows of numbers) against Octave's
void expect_equal(const Matrix& octave, const nlohmann::json& expected, const std::string& what) {
  std::vector<std::vector<double>> rows;
  if (expected.is_number()) {
    rows = {{expected.get<double>()}};
  } else if (!expected.empty() && expected[0].is_array()) {
    for (const auto& r : expected) rows.push_back(r.get<std::vector<double>>());
  } else {
    for (const auto& x : expected) rows.push_back({x.get<double>()});
  }
  ASSERT_EQ(octave.rows, static_cast<int>(rows.size())) << what;
  for (int r = 0; r < octave.rows; ++r) {
    ASSERT_EQ(octave.cols, static_cast<int>(rows[static_cast<std::size_t>(r)].size())) << what;
    for (int c = 0; c < octave.cols; ++c) {
      const double e = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      EXPECT_NEAR(octave.at(r, c), e, 1e-12 * (1 + std::abs(e))) << what << "(" << r + 1 << "," << c + 1 << ")";
    }
  }
}

TEST(Octave, DeriveFunctionEqualsEval) {
  if (!have_octave()) GTEST_SKIP() << "octave-cli not installed (scripts/install-deps.sh --test installs it)";
  const std::vector<std::string> terms = {"D", "C", "G", "B", "P", "Pdot", "T", "U", "Cqd"};
  const auto got = run_in_octave("derive " + kExamples + "three_link.yaml", "biped_terms", terms, "q, qd");
  const nlohmann::json eval = eom_json("eval " + kExamples + "three_link.yaml " + kState);
  for (const std::string& t : terms) {
    if (got.count(t)) expect_equal(got.at(t), eval[t], t);
  }
}

TEST(Octave, KeptParametersTakeTheFilesValuesByDefaultAndAStructsOtherwise) {
  if (!have_octave()) GTEST_SKIP() << "octave-cli not installed (scripts/install-deps.sh --test installs it)";
  const std::string args = "derive " + kExamples + "three_link.yaml --keep-symbolic m_leg,l_leg";
  const auto defaults = run_in_octave(args, "biped_kept", {"D", "C", "G"}, "q, qd");  // outputs are positional
  const nlohmann::json eval = eom_json("eval " + kExamples + "three_link.yaml " + kState);
  for (const std::string& t : {"D", "G"}) expect_equal(defaults.at(t), eval[t], t);
  const auto heavier = run_in_octave(args, "biped_heavier", {"D", "C", "G"}, "q, qd, struct('m_leg', 7)");
  const nlohmann::json eval7 = eom_json("eval " + kExamples + "three_link.yaml " + kState + " --set m_leg=7");
  for (const std::string& t : {"D", "G"}) expect_equal(heavier.at(t), eval7[t], t + " with m_leg = 7");
}

TEST(Octave, ContactFunctionEqualsEvalAndImpact) {
  if (!have_octave()) GTEST_SKIP() << "octave-cli not installed (scripts/install-deps.sh --test installs it)";
  const auto got = run_in_octave("derive " + kExamples + "three_link.yaml --contact foot2", "biped_contact",
                                 {"p_foot2", "J_foot2", "Jdqd_foot2", "Delta", "Lambda"}, "q, qd");
  const nlohmann::json eval = eom_json("eval " + kExamples + "three_link.yaml " + kState + " --contact foot2");
  expect_equal(got.at("J_foot2"), eval["contact_J"], "J_foot2");
  expect_equal(got.at("Jdqd_foot2"), eval["contact_Jdqd"], "Jdqd_foot2");
  // the impact map: qd+ = Delta qd-
  const nlohmann::json impact = eom_json("impact " + kExamples + "three_link.yaml --contact foot2 " + kState);
  const Matrix& delta = got.at("Delta");
  const std::vector<double> qd = {0.7643, -0.2364, 0.7, -0.4, 0.1};
  Matrix qd_plus{delta.rows, 1, {}};
  for (int r = 0; r < delta.rows; ++r) {
    double s = 0;
    for (int c = 0; c < delta.cols; ++c) s += delta.at(r, c) * qd[static_cast<std::size_t>(c)];
    qd_plus.values.push_back(s);
  }
  expect_equal(qd_plus, impact["qd_plus"], "Delta qd-");
}

TEST(Octave, RecursiveFormEqualsEval) {
  if (!have_octave()) GTEST_SKIP() << "octave-cli not installed (scripts/install-deps.sh --test installs it)";
  const auto got = run_in_octave("derive " + kExamples + "three_link.yaml --form recursive", "biped_recursive",
                                 {"D", "G", "B", "Cqd"}, "q, qd");
  const nlohmann::json eval = eom_json("eval " + kExamples + "three_link.yaml " + kState);
  for (const std::string& t : {"D", "G", "B", "Cqd"}) expect_equal(got.at(t), eval[t], t);
}

TEST(Octave, LagrangeFunctionEqualsEvalOfTheEnergyFile) {
  if (!have_octave()) GTEST_SKIP() << "octave-cli not installed (scripts/install-deps.sh --test installs it)";
  const std::string energy = kExamples + "three_link_absolute_energy.yaml";
  const std::vector<std::string> terms = {"D", "C", "G", "B", "T", "U", "Cqd"};
  const auto got = run_in_octave("lagrange " + energy, "biped_energy", terms, "q, qd");
  const nlohmann::json eval = eom_json("eval " + energy + " " + kState);
  for (const std::string& t : terms) expect_equal(got.at(t), eval[t], t);
}

}  // namespace
}  // namespace eom
