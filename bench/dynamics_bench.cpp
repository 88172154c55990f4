// eom beside DART, MuJoCo and KDL, in one binary and one run: D, G, C qd, C,
// inverse and forward dynamics on the seed's biped, every robot of
// ../shared/robots (with the base each is built for: arms fixed, legged robots
// floating) and planar chains of 1..64 links (scaling). Before timing, every
// peer's numbers are checked against eom's. The table at the end gives eom's
// time and its ratio to the fastest peer (below 1: eom is faster).
#include <benchmark/benchmark.h>

#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/model_spec.hpp"
#include "peers/peer.hpp"

namespace eom::bench {
namespace {

// A chain of n revolute links about z, each 0.3 m long, 1 kg.
Model chain(int n) {
  ModelSpec spec;
  spec.file = "chain";
  spec.name = "chain" + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    LinkSpec link;
    link.name = "l" + std::to_string(i);
    link.parent = i == 0 ? "world" : "l" + std::to_string(i - 1);
    link.joint_type = JointType::kRevolute;
    link.coordinate = "q" + std::to_string(i);
    link.axis = {0, 0, 1};
    if (i > 0) link.origin_xyz = {GiNaC::numeric(3, 10), 0, 0};
    link.has_mass = true;
    link.mass = 1;
    link.com = {GiNaC::numeric(3, 20), 0, 0};
    link.inertia = {GiNaC::numeric(1, 100), GiNaC::numeric(1, 100), GiNaC::numeric(1, 100), 0, 0, 0};
    spec.links.push_back(link);
  }
  return build_model(spec);
}

struct Case {
  std::string name;
  Model model;
  State state;
  std::vector<std::unique_ptr<Peer>> peers;  // eom first
};

State random_state(const Model& model) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  s.q = Eigen::VectorXd::NullaryExpr(model.nq, [&] { return u(rng); });
  normalize_configuration(model, s.q);
  s.v = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
  s.a = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
  s.tau = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return u(rng); });
  return s;
}

std::unique_ptr<Case> make_case(const std::string& name, Model model) {
  auto c = std::make_unique<Case>();
  c->name = name;
  c->model = std::move(model);
  c->state = random_state(c->model);
  c->peers.push_back(make_eom_peer(c->model, c->state));
  using Factory = std::unique_ptr<Peer> (*)(const Model&, const State&);
  if (auto p = make_codegen_peer(name, c->model, c->state)) c->peers.push_back(std::move(p));
  for (Factory make : {Factory(make_dart_peer), Factory(make_mujoco_peer), Factory(make_kdl_peer)}) {
    try {
      if (auto p = make(c->model, c->state)) c->peers.push_back(std::move(p));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: a peer could not load the model: %s\n", name.c_str(), e.what());
    }
  }
  // the same numbers first, then the race
  Peer& reference = *c->peers.front();
  for (Quantity k : kQuantities) {
    reference.run(k);
    const Eigen::MatrixXd expected = reference.result(k);
    for (std::size_t p = 1; p < c->peers.size(); ++p) {
      Peer& peer = *c->peers[p];
      if (!peer.has(k)) continue;
      peer.run(k);
      const double error = (peer.result(k) - expected).cwiseAbs().maxCoeff() / (1 + expected.cwiseAbs().maxCoeff());
      // forward dynamics carries D's condition number (tiny finger masses)
      if (error > (k == Quantity::kForwardDynamics ? 1e-6 : 1e-8)) {
        std::fprintf(stderr, "%s %s: %s differs from eom by %.2g (relative)%s%s\n", name.c_str(), quantity_name(k),
                     peer.name().c_str(), error, peer.inexact_reason().empty() ? " -- CHECK THIS" : ": ",
                     peer.inexact_reason().c_str());
      }
    }
  }
  return c;
}

std::string robots_dir() {
  const char* env = std::getenv("EOM_ROBOTS_DIR");
  return env ? env : EOM_ROBOTS_DIR;
}

// collects each benchmark's fastest repetition ("min") while printing as usual
constexpr int kRepetitions = 3;

class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "min") {
        ns[run.run_name.function_name] = run.GetAdjustedRealTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ns;
};

double fastest(const std::vector<double>& times) { return *std::min_element(times.begin(), times.end()); }

}  // namespace
}  // namespace eom::bench

int main(int argc, char** argv) {
  using namespace eom::bench;
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(make_case("biped", eom::load_model(EOM_SOURCE_DIR "/examples/three_link.yaml")));
  const std::vector<std::pair<std::string, bool>> robots = {
      {"double_pendulum", false}, {"ur5", false},     {"z1", false},  {"panda", false},
      {"solo12", true},           {"anymal_b", true}, {"hyq", true},  {"icub", true}};
  for (const auto& [robot, floating] : robots) {
    const std::string path = robots_dir() + "/" + robot + ".urdf";
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "SKIPPED %s: %s not found (set EOM_ROBOTS_DIR)\n", robot.c_str(), path.c_str());
      continue;
    }
    eom::ModelSpec spec = eom::read_model_spec(path);
    if (floating) eom::add_floating_base(spec);
    cases.push_back(make_case(robot + (floating ? "_floating" : ""), eom::build_model(spec)));
  }
  for (int n : {1, 2, 4, 8, 16, 32, 64}) cases.push_back(make_case("chain" + std::to_string(n), chain(n)));

  for (const auto& c : cases) {
    for (Quantity k : kQuantities) {
      for (const auto& p : c->peers) {
        if (!p->has(k)) continue;
        Peer* peer = p.get();
        benchmark::RegisterBenchmark((c->name + "/" + quantity_name(k) + "/" + peer->name()).c_str(),
                                     [peer, k](benchmark::State& st) {
                                       for (auto _ : st) {
                                         peer->run(k);
                                         benchmark::ClobberMemory();
                                       }
                                     })
            ->MinTime(0.05)
            ->Repetitions(kRepetitions)
            ->ComputeStatistics("min", fastest)
            ->ReportAggregatesOnly(true);
      }
    }
  }
  // A shared VM's speed drifts by 25% within a run: each benchmark runs three
  // times, its repetitions interleaved at random with every other's, and the
  // table takes each one's fastest, so that a slow spell hits eom and its
  // peers alike (flags given on the command line come later and win)
  std::vector<char*> args(argv, argv + argc);
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, interleave);
  int nargs = static_cast<int>(args.size());
  benchmark::Initialize(&nargs, args.data());
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  // eom's time, each peer's, and the ratio to the fastest peer
  std::printf("\nratio: eom's time over the fastest peer's (DART, MuJoCo, KDL); codegen x: how many times faster\n"
              "the header from `eom codegen` is than eom's recursive algorithms\n\n");
  std::printf("%-18s %3s %-4s %10s %10s %10s %10s %7s %10s %9s\n", "model", "nv", "", "eom us", "DART us",
              "MuJoCo us", "KDL us", "ratio", "codegen us", "codegen x");
  for (const auto& c : cases) {
    for (Quantity k : kQuantities) {
      const std::string base = c->name + "/" + quantity_name(k) + "/";
      const auto time = [&](const char* peer) {
        const auto it = reporter.ns.find(base + peer);
        return it == reporter.ns.end() ? -1.0 : it->second / 1000;
      };
      const double eom_us = time("eom");
      if (eom_us < 0) continue;
      double best = -1;
      std::string cells;
      for (const char* peer : {"DART", "MuJoCo", "KDL"}) {
        const double t = time(peer);
        char cell[32];
        std::snprintf(cell, sizeof cell, t < 0 ? " %10s" : " %10.3f", t < 0 ? "-" : nullptr, t);
        if (t >= 0) std::snprintf(cell, sizeof cell, " %10.3f", t);
        cells += cell;
        if (t >= 0 && (best < 0 || t < best)) best = t;
      }
      char ratio[16] = "-", generated[16] = "-", speedup[16] = "-";
      if (best > 0) std::snprintf(ratio, sizeof ratio, "%.2f", eom_us / best);
      const double gen_us = time("codegen");
      if (gen_us > 0) {
        std::snprintf(generated, sizeof generated, "%.3f", gen_us);
        std::snprintf(speedup, sizeof speedup, "%.1f", eom_us / gen_us);
      }
      std::printf("%-18s %3d %-4s %10.3f%s %7s %10s %9s\n", c->name.c_str(), c->model.nv, quantity_name(k), eom_us,
                  cells.c_str(), ratio, generated, speedup);
    }
  }
  return 0;
}
