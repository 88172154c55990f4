// The loop of gait design closes (issue 28, item 4): a written controller's
// periodic gait walks `steps` steps from its fixed point with every physical
// check on, on the orbit all the way.
#pragma once

#include <gtest/gtest.h>

#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace eom::test {

inline void expect_walks(const HybridFile& written, const PeriodicGait& g, int steps = 20) {
  SimulationOptions o = written.options;
  o.max_events = steps;
  o.t_final = (steps + 5) * g.period;
  const HybridTrajectory run = simulate(written.system, written.initial_domain, g.q, g.qd, o);  // a check that fails throws
  EXPECT_EQ(run.events.size(), static_cast<std::size_t>(steps)) << written.file << ": " << run.end_message;
  if (!run.events.empty()) EXPECT_NEAR(run.events.back().t, steps * g.period, 1e-5 * steps * g.period) << written.file;  // CVODE's rtol 1e-8
}

}  // namespace eom::test
