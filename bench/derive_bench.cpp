// Times the full symbolic derivation (D, C, G, B, simplified) of the seed's
// biped and of planar n-link chains, n = 2..12, parameters kept as symbols,
// beside SymPy doing the same (ratio_to_sympy = eom's time / SymPy's).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <map>

#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/output.hpp"
#include "eom/symbolic/recursive_form.hpp"

namespace {

// A planar chain of n revolute links about z, all with symbolic m, l, I, g.
eom::ModelSpec chain_spec(int n) {
  eom::ModelSpec spec;
  spec.file = "chain";
  spec.name = "chain";
  const GiNaC::symbol m("m"), l("l"), I("I"), g("g");
  spec.parameters = {{"m", m, 1, {}}, {"l", l, GiNaC::numeric(3, 10), {}}, {"I", I, GiNaC::numeric(1, 100), {}},
                     {"g", g, GiNaC::numeric(981, 100), {}}};
  spec.gravity = {0, -g, 0};
  for (int i = 0; i < n; ++i) {
    eom::LinkSpec link;
    link.name = "l" + std::to_string(i);
    link.parent = i == 0 ? "world" : "l" + std::to_string(i - 1);
    link.joint_type = eom::JointType::kRevolute;
    link.coordinate = "q" + std::to_string(i + 1);
    link.axis = {0, 0, 1};
    if (i > 0) link.origin_xyz = {l, 0, 0};
    link.has_mass = true;
    link.mass = m;
    link.com = {l / 2, 0, 0};
    link.inertia = {I, I, I, 0, 0, 0};
    spec.links.push_back(link);
    spec.coordinate_symbols.emplace(link.coordinate, GiNaC::symbol(link.coordinate));
    spec.inputs.push_back({link.coordinate, spec.coordinate_symbols.at(link.coordinate), {}});
  }
  return spec;
}

// The peer: SymPy doing the same derivation (bench/sympy_peer.py), timed once
// per model in this run. Returns seconds, or a negative number if SymPy is
// missing or took longer than the cap.
double sympy_seconds(const std::string& args) {
  static std::map<std::string, double> cache;
  if (const auto it = cache.find(args); it != cache.end()) return it->second;
  const std::string out = "/tmp/eom_sympy_peer.txt";
  const std::string cmd = "timeout 120 /usr/bin/python3 " EOM_SOURCE_DIR "/bench/sympy_peer.py " + args + " > " + out + " 2>/dev/null";
  double seconds = -1;
  if (std::system(cmd.c_str()) == 0) {
    std::ifstream in(out);
    in >> seconds;
  }
  return cache[args] = seconds;
}

void derive(benchmark::State& state, const eom::ModelSpec& spec, const eom::KeepSymbolic& keep,
            const std::string& peer = "") {
  double total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const eom::SymbolicModel model = eom::build_symbolic_model(spec, keep);
    benchmark::DoNotOptimize(eom::derive_equations(model, {"D", "C", "G", "B"}));
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (peer.empty()) return;
  const double sympy = sympy_seconds(peer);
  const double eom_seconds = total / static_cast<double>(state.iterations());
  if (sympy > 0) {
    state.counters["sympy_s"] = sympy;
    state.counters["ratio_to_sympy"] = eom_seconds / sympy;
  } else {
    state.SetLabel("SymPy: absent or over 120 s");
  }
}

void derive_biped(benchmark::State& state) {
  static const eom::ModelSpec spec = eom::read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  derive(state, spec, {}, "biped");
}
BENCHMARK(derive_biped)->Unit(benchmark::kMillisecond);

void derive_biped_symbolic_parameters(benchmark::State& state) {
  static const eom::ModelSpec spec = eom::read_model_spec(EOM_SOURCE_DIR "/examples/three_link.yaml");
  derive(state, spec, {true, {}});
}
BENCHMARK(derive_biped_symbolic_parameters)->Unit(benchmark::kMillisecond);

void derive_chain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const eom::ModelSpec spec = chain_spec(n);
  derive(state, spec, {true, {}}, n <= 4 ? "chain " + std::to_string(n) : "");
  state.counters["n"] = static_cast<double>(state.range(0));
}
BENCHMARK(derive_chain)->DenseRange(2, 12)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);

// Real robots (../shared/robots): the expanded D and G where they stay
// readable, the recursive form of D, C qd, G, the closed-form Jacobian of a
// link; counters give the printout's size and the recursive form's operations.
std::string robot(const std::string& file) { return EOM_ROBOTS_DIR "/" + file; }

const eom::SymbolicModel* robot_model(benchmark::State& state, const std::string& file) {
  static std::map<std::string, eom::SymbolicModel> cache;
  if (const auto it = cache.find(file); it != cache.end()) return &it->second;
  if (!std::ifstream(robot(file))) {
    state.SkipWithError(("the shared robots are absent: " + robot(file)).c_str());
    return nullptr;
  }
  std::vector<std::string> notes;
  return &cache.emplace(file, eom::build_symbolic_model(eom::read_model_spec(robot(file), nullptr, {true, &notes}), {}))
              .first->second;
}

void robot_expanded(benchmark::State& state, const std::string& file) {
  const eom::SymbolicModel* sm = robot_model(state, file);
  if (sm == nullptr) return;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const eom::Equations eq = eom::derive_equations(*sm, {"D", "G"});
    state.PauseTiming();
    const eom::AngleScope scope(*sm->angles);
    bytes = eom::write_text(eq, file).size();
    state.ResumeTiming();
  }
  state.counters["output_kB"] = static_cast<double>(bytes) / 1000;
}
BENCHMARK_CAPTURE(robot_expanded, ur5_D_G, std::string("ur5.urdf"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_expanded, z1_D_G, std::string("z1.urdf"))->Unit(benchmark::kMillisecond)->Iterations(1);

void robot_recursive(benchmark::State& state, const std::string& file) {
  const eom::SymbolicModel* sm = robot_model(state, file);
  if (sm == nullptr) return;
  std::size_t bytes = 0;
  eom::OperationCount ops;
  for (auto _ : state) {
    const eom::Equations eq = eom::derive_recursive(*sm, {"D", "Cqd", "G"});
    state.PauseTiming();
    bytes = eom::write_cpp(eq, file).size();
    ops = eq.operations;
    state.ResumeTiming();
  }
  state.counters["output_kB"] = static_cast<double>(bytes) / 1000;
  state.counters["multiplications"] = static_cast<double>(ops.multiplications);
  state.counters["additions"] = static_cast<double>(ops.additions);
}
BENCHMARK_CAPTURE(robot_recursive, ur5, std::string("ur5.urdf"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_recursive, z1, std::string("z1.urdf"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_recursive, panda, std::string("panda.urdf"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_recursive, icub, std::string("icub.urdf"))->Unit(benchmark::kMillisecond);

void robot_jacobian(benchmark::State& state, const std::string& file, const std::string& link) {
  const eom::SymbolicModel* sm = robot_model(state, file);
  if (sm == nullptr) return;
  const auto at = std::find(sm->model.link_name.begin(), sm->model.link_name.end(), link);
  const int i = static_cast<int>(at - sm->model.link_name.begin());
  for (auto _ : state) benchmark::DoNotOptimize(eom::derive_jacobian(*sm, i, true));
}
BENCHMARK_CAPTURE(robot_jacobian, panda_link3, std::string("panda.urdf"), std::string("panda_link3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_jacobian, panda_link5, std::string("panda.urdf"), std::string("panda_link5"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(robot_jacobian, panda_link6, std::string("panda.urdf"), std::string("panda_link6"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
