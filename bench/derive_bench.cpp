// Times the full symbolic derivation (D, C, G, B, simplified) of the seed's
// biped and of planar n-link chains, n = 2..12, parameters kept as symbols,
// beside SymPy doing the same (ratio_to_sympy = eom's time / SymPy's).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>

#include "eom/io/build_model.hpp"
#include "eom/symbolic/derive.hpp"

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

}  // namespace

BENCHMARK_MAIN();
