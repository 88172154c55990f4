// Finds the periodic gait of a compiled walking system (eom compile) with the
// GiNaC-free library, and prints its period and spectral radius.
#include <eom/simulation/compiled_system.hpp>
#include <eom/simulation/periodic_gait.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 2) return 1;
  try {
    const eom::CompiledSystem c = eom::read_compiled_system(argv[1]);
    const eom::PeriodicGait g = eom::find_periodic_gait(c.system, c.initial_domain, c.q0, c.qd0);
    std::printf("%.6f %.4f %s\n", g.period, g.spectral_radius, g.stable ? "stable" : "unstable");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
