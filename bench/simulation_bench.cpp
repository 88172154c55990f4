// Hybrid simulation of the seed's walking biped (examples/three_link_walking.yaml:
// HZD controller, CVODE with event location, rtol 1e-8): one step from the
// gait's fixed point, and the fixed point found by Newton from the file's
// start; beside it, in the same run, the same step in SciPy's solve_ivp
// (bench/scipy_walker.py: the pinned biped from `eom derive --format python`,
// the same controller in NumPy). Targets: a step < 1 ms, the fixed point
// < 50 ms, eom >= 100x faster than SciPy (docs/performance.md).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace {

struct Walker {
  eom::HybridFile file;
  eom::PeriodicGait gait;
};

const Walker& walker() {
  static const Walker w = [] {
    Walker x;
    x.file = eom::read_hybrid_yaml(EOM_SOURCE_DIR "/examples/three_link_walking.yaml");
    x.gait = eom::find_periodic_gait(x.file.system, x.file.initial_domain, x.file.q0, x.file.qd0);
    return x;
  }();
  return w;
}

// SciPy's time for the same step, once per run; negative when SciPy is absent.
double scipy_seconds(double* strike_time, int* rhs_calls) {
  static double seconds = -2, strike = 0;
  static int calls = 0;
  if (seconds == -2) {
    seconds = -1;
    const Walker& w = walker();
    const eom::Controller& c = w.file.system.domains[0].controller;
    const Eigen::VectorXd &q = w.gait.q, &qd = w.gait.qd;
    nlohmann::json s;
    std::vector<std::vector<double>> alpha;
    for (Eigen::Index i = 0; i < c.bezier_alpha.rows(); ++i) {
      alpha.emplace_back();
      for (Eigen::Index k = 0; k < c.bezier_alpha.cols(); ++k) alpha.back().push_back(c.bezier_alpha(i, k));
    }
    s["alpha"] = alpha;
    s["theta_plus"] = c.theta_plus;
    s["theta_minus"] = c.theta_minus;
    s["kp"] = c.hzd_kp;
    s["kd"] = c.hzd_kd;
    s["epsilon"] = c.epsilon;
    s["torque_limit"] = c.torque_limit.size() > 0 ? c.torque_limit[0] : 1e300;
    // (x, y, q1, q2, q3) to the pinned biped's (th1 = q1 + q3, q1, q2)
    s["x0"] = {q[2] + q[4], q[2], q[3], qd[2] + qd[4], qd[2], qd[3]};
    s["rtol"] = w.file.options.integrator.rtol;
    s["atol"] = w.file.options.integrator.atol;
    const std::string out = "/tmp/eom_scipy_walker.txt";
    const std::string cmd = "timeout 120 /usr/bin/python3 " EOM_SOURCE_DIR "/bench/scipy_walker.py " EOM_BINARY " '" + s.dump() + "' > " +
                            out + " 2>/dev/null";
    if (std::system(cmd.c_str()) == 0) {
      std::ifstream in(out);
      in >> seconds >> strike >> calls;
    }
  }
  *strike_time = strike;
  *rhs_calls = calls;
  return seconds;
}

// range(0) = 1: the physical checks on, as users run it (their margins are
// root functions: a constrained dynamics per root evaluation); 0: off
void walker_one_step(benchmark::State& state) {
  const Walker& w = walker();
  eom::HybridSystem system = w.file.system;
  if (state.range(0) == 0) system.checks.set_all(eom::CheckPolicy::kOff);
  eom::SimulationOptions options = w.file.options;
  options.max_events = 1;
  options.t_final = 10;
  options.sample_dt = options.t_final;  // no samples between impacts: the step only
  double t = 0, total = 0;
  long calls = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const eom::HybridTrajectory traj = eom::simulate(system, w.file.initial_domain, w.gait.q, w.gait.qd, options);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t = traj.t_final;
    calls = traj.rhs_evaluations;
    benchmark::DoNotOptimize(traj.events.data());
  }
  state.counters["step_s"] = t;  // simulated time of the step
  state.counters["rhs_calls"] = static_cast<double>(calls);
  double strike = 0;
  int scipy_calls = 0;
  const double scipy = scipy_seconds(&strike, &scipy_calls);
  if (scipy > 0) {
    state.counters["scipy_ms"] = scipy * 1e3;
    state.counters["scipy_strike_s"] = strike;  // equals step_s: the same step
    state.counters["scipy_rhs_calls"] = scipy_calls;
    state.counters["scipy_over_eom"] = scipy / (total / static_cast<double>(state.iterations()));
  } else {
    state.SetLabel("SciPy: absent or failed");
  }
}
BENCHMARK(walker_one_step)->ArgName("checks")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void walker_fixed_point(benchmark::State& state) {
  const Walker& w = walker();
  int iterations = 0;
  for (auto _ : state) {
    const eom::PeriodicGait g = eom::find_periodic_gait(w.file.system, w.file.initial_domain, w.file.q0, w.file.qd0);
    iterations = g.iterations;
    benchmark::DoNotOptimize(g.z.data());
  }
  state.counters["newton_iterations"] = iterations;
}
BENCHMARK(walker_fixed_point)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
