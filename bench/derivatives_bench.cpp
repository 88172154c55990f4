// The analytic partials of inverse and forward dynamics beside the dynamics
// themselves and beside central finite differences by the same dynamics, in
// one run. The table at the end: derivatives over ID (target <= 3) and over
// FD (target <= 5), and finite differences over the analytic derivatives
// (target >= 10).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "peers/peer.hpp"
// `eom codegen --derivatives` headers written at build time
#include "biped.hpp"
#if EOM_BENCH_SOLO12_HEADER
#include "solo12_floating_partials.hpp"
#endif

namespace {

using eom::Data;
using eom::Model;

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      std::string name = r.benchmark_name();
      ns[name.substr(0, name.find("/min_time"))] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

struct Case {
  std::string name;
  Model model;
  std::unique_ptr<Data> data;
  Eigen::VectorXd q, qd, qdd, tau, e, q_plus, q_minus, out;
  Eigen::MatrixXd J, Jv;
  std::unique_ptr<eom::bench::TransitionPeer> mujoco;
  void (*generated)(const double*, const double*, const double*, double*, double*) = nullptr;
  eom::ContactSet closed;  // the impact's contacts (biped: foot 2; legged robots: all four feet)
  Eigen::MatrixXd gen_dq, gen_dv;
  Eigen::VectorXd gen_fd;  // the generated forward-dynamics partials' outputs: qdd, then three nv x nv
};

// central differences: 2 nv evaluations along q's tangent directions, 2 nv along qd
template <typename F>
void finite_differences(Case& c, F f) {
  const double h = 1e-6;
  for (int k = 0; k < c.model.nv; ++k) {
    c.e.setZero();
    c.e[k] = h;
    eom::integrate(c.model, c.q, c.e, 1.0, c.q_plus);
    eom::integrate(c.model, c.q, c.e, -1.0, c.q_minus);
    c.J.col(k) = f(c.q_plus, c.qd);
    c.J.col(k) -= f(c.q_minus, c.qd);
    c.J.col(k) /= 2 * h;
    c.out = c.qd + c.e;
    c.Jv.col(k) = f(c.q, c.out);
    c.out = c.qd - c.e;
    c.Jv.col(k) -= f(c.q, c.out);
    c.Jv.col(k) /= 2 * h;
  }
  benchmark::DoNotOptimize(c.J.data());
  benchmark::DoNotOptimize(c.Jv.data());
}

}  // namespace

int main(int argc, char** argv) {
  struct Robot {
    std::string name, file;
    bool floating;
  };
  const std::string robots = EOM_ROBOTS_DIR;
  std::vector<Robot> list = {{"biped", std::string(EOM_SOURCE_DIR) + "/examples/three_link.yaml", false}};
  for (const auto& [name, floating] : std::vector<std::pair<std::string, bool>>{{"ur5", false}, {"panda", false}, {"solo12", true}, {"hyq", true}, {"icub", true}}) {
    const std::string path = robots + "/" + name + ".urdf";
    if (std::filesystem::exists(path)) list.push_back({name + (floating ? "_floating" : ""), path, floating});
    else std::fprintf(stderr, "eom_bench_derivatives: %s is absent, %s skipped\n", path.c_str(), name.c_str());
  }
  std::vector<std::unique_ptr<Case>> cases;
  for (const Robot& r : list) {
    auto c = std::make_unique<Case>();
    c->name = r.name;
    eom::LoadOptions options;
    options.floating_base = r.floating;
    c->model = eom::load_model(r.file, options);
    if (r.name == "biped") c->closed = c->model.contacts({"foot2"});
    if (r.name == "solo12_floating" || r.name == "hyq_floating") {
      const std::vector<std::string> feet = r.name == "solo12_floating"
                                                ? std::vector<std::string>{"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}
                                                : std::vector<std::string>{"lf_foot", "rf_foot", "lh_foot", "rh_foot"};
      for (const std::string& f : feet) eom::add_contact(c->model, f, f, Eigen::Vector3d::Zero(), eom::ContactType::kPoint);
      c->closed = c->model.contacts(feet);
    }
    c->data = std::make_unique<Data>(c->model);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    const int nq = c->model.nq, nv = c->model.nv;
    c->q = eom::neutral_configuration(c->model);
    for (int k = 0; k < nq; ++k) c->q[k] += 0.3 * u(rng);
    eom::normalize_configuration(c->model, c->q);
    c->qd = Eigen::VectorXd::NullaryExpr(nv, [&] { return u(rng); });
    c->qdd = Eigen::VectorXd::NullaryExpr(nv, [&] { return u(rng); });
    c->tau = eom::compute_inverse_dynamics(c->model, *c->data, c->q, c->qd, c->qdd);
    c->e = c->q_plus = c->q_minus = c->out = Eigen::VectorXd::Zero(nv);
    c->q_plus.resize(nq);
    c->q_minus.resize(nq);
    c->J = c->Jv = Eigen::MatrixXd::Zero(nv, nv);
    Case* x = c.get();
    const auto add = [&](const std::string& what, void (*fn)(Case*)) {
      benchmark::RegisterBenchmark((x->name + "/" + what).c_str(), [x, fn](benchmark::State& st) {
        for (auto _ : st) {
          fn(x);
          benchmark::ClobberMemory();
        }
      })->MinTime(0.05);
    };
    add("ID", [](Case* s) { eom::compute_inverse_dynamics(s->model, *s->data, s->q, s->qd, s->qdd); });
    add("ID_derivatives", [](Case* s) { eom::compute_inverse_dynamics_derivatives(s->model, *s->data, s->q, s->qd, s->qdd); });
    add("ID_finite_differences", [](Case* s) {
      finite_differences(*s, [s](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> const Eigen::VectorXd& {
        return eom::compute_inverse_dynamics(s->model, *s->data, q, qd, s->qdd);
      });
    });
    add("FD", [](Case* s) { eom::compute_forward_dynamics_tau(s->model, *s->data, s->q, s->qd, s->tau); });
    add("FD_derivatives", [](Case* s) { eom::compute_forward_dynamics_derivatives(s->model, *s->data, s->q, s->qd, s->tau); });
    add("FD_finite_differences", [](Case* s) {
      finite_differences(*s, [s](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> const Eigen::VectorXd& {
        return eom::compute_forward_dynamics_tau(s->model, *s->data, q, qd, s->tau);
      });
    });
    // the impact map's partials beside central differences of the impact map
    if (!x->closed.empty()) {
      add("impact", [](Case* s) { eom::compute_impact(s->model, *s->data, s->q, s->qd, s->closed); });
      add("impact_derivatives", [](Case* s) { eom::compute_impact_derivatives(s->model, *s->data, s->q, s->qd, s->closed); });
      add("impact_finite_differences", [](Case* s) {
        finite_differences(*s, [s](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> const Eigen::VectorXd& {
          return eom::compute_impact(s->model, *s->data, q, qd, s->closed);
        });
      });
      // and with the same contacts held, the constrained dynamics' (the differences give qdd's partials only, not lambda's)
      add("constrained", [](Case* s) { eom::compute_constrained_dynamics_tau(s->model, *s->data, s->q, s->qd, s->tau, s->closed); });
      add("constrained_derivatives", [](Case* s) {
        eom::compute_constrained_dynamics_derivatives(s->model, *s->data, s->q, s->qd, s->tau, s->closed);
      });
      add("constrained_finite_differences", [](Case* s) {
        finite_differences(*s, [s](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> const Eigen::VectorXd& {
          return eom::compute_constrained_dynamics_tau(s->model, *s->data, q, qd, s->tau, s->closed);
        });
      });
    }
    // the generated partials, checked against the library's first
    if (x->name == "biped") x->generated = &eom_generated::biped::inverse_dynamics_derivatives;
#if EOM_BENCH_SOLO12_HEADER
    if (x->name == "solo12_floating") x->generated = &eom_generated::solo12_floating_partials::inverse_dynamics_derivatives;
#endif
    // and the biped's generated forward-dynamics partials (solo12's take 30 s to compile: not built here)
    if (x->name == "biped") {
      Eigen::MatrixXd dq(nv, nv), dv(nv, nv), dtau(nv, nv);
      Eigen::VectorXd qdd(nv);
      eom_generated::biped::forward_dynamics_derivatives(x->q.data(), x->qd.data(), x->tau.data(), qdd.data(), dq.data(),
                                                         dv.data(), dtau.data());
      eom::compute_forward_dynamics_derivatives(x->model, *x->data, x->q, x->qd, x->tau);
      const double error = std::max({(dq - x->data->dqdd_dq).cwiseAbs().maxCoeff(), (dv - x->data->dqdd_dv).cwiseAbs().maxCoeff(),
                                     (dtau - x->data->dqdd_dtau).cwiseAbs().maxCoeff()}) /
                           (1 + x->data->dqdd_dq.cwiseAbs().maxCoeff());
      if (error > 1e-10) std::fprintf(stderr, "%s: the generated FD partials differ by %.1e -- CHECK THIS\n", x->name.c_str(), error);
      x->gen_fd.resize(nv + 3 * nv * nv);
      add("FD_derivatives_codegen", [](Case* s) {
        const int n = s->model.nv;
        double* out = s->gen_fd.data();
        eom_generated::biped::forward_dynamics_derivatives(s->q.data(), s->qd.data(), s->tau.data(), out, out + n,
                                                           out + n + n * n, out + n + 2 * n * n);
      });
    }
    if (x->generated) {
      x->gen_dq = x->gen_dv = Eigen::MatrixXd::Zero(nv, nv);
      x->generated(x->q.data(), x->qd.data(), x->qdd.data(), x->gen_dq.data(), x->gen_dv.data());
      eom::compute_inverse_dynamics_derivatives(x->model, *x->data, x->q, x->qd, x->qdd);
      const double error = std::max((x->gen_dq - x->data->dtau_dq).cwiseAbs().maxCoeff(),
                                    (x->gen_dv - x->data->dtau_dv).cwiseAbs().maxCoeff()) /
                           (1 + x->data->dtau_dq.cwiseAbs().maxCoeff());
      if (error > 1e-10) std::fprintf(stderr, "%s: the generated partials differ by %.1e -- CHECK THIS\n", x->name.c_str(), error);
      add("ID_derivatives_codegen", [](Case* s) {
        s->generated(s->q.data(), s->qd.data(), s->qdd.data(), s->gen_dq.data(), s->gen_dv.data());
      });
    }
    // MuJoCo's finite-difference derivatives of a step, checked against eom's partials where it shares the coordinates
    try {
      x->mujoco = eom::bench::make_mujoco_transition_peer(x->model, {x->q, x->qd, x->qdd, x->tau});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: MuJoCo could not load the model: %s\n", x->name.c_str(), e.what());
    }
    if (x->mujoco) {
      x->mujoco->run();
      eom::compute_forward_dynamics_derivatives(x->model, *x->data, x->q, x->qd, x->tau);
      const Eigen::MatrixXd dq = x->mujoco->dqdd_dq(), dv = x->mujoco->dqdd_dv();
      if (dq.size() > 0) {
        const double scale = 1 + x->data->dqdd_dq.cwiseAbs().maxCoeff() + x->data->dqdd_dv.cwiseAbs().maxCoeff();
        const double error = std::max((dq - x->data->dqdd_dq).cwiseAbs().maxCoeff(), (dv - x->data->dqdd_dv).cwiseAbs().maxCoeff()) / scale;
        // MuJoCo differentiates a whole step (velocity then position) by differences: agreement to its truncation error
        std::fprintf(stderr, "%s: MuJoCo's d qacc / d (q, v) from mjd_transitionFD and eom's partials differ by %.1e (relative)%s\n",
                     x->name.c_str(), error, error > 1e-3 ? " -- CHECK THIS" : "");
      }
      add("MuJoCo_transitionFD", [](Case* s) { s->mujoco->run(); });
    }
    cases.push_back(std::move(c));
  }
  benchmark::Initialize(&argc, argv);
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nus per call; deriv/ID: the analytic partials over one inverse dynamics (target <= 3), deriv/FD over one\n"
              "forward dynamics (<= 5); FDiff/deriv: central differences by eom's own ID or FD over the analytic partials (>= 10)\n\n");
  std::printf("MuJoCo x: MuJoCo's mjd_transitionFD (centred) over eom's forward-dynamics partials (>= 10)\n");
  std::printf("codegen: the ID partials from `eom codegen --derivatives` (us; x: the library's time over it)\n\n");
  for (const auto& c : cases) {
    const auto it = reporter.ns.find(c->name + "/FD_derivatives_codegen");
    const auto lib = reporter.ns.find(c->name + "/FD_derivatives");
    if (it == reporter.ns.end() || lib == reporter.ns.end()) continue;
    std::printf("%s: the FD partials from `eom codegen --derivatives` %.3f us, the library's %.3f us (x %.1f)\n\n", c->name.c_str(),
                it->second / 1000, lib->second / 1000, lib->second / it->second);
  }
  std::printf("%-16s %3s %8s %10s %8s %9s | %8s %10s %8s %9s %10s %9s | %10s %6s\n", "model", "nv", "ID", "ID deriv", "/ID",
              "FDiff x", "FD", "FD deriv", "/FD", "FDiff x", "MuJoCo us", "MuJoCo x", "codegen us", "x");
  for (const auto& c : cases) {
    const auto us = [&](const char* what) {
      const auto it = reporter.ns.find(c->name + "/" + what);
      return it == reporter.ns.end() ? -1.0 : it->second / 1000;
    };
    char mujoco[32] = "         -         -";
    if (us("MuJoCo_transitionFD") > 0) {
      std::snprintf(mujoco, sizeof mujoco, "%10.3f %9.1f", us("MuJoCo_transitionFD"), us("MuJoCo_transitionFD") / us("FD_derivatives"));
    }
    char generated[32] = "         -      -";
    if (us("ID_derivatives_codegen") > 0) {
      std::snprintf(generated, sizeof generated, "%10.3f %6.1f", us("ID_derivatives_codegen"),
                    us("ID_derivatives") / us("ID_derivatives_codegen"));
    }
    std::printf("%-16s %3d %8.3f %10.3f %8.2f %9.1f | %8.3f %10.3f %8.2f %9.1f %s | %s\n", c->name.c_str(), c->model.nv, us("ID"),
                us("ID_derivatives"), us("ID_derivatives") / us("ID"), us("ID_finite_differences") / us("ID_derivatives"), us("FD"),
                us("FD_derivatives"), us("FD_derivatives") / us("FD"), us("FD_finite_differences") / us("FD_derivatives"), mujoco,
                generated);
  }
  std::printf("\nthe impact map and the constrained dynamics (biped: foot 2 strikes, or is held; quadrupeds: four feet):\n"
              "their partials over one evaluation, and central differences by the same function over the partials\n\n");
  std::printf("%-16s %3s | %10s %14s %8s %9s | %10s %14s %8s %9s\n", "model", "nv", "impact us", "partials us", "/impact",
              "FDiff x", "held us", "partials us", "/held", "FDiff x");
  for (const auto& c : cases) {
    const auto it = reporter.ns.find(c->name + "/impact");
    if (it == reporter.ns.end()) continue;
    const auto us = [&](const char* what) { return reporter.ns[c->name + "/" + what] / 1000; };
    std::printf("%-16s %3d | %10.3f %14.3f %8.2f %9.1f | %10.3f %14.3f %8.2f %9.1f\n", c->name.c_str(), c->model.nv,
                us("impact"), us("impact_derivatives"), us("impact_derivatives") / us("impact"),
                us("impact_finite_differences") / us("impact_derivatives"), us("constrained"), us("constrained_derivatives"),
                us("constrained_derivatives") / us("constrained"),
                us("constrained_finite_differences") / us("constrained_derivatives"));
  }
  return 0;
}
