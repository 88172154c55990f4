// Constrained dynamics and impacts beside eom's unconstrained forward
// dynamics (the articulated-body algorithm), in the same run: the seed's
// biped (examples/three_link.yaml) with one foot held / striking, and the
// floating solo12 (../shared/robots) on four feet. The ratios to
// FD_unconstrained are what docs/performance.md reports (targets: biped
// constrained FD and impact <= 2x, solo12 four feet <= 3x).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"

namespace {

struct Case {
  eom::Model model;
  eom::ContactSet held;
  Eigen::VectorXd q, qd, u;
};

Case biped() {
  Case c;
  c.model = eom::load_model(std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml");
  c.held = c.model.contacts({"foot1"});
  c.q.resize(5);
  c.q << 0.2955, 0.9553, 3.3416, 2.7416, 0.1;
  c.qd.resize(5);
  c.qd << 0.7643, -0.2364, 0.7, -0.4, 0.1;
  c.u = Eigen::Vector2d(3, -2);
  return c;
}

Case solo12() {
  Case c;
  eom::LoadOptions options;
  options.floating_base = true;
  c.model = eom::load_urdf(std::string(EOM_ROBOTS_DIR) + "/solo12.urdf", options);
  for (const char* foot : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}) {
    eom::add_contact(c.model, foot, foot, Eigen::Vector3d::Zero(), eom::ContactType::kPoint);
  }
  c.held = c.model.contacts({"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  c.q = Eigen::VectorXd::Zero(c.model.nq);
  for (int k = 7; k < c.model.nq; ++k) c.q[k] = d(rng);
  c.q[6] = 1;
  c.qd = Eigen::VectorXd::NullaryExpr(c.model.nv, [&] { return d(rng); });
  c.u = Eigen::VectorXd::Zero(c.model.nu);
  return c;
}

const Case& get(int which) {
  static const Case b = biped();
  static const Case s = std::filesystem::exists(std::string(EOM_ROBOTS_DIR) + "/solo12.urdf") ? solo12() : biped();
  return which == 0 ? b : s;
}

void FD_unconstrained(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(c.model.nv, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(eom::compute_forward_dynamics_tau(c.model, data, c.q, c.qd, tau).data());
}

void FD_constrained(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(c.model.nv, 0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(eom::compute_constrained_dynamics_tau(c.model, data, c.q, c.qd, tau, c.held).data());
  }
  state.counters["rows"] = c.held.size() * (c.model.contact_type[0] == eom::ContactType::kPoint ? 3 : 2);
}

void Impact(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  for (auto _ : state) benchmark::DoNotOptimize(eom::compute_impact(c.model, data, c.q, c.qd, c.held).data());
}

void ContactKinematics(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  for (auto _ : state) {
    eom::compute_contact_kinematics(c.model, data, c.q, c.qd);
    benchmark::DoNotOptimize(data.contact_J.data());
  }
}

// 0: the biped (one foot), 1: solo12 (four feet)
BENCHMARK(FD_unconstrained)->Arg(0)->Arg(1);
BENCHMARK(FD_constrained)->Arg(0)->Arg(1);
BENCHMARK(Impact)->Arg(0)->Arg(1);
BENCHMARK(ContactKinematics)->Arg(0)->Arg(1);

}  // namespace


namespace {
void Pieces_CRBA(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  for (auto _ : state) benchmark::DoNotOptimize(eom::compute_mass_matrix(c.model, data, c.q).data());
}
void Pieces_RNEA(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(c.model.nv);
  for (auto _ : state) benchmark::DoNotOptimize(eom::compute_inverse_dynamics(c.model, data, c.q, c.qd, a).data());
}
void Pieces_Factor(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  eom::compute_mass_matrix(c.model, data, c.q);
  for (auto _ : state) { eom::factor_mass_matrix(c.model, data); benchmark::DoNotOptimize(data.D_factor.data()); }
}
void Pieces_Velocities(benchmark::State& state) {
  const Case& c = get(static_cast<int>(state.range(0)));
  eom::Data data(c.model);
  for (auto _ : state) { eom::compute_velocities(c.model, data, c.q, c.qd); benchmark::DoNotOptimize(data.link_v_W.data()); }
}
BENCHMARK(Pieces_CRBA)->Arg(1);
BENCHMARK(Pieces_RNEA)->Arg(1);
BENCHMARK(Pieces_Factor)->Arg(1);
BENCHMARK(Pieces_Velocities)->Arg(1);
}
BENCHMARK_MAIN();
