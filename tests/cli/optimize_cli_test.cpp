// eom optimize: Kelly's five-link biped from the command line, its outputs,
// the hybrid file it writes, and one line for each mistake in a problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/bad_run.hpp"
#include "support/run_command.hpp"

namespace eom {
namespace {

const std::string kExample = std::string(EOM_SOURCE_DIR) + "/examples/five_link_walking.yaml";

// Under the sanitizers (8x slower) the problems are half the size: the same code paths
#ifdef EOM_SANITIZED_BUILD
constexpr int kIntervals = 12;  // (at 10 IPOPT stops at "an acceptable level")
#else
constexpr int kIntervals = 20;
#endif
const std::string kIntervalsLine = "intervals: " + std::to_string(kIntervals);

// the example with its model named absolutely and `from` replaced by `to`, in a temp file
std::string variant(const std::string& name, const std::string& from = "", const std::string& to = "", const std::string& from2 = "",
                    const std::string& to2 = "") {
  std::string text = test::read_file(kExample);
  const auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) text.replace(at, a.size(), b);
  };
  replace("model: five_link_biped.yaml", "model: " + std::string(EOM_SOURCE_DIR) + "/examples/five_link_biped.yaml");
  replace("intervals: 100", kIntervalsLine);
  if (!from.empty()) replace(from, to);
  if (!from2.empty()) replace(from2, to2);
  return test::write_temp_file(name, text);
}

TEST(OptimizeCli, KellysBipedWithEveryOutput) {
  const std::string dir = ::testing::TempDir();
  const std::string json = dir + "opt.json", csv = dir + "opt.csv", svg = dir + "opt.svg", yaml = dir + "opt_gait.yaml";
  for (const std::string& f : {json, csv, svg, yaml}) std::filesystem::remove(f);
  const std::string file = variant("opt.yaml");
  const test::CommandResult r = test::run_eom("optimize " + file + " --format json -o " + json + " --plot " + svg + " --write-hybrid " + yaml);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "optimal solution found");
  EXPECT_NEAR(j["cost"].get<double>(), 263.6, 0.3);  // 12 intervals: 263.72, 20: 263.5 (100: 263.6985)
  EXPECT_NEAR(j["step_length"].get<double>(), 0.4, 1e-8);
  EXPECT_NEAR(j["duration"].get<double>(), 0.6, 1e-12);
  EXPECT_LT(j["max_violation"].get<double>(), 1e-8);
  EXPECT_LE(j["peak_torque"].get<double>(), 100 + 1e-6);
  EXPECT_GT(j["min_normal_force"].get<double>(), 0);
  // the written controller walks near the gait (a fit of the free optimum)
  ASSERT_TRUE(j.contains("written_gait")) << r.out;
  EXPECT_LT(j["written_gait"]["period_difference"].get<double>(), 2e-2) << j["written_gait"].dump();
  // every node in the JSON and CSV results
  const nlohmann::json result = nlohmann::json::parse(test::read_file(json));
  ASSERT_EQ(result["phases"].size(), 1u);
  EXPECT_EQ(result["phases"][0]["q"].size(), static_cast<std::size_t>(2 * kIntervals + 1));  // Hermite-Simpson: 2 N + 1 nodes
  EXPECT_EQ(result["phases"][0]["u"][0].size(), 4u);
  ASSERT_EQ(test::run_eom("optimize " + file + " --warm-start " + json + " -o " + csv).status, 0);
  const std::string table = test::read_file(csv);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 2 * kIntervals + 2);
  EXPECT_EQ(table.rfind("phase,t,x,y,torso,femur1,knee1,femur2,knee2,", 0), 0u) << table.substr(0, 200);
  EXPECT_NE(test::read_file(svg).find("<svg"), std::string::npos);
  // eom gait takes the written file
  const test::CommandResult g = test::run_eom("gait " + yaml + " --format json");
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_NEAR(nlohmann::json::parse(g.out)["period"].get<double>(), 0.6, 0.6 * 2e-2);
  // and a warm start converges in fewer iterations (50 from the file's guess)
  const test::CommandResult w = test::run_eom("optimize " + file + " --format json --warm-start " + json);
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_LT(nlohmann::json::parse(w.out)["iterations"].get<int>(), 30);
}

// Issue 28's acceptance: RABBIT on FROST's URDF, the optimiser's controller walked by eom gait
TEST(OptimizeCli, RabbitsGaitAndTheControllerItWrites) {
  const std::string urdf = std::string(EOM_ROBOTS_DIR) + "/rabbit.urdf";
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "../shared/robots/rabbit.urdf is absent";
  const std::string yaml = ::testing::TempDir() + "rabbit_gait.yaml", html = ::testing::TempDir() + "rabbit_gait.html";
  std::filesystem::remove(yaml);
  std::filesystem::remove(html);
  const test::CommandResult r = test::run_eom("optimize " + std::string(EOM_SOURCE_DIR) + "/examples/rabbit_walking.yaml --format json --write-hybrid " +
                                              yaml + " --animate " + html);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "optimal solution found");
  EXPECT_NEAR(j["speed"].get<double>(), 0.75, 1e-8);
  EXPECT_TRUE(j["physical"].get<bool>());
  const test::CommandResult g = test::run_eom("gait " + yaml + " --format json");
  ASSERT_EQ(g.status, 0) << g.err;
  const nlohmann::json gait = nlohmann::json::parse(g.out);
  // the period eom optimize reported for its controller is eom gait's, to the digits printed
  EXPECT_NEAR(gait["period"].get<double>(), j["written_gait"]["period"].get<double>(), 1e-9);
  // and within the mesh's error of the optimiser's (2.9e-3 at FROST's 10 intervals; as h^2 with more)
  EXPECT_LT(j["written_gait"]["period_difference"].get<double>(), 5e-3);
  EXPECT_TRUE(gait["stable"].get<bool>());
  // the file records the optimum, and eom gait says how near its orbit is and why not nearer, as eom optimize did
  const nlohmann::json& optimum = gait["optimum"];
  EXPECT_EQ(optimum["intervals"].get<int>(), 10);
  EXPECT_NEAR(optimum["period"].get<double>(), j["duration"].get<double>(), 1e-12);
  EXPECT_NEAR(optimum["period_error"].get<double>(), j["written_gait"]["period_difference"].get<double>(), 1e-9);
  EXPECT_NEAR(optimum["fixed_point_error"].get<double>(), j["written_gait"]["state_difference"].get<double>(), 1e-9);
  EXPECT_FALSE(optimum["agrees"].get<bool>());
  EXPECT_NE(optimum["explanation"].get<std::string>().find("collocation points of its 10 intervals"), std::string::npos) << optimum.dump();
  EXPECT_NE(test::run_eom("gait " + yaml).out.find("the optimiser's gait (the file's optimum, 10 intervals)"), std::string::npos);
  // the animation: four cycles of 21 nodes, the impacts marked
  const std::string page = test::read_file(html);
  EXPECT_NE(page.find("<html"), std::string::npos);
  EXPECT_NE(page.find("its cycle 4 times"), std::string::npos);
}

TEST(OptimizeCli, AnOptimumThatSlipsIsFlagged) {
  // Kelly's problem holds the foot whatever the force; on a ground of mu = 0.1 the foot would slip
  const std::string file = variant("slip.yaml", "domains:", "ground: {friction: 0.1}\ndomains:");
  const test::CommandResult r = test::run_eom("optimize " + file + " --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["physical"].get<bool>());
  EXPECT_NE(j["unphysical"].get<std::string>().find("beyond mu = 0.1: the foot would slip"), std::string::npos) << j.dump();
  const test::CommandResult t = test::run_eom("optimize " + file);
  EXPECT_NE(t.out.find("NOT PHYSICAL: "), std::string::npos) << t.out;
  // the file's own ground (mu = 1) holds it
  EXPECT_TRUE(nlohmann::json::parse(test::run_eom("optimize " + variant("grip.yaml") + " --format json").out)["physical"].get<bool>());
}

TEST(OptimizeCli, DerivativeCheckerFindsNothing) {
  const test::CommandResult r = test::run_eom("optimize " + variant("dc.yaml", kIntervalsLine, "intervals: 3") +
                                              " --format json --check-derivatives");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["derivative_errors"], 0);
}

class OptimizeBadInput : public ::testing::TestWithParam<test::BadRun> {};
TEST_P(OptimizeBadInput, OneLineExitTwo) { test::expect_clean_failure(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Cases, OptimizeBadInput,
    ::testing::Values(
        test::BadRun{"no_section", "optimize " + std::string(EOM_SOURCE_DIR) + "/examples/compass_gait.yaml", "no 'optimize:' section"},
        test::BadRun{"empty_bounds", "optimize " + variant("b1.yaml", "u: 100", "u: [10, -10]"),
                     "b1.yaml:37: error: input: the lower bound 10 is above the upper -10"},
        test::BadRun{"zero_intervals", "optimize " + variant("b2.yaml", kIntervalsLine, "intervals: 0"), "b2.yaml:27: error: intervals must be >= 1, not 0"},
        test::BadRun{"unknown_coordinate", "optimize " + variant("b3.yaml", "torso: pi/2,", "torsoo: pi/2,"),
                     "no coordinate 'torsoo' (did you mean 'torso'?)"},
        test::BadRun{"degree_zero", "optimize " + variant("b4.yaml", "degree: 6", "degree: 0"),
                     "the Bezier degree must be a whole number from 1 to 20, not 0"},
        test::BadRun{"no_duration", "optimize " + variant("b5.yaml", "      duration: 0.6\n", ""), "a phase needs its duration"},
        test::BadRun{"infinite_duration", "optimize " + variant("b6.yaml", "duration: 0.6", "duration: [0.5, 1e400]"), "is not finite"},
        test::BadRun{"unknown_key", "optimize " + variant("b7.yaml", "  bounds:", "  bound:"), "unknown key 'bound' in the optimize section (did you mean 'bounds'?)"},
        test::BadRun{"unknown_transcription", "optimize " + variant("b8.yaml", "hermite_simpson", "simpson"), "unknown transcription 'simpson'"},
        test::BadRun{"unknown_symbol", "optimize " + variant("b9.yaml", "expression: femur1 + knee1", "expression: femur1 + knee3"), "knee3"},
        test::BadRun{"infeasible", "optimize " + variant("b10.yaml", "step: 0.4", "step: 3", "  bounds:", "  solver: {max_iterations: 40}\n  bounds:") + " --format json",
                     "IPOPT: "},
        test::BadRun{"output_format", "optimize " + kExample + " -o gait.txt", "-o: error: the result goes to a .json or .csv file"},
        test::BadRun{"hybrid_format", "optimize " + kExample + " --write-hybrid gait.json", "--write-hybrid: error: the hybrid file goes to a .yaml file"},
        test::BadRun{"animate_format", "optimize " + kExample + " --animate gait.svg", "--animate: error: the animation goes to an .html file"},
        test::BadRun{"warm_start_missing", "optimize " + variant("b11.yaml") + " --warm-start /nonexistent/result.json", "result.json"}));

}  // namespace
}  // namespace eom
