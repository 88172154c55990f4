// The loop closes for every optimisation example (issue 28, item 4): the
// optimum's HZD controller, written as a hybrid file, has a periodic gait
// that eom gait finds near the optimiser's (how near: the route's error,
// docs/optimization.md), stable, and eom simulate walks it 20 steps with the
// physical checks on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "eom/files/gait_controller_file.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace eom::examples_walk_test {
namespace {

#ifdef EOM_SANITIZED_BUILD
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

struct Example {
  std::string file;
  int intervals;            // fewer than the file's where the file's take long (0: the file's)
  double period_tolerance;  // relative, between the optimiser's period and the controller's
};

void PrintTo(const Example& e, std::ostream* os) { *os << e.file; }

class OptimisedExample : public ::testing::TestWithParam<Example> {};

TEST_P(OptimisedExample, ItsControllerWalksTwentySteps) {
  const Example& e = GetParam();
  const std::string path = std::string(EOM_SOURCE_DIR) + "/examples/" + e.file;
  HybridFile source;
  try {
    source = read_hybrid_yaml(path);
  } catch (const InputError& error) {
    if (!std::filesystem::exists(std::string(EOM_ROBOTS_DIR))) GTEST_SKIP() << "../shared/robots is absent: " << error.what();
    throw;
  }
  if (e.intervals > 0) source.design.problem.phases[0].intervals = e.intervals;
  GaitProgram program(source.design.problem);
  const GaitSolution s = solve_gait(program, program.initial_point(source.design.guess), source.design.solver);
  ASSERT_TRUE(s.converged) << s.status << "; worst: " << (s.worst_row >= 0 ? program.describe(s.worst_row) : "");
  const std::string dir = ::testing::TempDir() + "eom_examples_walk";
  std::filesystem::create_directories(dir);
  const std::string written = dir + "/" + e.file;
  std::ofstream(written) << hzd_hybrid_yaml(source, program, s, written);
  const HybridFile h = read_hybrid_yaml(written);
  const PeriodicGait g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0);
  double period = 0;
  for (const PhaseTrajectory& t : s.phases) period += t.duration;
  EXPECT_NEAR(g.period, period, period * e.period_tolerance) << e.file;
  EXPECT_LT(g.spectral_radius, 1) << e.file;
  EXPECT_TRUE(g.stable) << e.file;
  // 20 steps from the gait's fixed point, every physical check on (a violation throws)
  SimulationOptions o = h.options;
  o.max_events = 20;
  o.t_final = 25 * g.period;
  const HybridTrajectory run = simulate(h.system, h.initial_domain, g.q, g.qd, o);
  EXPECT_EQ(run.events.size(), 20u) << e.file << ": " << run.end_message;
  EXPECT_NEAR(run.events.back().t, 20 * g.period, 1e-5 * 20 * g.period) << e.file;  // on the orbit all the way (CVODE's rtol 1e-8)
  std::cout << e.file << ": optimum " << period << " s, the controller's gait " << g.period << " s (" << (g.period / period - 1)
            << "), spectral radius " << g.spectral_radius << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Examples, OptimisedExample,
    ::testing::Values(
        // a Bezier fit of the free optimum (as: fit), impact invariant. Not here:
        // five_link_walking_knees.yaml, whose written controller's map has a
        // floor of 1e-9 that Newton does not pass (at 1e-8 an orbit of 0.535 s,
        // not 0.7, that slips): an open defect (docs/optimization.md)
        Example{"five_link_walking.yaml", kSanitized ? 10 : 25, 2e-2},
        // the coefficients as variables (as: variables): the mesh's h^2
        Example{"three_link_optimal.yaml", kSanitized ? 16 : 0, kSanitized ? 5e-3 : 1e-3}, Example{"rabbit_walking.yaml", 0, 5e-3}),
    [](const ::testing::TestParamInfo<Example>& info) {
      std::string name = info.param.file.substr(0, info.param.file.find('.'));
      return name;
    });

}  // namespace
}  // namespace eom::examples_walk_test
