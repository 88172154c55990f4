// Loading time against the number of links: eom's URDF reading (the numeric
// library's load_urdf, and the full path the command line takes: reader,
// expressions, build) beside MuJoCo's URDF loader, in the same run, on serial
// chains of 10 to 2,000 links. Loading must be linear: a 2,000-link chain in
// milliseconds, as in MuJoCo and Pinocchio.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "eom/files/load_model.hpp"
#include "eom/io/load.hpp"

#if EOM_BENCH_HAS_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace {

// A chain of continuous joints with unit masses, written once per size.
std::string chain_urdf(int n) {
  const std::string path = (std::filesystem::temp_directory_path() / ("eom_load_chain_" + std::to_string(n) + ".urdf")).string();
  if (std::filesystem::exists(path)) return path;
  std::ofstream out(path);
  out << "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= n; ++i) {
    out << "<joint name=\"j" << i << "\" type=\"continuous\"><parent link=\"l" << i - 1 << "\"/><child link=\"l" << i
        << "\"/><origin xyz=\"0 0 0.1\" rpy=\"0 0 0.3\"/><axis xyz=\"0 1 0\"/></joint>\n"
        << "<link name=\"l" << i << "\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/>"
        << "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.005\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  }
  out << "</robot>\n";
  return path;
}

void EomLoadUrdf(benchmark::State& state) {
  const std::string path = chain_urdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const eom::Model model = eom::load_urdf(path);
    benchmark::DoNotOptimize(model.nlink);
  }
  state.counters["links"] = static_cast<double>(state.range(0));
}

// what `eom info` and `eom eval` do: the spec with exact constants, then the model
void EomCliPath(benchmark::State& state) {
  const std::string path = chain_urdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const eom::Model model = eom::build_model(eom::read_model_spec(path));
    benchmark::DoNotOptimize(model.nlink);
  }
  state.counters["links"] = static_cast<double>(state.range(0));
}

#if EOM_BENCH_HAS_MUJOCO
void MujocoLoadUrdf(benchmark::State& state) {
  const std::string path = chain_urdf(static_cast<int>(state.range(0)));
  char error[1000] = "";
  for (auto _ : state) {
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (m == nullptr) {
      state.SkipWithError(error);
      break;
    }
    benchmark::DoNotOptimize(m->nbody);
    mj_deleteModel(m);
  }
  state.counters["links"] = static_cast<double>(state.range(0));
}
BENCHMARK(MujocoLoadUrdf)->Arg(10)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
#endif

BENCHMARK(EomLoadUrdf)->Arg(10)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(EomCliPath)->Arg(10)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
