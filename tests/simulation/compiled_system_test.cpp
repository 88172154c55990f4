// Compiled systems (.eomc): what is read runs exactly as what was written,
// and a damaged file is one InputError naming the field, never a crash.
#include <functional>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "eom/core/error.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/compiled_system.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace eom {
namespace {

CompiledSystem compiled(const std::string& example) {
  CompiledSystem c = compiled_system_of(read_hybrid_yaml(std::string(EOM_SOURCE_DIR) + "/examples/" + example));
  c.source = example;
  return c;
}

TEST(CompiledSystem, ReadSystemsSimulateBitForBitAsTheFiles) {
  for (const char* example : {"three_link_walking.yaml", "compass_gait.yaml", "simplest_walker.yaml"}) {
    SCOPED_TRACE(example);
    const CompiledSystem c = compiled(example);
    const std::string text = compiled_system_text(c);
    const CompiledSystem r = parse_compiled_system(text, "walk.eomc");
    EXPECT_EQ(compiled_system_text(r), text);  // a fixed point of writing and reading
    SimulationOptions options = c.options;
    options.max_events = 3;
    const HybridTrajectory a = simulate(c.system, c.initial_domain, c.q0, c.qd0, options);
    const HybridTrajectory b = simulate(r.system, r.initial_domain, r.q0, r.qd0, options);
    ASSERT_EQ(a.t.size(), b.t.size());
    ASSERT_EQ(a.events.size(), 3u);
    for (std::size_t k = 0; k < a.t.size(); ++k) {
      EXPECT_EQ(a.t[k], b.t[k]);
      EXPECT_EQ(a.q[k], b.q[k]);
      EXPECT_EQ(a.qd[k], b.qd[k]);
    }
  }
}

TEST(CompiledSystem, TheWalkingBipedsGaitFromTheCompiledFile) {
  // examples/three_link_walking.yaml: period 0.431592 s (eom gait)
  const CompiledSystem c = parse_compiled_system(compiled_system_text(compiled("three_link_walking.yaml")), "walk.eomc");
  const PeriodicGait g = find_periodic_gait(c.system, c.initial_domain, c.q0, c.qd0);
  EXPECT_NEAR(g.period, 0.431592, 5e-7);
  EXPECT_TRUE(g.stable);
}

std::string damaged(const std::function<void(nlohmann::json&)>& damage) {
  nlohmann::json j = nlohmann::json::parse(compiled_system_text(compiled("three_link_walking.yaml")));
  damage(j);
  return j.dump();
}

void expect_refused(const std::string& text, const std::string& says) {
  try {
    parse_compiled_system(text, "walk.eomc");
    ADD_FAILURE() << "accepted; expected: " << says;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(CompiledSystem, DamagedFilesAreOneLineNamingTheField) {
  const std::string good = compiled_system_text(compiled("three_link_walking.yaml"));
  expect_refused(good.substr(0, good.size() / 2), "walk.eomc:");
  expect_refused("[1, 2, 3]", "not a compiled system");
  expect_refused("{}", "not a compiled system");
  expect_refused(damaged([](auto& j) { j["version"] = 2; }), "version 2; this eom reads version 1");
  expect_refused(damaged([](auto& j) { j["system"]["model"]["link_parent"][1] = 7; }), "model.link_parent[1]");
  expect_refused(damaged([](auto& j) { j["system"]["model"]["link_mass"][0] = -1; }), "a negative mass");
  expect_refused(damaged([](auto& j) { j["system"]["model"]["link_mass"][0] = "nan"; }), "expected a finite number");
  expect_refused(damaged([](auto& j) { j["system"]["model"]["nq"] = 4; }), "model.");
  expect_refused(damaged([](auto& j) { j["system"]["model"].erase("gravity"); }), "lacks 'gravity'");
  expect_refused(damaged([](auto& j) { j["system"]["domains"][0]["contacts"] = 1024; }), "a contact the model does not have");
  expect_refused(damaged([](auto& j) { j["system"]["transitions"][0]["to"] = 5; }), "transitions[0].to");
  // a program reading a slot it has not computed: the workspace must never be overrun
  expect_refused(damaged([](auto& j) {
                   auto& code = j["system"]["domains"][0]["controller"]["virtual_constraints"]["code"];
                   code[code.size() - 1][1] = 100000;
                 }),
                 "is not computed before it");
  expect_refused(damaged([](auto& j) {
                   j["system"]["domains"][0]["controller"]["virtual_constraints"]["outputs"][0] = 1 << 30;
                 }),
                 "output 0 reads slot");
  expect_refused(damaged([](auto& j) { j["system"]["domains"][0]["controller"]["virtual_constraints"]["inputs"] = 3; }),
                 "virtual_constraints");
}

}  // namespace
}  // namespace eom
