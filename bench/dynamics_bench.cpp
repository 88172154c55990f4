// Times eom's numeric algorithms on the seed's biped and on planar chains of
// 1..64 links (scaling: RNEA linear in n, D quadratic). Peers (DART, KDL,
// MuJoCo) join this binary with the URDF issue.
#include <benchmark/benchmark.h>

#include <random>

#include "eom/eom.hpp"
#include "eom/io/model_spec.hpp"

namespace {

// A chain of n revolute links about z, each 0.3 m long, 1 kg.
eom::Model chain(int n) {
  eom::ModelSpec spec;
  spec.file = "chain";
  for (int i = 0; i < n; ++i) {
    eom::LinkSpec link;
    link.name = "l" + std::to_string(i);
    link.parent = i == 0 ? "world" : "l" + std::to_string(i - 1);
    link.joint_type = eom::JointType::kRevolute;
    link.coordinate = "q" + std::to_string(i);
    link.axis = {0, 0, 1};
    if (i > 0) link.origin_xyz = {GiNaC::numeric(3, 10), 0, 0};
    link.has_mass = true;
    link.mass = 1;
    link.com = {GiNaC::numeric(3, 20), 0, 0};
    link.inertia = {GiNaC::numeric(1, 100), GiNaC::numeric(1, 100), GiNaC::numeric(1, 100), 0, 0, 0};
    spec.links.push_back(link);
    spec.inputs.push_back({link.coordinate, GiNaC::symbol(link.coordinate), {}});
  }
  for (auto& input : spec.inputs) {
    spec.coordinate_symbols.emplace(input.name, GiNaC::ex_to<GiNaC::symbol>(input.value));
  }
  return eom::build_model(spec);
}

struct State {
  explicit State(eom::Model m) : model(std::move(m)), data(model) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(model.nq, [&] { return u(rng); });
    qd = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
    qdd = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
  }
  eom::Model model;
  eom::Data data;
  Eigen::VectorXd q, qd, qdd, tau;
};

State& biped() {
  static State s(eom::load_model(EOM_SOURCE_DIR "/examples/three_link.yaml"));
  return s;
}

State& chain_state(int n) {
  static std::map<int, std::unique_ptr<State>> cache;
  auto& s = cache[n];
  if (!s) s = std::make_unique<State>(chain(n));
  return *s;
}

template <typename F>
void run(benchmark::State& bs, State& s, F f) {
  for (auto _ : bs) {
    f(s);
    benchmark::ClobberMemory();
  }
  bs.counters["nv"] = s.model.nv;
}

#define EOM_BENCH(NAME, CALL)                                                           \
  void NAME##_biped(benchmark::State& bs) { run(bs, biped(), [](State& s) { CALL; }); } \
  BENCHMARK(NAME##_biped);                                                              \
  void NAME##_chain(benchmark::State& bs) {                                             \
    run(bs, chain_state(static_cast<int>(bs.range(0))), [](State& s) { CALL; });        \
  }                                                                                     \
  BENCHMARK(NAME##_chain)->RangeMultiplier(2)->Range(1, 64)

EOM_BENCH(mass_matrix, benchmark::DoNotOptimize(eom::compute_mass_matrix(s.model, s.data, s.q)));
EOM_BENCH(gravity, benchmark::DoNotOptimize(eom::compute_gravity(s.model, s.data, s.q)));
EOM_BENCH(coriolis_vector,
          benchmark::DoNotOptimize(eom::compute_coriolis_vector(s.model, s.data, s.q, s.qd)));
EOM_BENCH(coriolis_matrix,
          benchmark::DoNotOptimize(eom::compute_coriolis_matrix(s.model, s.data, s.q, s.qd)));
EOM_BENCH(inverse_dynamics, benchmark::DoNotOptimize(
                                eom::compute_inverse_dynamics(s.model, s.data, s.q, s.qd, s.qdd)));
EOM_BENCH(forward_dynamics, benchmark::DoNotOptimize(eom::compute_forward_dynamics_tau(
                                s.model, s.data, s.q, s.qd, s.tau)));

}  // namespace

BENCHMARK_MAIN();
