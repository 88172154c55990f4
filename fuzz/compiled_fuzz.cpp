// Fuzzes the compiled-system reader (.eomc): whatever it accepts must run.
#include <algorithm>

#include "eom/simulation/compiled_system.hpp"
#include "eom/simulation/ode_integrator.hpp"
#include "eom/simulation/physical_checks.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    eom::CompiledSystem c = eom::parse_compiled_system(text, "fuzz.eomc");
    if (c.q0.size() == 0) return 0;
    // a short, bounded run: the reader's checks must make it safe, not fast
    c.options.t_final = std::min(c.options.t_final, 0.3);
    c.options.max_events = 2;
    c.options.step_budget = 5000;
    c.options.sample_budget = 1000;
    c.options.sample_dt = std::max(c.options.sample_dt, 1e-3);
    try {
      eom::simulate(c.system, c.initial_domain, c.q0, c.qd0, c.options);
    } catch (const eom::ArgumentError&) {      // a singular solve at this state, said so
    } catch (const eom::IntegrationError&) {   // the integrator gave up, said so
    } catch (const eom::PhysicsError&) {       // a check failed, said so
    }
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}
