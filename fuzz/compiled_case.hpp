// One input of the compiled-system fuzz target (.eomc text): read it and, if
// it is accepted, run it briefly. Shared with the test that replays the kept
// inputs (tests/io/fuzz_regressions_test.cpp). Throws only InputError.
#pragma once

#include <algorithm>
#include <string>

#include "eom/core/check.hpp"
#include "eom/simulation/compiled_system.hpp"
#include "eom/simulation/ode_integrator.hpp"
#include "eom/simulation/physical_checks.hpp"

namespace eom::fuzz {

inline void run_compiled_case(const std::string& text) {
  CompiledSystem c = parse_compiled_system(text, "fuzz.eomc");
  if (c.q0.size() == 0) return;
  // a short, bounded run: the reader's checks must make it safe, not fast
  c.options.t_final = std::min(c.options.t_final, 0.3);
  c.options.max_events = 2;
  c.options.step_budget = 5000;
  c.options.sample_budget = 1000;
  c.options.sample_dt = std::max(c.options.sample_dt, 1e-3);
  try {
    simulate(c.system, c.initial_domain, c.q0, c.qd0, c.options);
  } catch (const ArgumentError&) {     // a singular solve at this state, said so
  } catch (const IntegrationError&) {  // the integrator gave up, said so
  } catch (const PhysicsError&) {      // a check failed, said so
  }
}

}  // namespace eom::fuzz
