// What each change of issue 14 bought, in one run: the mass matrix D and the
// Coriolis matrix C as eom computed them before (bench/baseline/, frozen),
// after each step, and as the library computes them now. Every variant's
// numbers are checked against the library's before timing.
//   D: before      Rodrigues' matrix per revolute joint, general R I R^T,
//                  spatial products as Eigen expressions over 3-blocks
//      kinematics  +-x/y/z axes turn two columns; R I R^T by symmetry
//      products    and the products written out, motion axes read in place
//      sincos      and every joint's sin and cos in one SLEEF pass before the
//                  kinematics' loop, the world inertia rotated and shifted in one
//      now         and the root joints held at zero, each root's subtree in the
//                  root link's own frame (no root motion or placement)
//   C: before      the same kinematics and products, B(I, v) as a 6x6 matrix
//                  (two 6x6 products a link)
//      compact     B as 12 numbers (spatial/coriolis_factor.hpp)
//      now         and the new kinematics and products
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <random>

#include "baseline/before_issue14.hpp"
#include "baseline/per_joint_sincos.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"  // the CRBA pass alone
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/model_spec.hpp"

namespace {

using namespace eom;

struct Case {
  std::string name;
  Model model;
  std::unique_ptr<Data> data;
  Eigen::VectorXd q, qd;
  std::vector<bench::baseline::Factor6> B6;
  std::vector<CoriolisFactor<double>> B;
};

std::unique_ptr<Case> make_case(const std::string& name, Model model) {
  auto c = std::make_unique<Case>();
  c->name = name;
  c->model = lump_fixed_links(model);  // as eom_bench_dynamics times it
  c->data = std::make_unique<Data>(c->model);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  c->q = Eigen::VectorXd::NullaryExpr(c->model.nq, [&] { return u(rng); });
  normalize_configuration(c->model, c->q);
  c->qd = Eigen::VectorXd::NullaryExpr(c->model.nv, [&] { return u(rng); });
  c->B6.resize(c->model.nlink);
  c->B.resize(c->model.nlink);
  return c;
}

struct Variant {
  const char* quantity;
  const char* step;
  std::function<void(Case&)> run;
};

const std::vector<Variant>& variants() {
  namespace base = bench::baseline;
  static const std::vector<Variant> all = {
      {"D", "before",
       [](Case& c) {
         base::forward_kinematics(c.model, *c.data, c.q);
         base::composite_rigid_body(c.model, *c.data);
       }},
      {"D", "kinematics",
       [](Case& c) {
         base::forward_kinematics_per_joint_sincos(c.model, *c.data, c.q);
         base::composite_rigid_body(c.model, *c.data);
       }},
      {"D", "products",
       [](Case& c) {
         base::forward_kinematics_per_joint_sincos(c.model, *c.data, c.q);
         detail::composite_rigid_body(c.model, *c.data);
       }},
      {"D", "sincos",
       [](Case& c) {
         detail::forward_kinematics<double, false>(c.model, *c.data, c.q);
         detail::composite_rigid_body(c.model, *c.data);
       }},
      {"D", "now", [](Case& c) { compute_mass_matrix(c.model, *c.data, c.q); }},
      {"C", "before",
       [](Case& c) {
         base::forward_kinematics(c.model, *c.data, c.q);
         base::velocities(c.model, *c.data, c.qd);
         base::coriolis_matrix(c.model, *c.data, c.B6, base::factor6);
       }},
      {"C", "compact",
       [](Case& c) {
         base::forward_kinematics(c.model, *c.data, c.q);
         base::velocities(c.model, *c.data, c.qd);
         base::coriolis_matrix(c.model, *c.data, c.B, CoriolisFactor<double>::of);
       }},
      {"C", "now", [](Case& c) { compute_coriolis_matrix(c.model, *c.data, c.q, c.qd); }},
  };
  return all;
}

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.iterations > 0) ns[r.run_name.function_name] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

std::string robots_dir() {
  const char* env = std::getenv("EOM_ROBOTS_DIR");
  return env ? env : EOM_ROBOTS_DIR;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(make_case("biped", load_model(EOM_SOURCE_DIR "/examples/three_link.yaml")));
  const std::vector<std::pair<std::string, bool>> robots = {
      {"double_pendulum", false}, {"ur5", false},     {"z1", false},  {"panda", false},
      {"solo12", true},           {"anymal_b", true}, {"hyq", true},  {"icub", true}};
  for (const auto& [robot, floating] : robots) {
    const std::string path = robots_dir() + "/" + robot + ".urdf";
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "SKIPPED %s: %s not found (set EOM_ROBOTS_DIR)\n", robot.c_str(), path.c_str());
      continue;
    }
    ModelSpec spec = read_model_spec(path);
    if (floating) add_floating_base(spec);
    cases.push_back(make_case(robot + (floating ? "_floating" : ""), build_model(spec)));
  }

  for (const auto& c : cases) {
    // the same numbers first
    const Eigen::MatrixXd D = compute_mass_matrix(c->model, *c->data, c->q);
    const Eigen::MatrixXd C = compute_coriolis_matrix(c->model, *c->data, c->q, c->qd);
    for (const Variant& v : variants()) {
      v.run(*c);
      const Eigen::MatrixXd& got = v.quantity[0] == 'D' ? c->data->D : c->data->C;
      const Eigen::MatrixXd& expected = v.quantity[0] == 'D' ? D : C;
      const double error = (got - expected).cwiseAbs().maxCoeff() / (1 + expected.cwiseAbs().maxCoeff());
      if (error > 1e-12) {
        std::fprintf(stderr, "%s %s %s differs from the library by %.2g -- CHECK THIS\n", c->name.c_str(), v.quantity,
                     v.step, error);
      }
      Case* cp = c.get();
      const Variant* vp = &v;
      benchmark::RegisterBenchmark((c->name + "/" + v.quantity + "/" + v.step).c_str(),
                                   [cp, vp](benchmark::State& st) {
                                     for (auto _ : st) {
                                       vp->run(*cp);
                                       benchmark::ClobberMemory();
                                     }
                                   })
          ->MinTime(0.05);
    }
  }
  benchmark::Initialize(&argc, argv);
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\nbefore: eom before issue 14 (bench/baseline/); each later step's time and its ratio to before\n\n");
  std::printf("%-18s %3s %-2s %10s", "model", "nv", "", "before us");
  for (int k = 0; k < 4; ++k) std::printf("   %-11s %8s %6s", "step", "us", "ratio");
  std::printf("\n");
  for (const auto& c : cases) {
    for (const char* quantity : {"D", "C"}) {
      const auto time = [&](const char* step) {
        const auto it = reporter.ns.find(c->name + "/" + quantity + "/" + step);
        return it == reporter.ns.end() ? -1.0 : it->second / 1000;
      };
      const double before = time("before");
      if (before <= 0) continue;
      std::string cells;
      for (const Variant& v : variants()) {
        if (std::string(v.quantity) != quantity || std::string(v.step) == "before" || time(v.step) <= 0) continue;
        char cell[64];
        std::snprintf(cell, sizeof cell, "   %-11s %8.3f %6.2f", v.step, time(v.step), time(v.step) / before);
        cells += cell;
      }
      std::printf("%-18s %3d %-2s %10.3f%s\n", c->name.c_str(), c->model.nv, quantity, before, cells.c_str());
    }
  }
  return 0;
}
