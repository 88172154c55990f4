// Gait optimisation (issue 28): one solve of Kelly's five-link biped
// (examples/five_link_walking.yaml: 0.4 m in 0.6 s, least integral of
// |u|^2) at 25 and 100 intervals, with eom's exact Jacobian and, side by side
// in the same run, the same program with central finite differences of its
// constraints for the Jacobian (what a tool without compiled derivatives
// pays; at 25 intervals only: at 100 it takes minutes). Counters: IPOPT's
// iterations, the time per iteration, the share of the solve in eom's
// evaluations, the cost reached. And RABBIT on FROST's URDF with FROST's
// problem (examples/rabbit_walking.yaml, the acceptance problem: 10
// intervals, Bezier coefficients as variables), where ../shared has it.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "eom/files/hybrid_file.hpp"
#include "eom/optimization/solve_gait.hpp"

namespace {

using namespace eom;

void solve_file(benchmark::State& state, const std::string& file, int intervals, bool finite_differences) {
  HybridFile h;
  try {
    h = read_hybrid_yaml(file);
  } catch (const InputError& e) {
    state.SkipWithError(e.what());  // ../shared/robots absent
    for (auto _ : state) {
    }
    return;
  }
  if (intervals > 0) h.design.problem.phases[0].intervals = intervals;
  SolveOptions options = h.design.solver;
  options.finite_difference_jacobian = finite_differences;
  GaitSolution s;
  for (auto _ : state) {
    GaitProgram program(h.design.problem);
    const Eigen::VectorXd z0 = program.initial_point(h.design.guess);
    s = solve_gait(program, z0, options);
    benchmark::ClobberMemory();  // (DoNotOptimize(s.cost) wrote a pointer into the double: GCC's "+r" on it)
  }
  if (!s.converged) state.SkipWithError(("IPOPT: " + s.status).c_str());
  state.counters["iterations"] = s.iterations;
  state.counters["ms_per_iteration"] = 1e3 * s.seconds / std::max(1, s.iterations);
  state.counters["eval_share"] = s.seconds > 0 ? s.evaluation_seconds / s.seconds : 0;
  state.SetLabel(fmt::format("cost {:.8f}", s.cost));
}

void solve(benchmark::State& state, bool finite_differences) {
  solve_file(state, EOM_SOURCE_DIR "/examples/five_link_walking.yaml", static_cast<int>(state.range(0)), finite_differences);
}

void BM_KellyBiped_eom(benchmark::State& state) { solve(state, false); }
void BM_KellyBiped_finite_differences(benchmark::State& state) { solve(state, true); }
void BM_Rabbit_eom(benchmark::State& state) { solve_file(state, EOM_SOURCE_DIR "/examples/rabbit_walking.yaml", 0, false); }
void BM_Rabbit_finite_differences(benchmark::State& state) {
  solve_file(state, EOM_SOURCE_DIR "/examples/rabbit_walking.yaml", 0, true);
}

BENCHMARK(BM_KellyBiped_eom)->Arg(25)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_KellyBiped_finite_differences)->Arg(25)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Rabbit_eom)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Rabbit_finite_differences)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
