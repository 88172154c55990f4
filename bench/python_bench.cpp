// The Python bindings' per-call overhead, in one binary and one run: D, RNEA
// and ABA called from Python through eom's module, DART's (dartpy) and KDL's
// (PyKDL), beside the same C++ call. An embedded interpreter runs
// bench/python_peers.py, which builds each call as a zero-argument Python
// function; the benchmark loop calls it (one Python call and what it does, as
// in a user's loop). The table at the end: overhead = Python - C++ time, and
// eom's Python time over each peer's (below 1: eom is faster).
#include <benchmark/benchmark.h>
#include <pybind11/eigen.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"

namespace py = pybind11;

namespace {

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      std::string name = r.benchmark_name();
      name = name.substr(0, name.find("/min_time"));
      ns[name] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

struct Robot {
  std::string name, file;
  bool floating;
};

Eigen::VectorXd vec(const py::handle& a) { return a.cast<Eigen::VectorXd>(); }

}  // namespace

int main(int argc, char** argv) {
  py::scoped_interpreter interpreter;
  py::module_::import("sys").attr("path").attr("insert")(0, EOM_PYTHON_DIR);
  py::module_::import("sys").attr("path").attr("insert")(0, EOM_BENCH_DIR);
  const py::module_ peers = py::module_::import("python_peers");

  const std::vector<Robot> robots = {{"panda", "panda.urdf", false}, {"ur5", "ur5.urdf", false}, {"solo12_floating", "solo12.urdf", true}};
  std::vector<py::object> keep;  // the Python callables live as long as the benchmarks
  struct Cpp {
    eom::Model model;
    std::unique_ptr<eom::Data> data;
    Eigen::VectorXd q, v, a;
  };
  std::vector<std::unique_ptr<Cpp>> cpp;
  std::map<std::string, int> nv, kdl_dof;
  std::vector<std::string> names;
  for (const Robot& r : robots) {
    const std::string path = std::string(EOM_ROBOTS_DIR) + "/" + r.file;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "eom_bench_python: %s is absent, %s skipped\n", path.c_str(), r.name.c_str());
      continue;
    }
    names.push_back(r.name);
    const py::tuple made = peers.attr("cases")(path, r.floating);
    const py::dict calls = made[0];
    nv[r.name] = made[1].cast<int>();
    kdl_dof[r.name] = made[2].cast<int>();
    const py::tuple state = made[3];
    auto c = std::make_unique<Cpp>();
    eom::LoadOptions options;
    options.floating_base = r.floating;
    c->model = eom::load_model(path, options);
    c->data = std::make_unique<eom::Data>(c->model);
    c->q = vec(state[0]);
    c->v = vec(state[1]);
    c->a = vec(state[2]);
    Cpp* x = c.get();
    cpp.push_back(std::move(c));
    using Fn = void (*)(Cpp*);
    const std::pair<const char*, Fn> direct[] = {
        {"D", [](Cpp* s) { eom::compute_mass_matrix(s->model, *s->data, s->q); }},
        {"RNEA", [](Cpp* s) { eom::compute_inverse_dynamics(s->model, *s->data, s->q, s->v, s->a); }},
        {"ABA", [](Cpp* s) { eom::compute_forward_dynamics_tau(s->model, *s->data, s->q, s->v, s->a); }},
    };
    for (const auto& [algorithm, fn] : direct) {
      benchmark::RegisterBenchmark((r.name + "/" + algorithm + "/C++").c_str(), [x, fn = fn](benchmark::State& st) {
        for (auto _ : st) {
          fn(x);
          benchmark::ClobberMemory();
        }
      })->MinTime(0.1);
      for (const char* peer : {"eom", "DART", "KDL"}) {
        if (!calls.contains(peer)) continue;
        const py::dict by_algorithm = calls[peer];
        if (!by_algorithm.contains(algorithm)) continue;
        py::object f = by_algorithm[algorithm];
        keep.push_back(f);
        PyObject* callable = f.ptr();
        benchmark::RegisterBenchmark((r.name + "/" + algorithm + "/" + peer).c_str(), [callable](benchmark::State& st) {
          for (auto _ : st) {
            PyObject* result = PyObject_CallNoArgs(callable);
            if (result == nullptr) {
              PyErr_Print();
              st.SkipWithError("the Python call raised");
              break;
            }
            Py_DECREF(result);
          }
        })->MinTime(0.1);
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\nper call, us: C++ (the library), and from Python: eom, DART (dartpy), KDL (PyKDL)\n"
              "overhead = eom from Python - C++; ratio = eom from Python / the peer from Python (below 1: eom faster)\n"
              "KDL: serial chains only, no forward dynamics in PyKDL (ur5 whole; panda's arm chain without its fingers)\n\n");
  std::printf("%-16s %3s %-5s %8s %8s %9s %8s %8s %7s %7s\n", "model", "nv", "", "C++", "eom py", "overhead", "DART py", "KDL py",
              "/DART", "/KDL");
  for (const std::string& robot : names) {
    for (const char* algorithm : {"D", "RNEA", "ABA"}) {
      const auto us = [&](const char* who) {
        const auto it = reporter.ns.find(robot + "/" + algorithm + "/" + who);
        return it == reporter.ns.end() ? -1.0 : it->second / 1000;
      };
      const double c = us("C++"), e = us("eom"), d = us("DART"), k = us("KDL");
      const auto cell = [](double t, const char* fmt) {
        char b[32];
        if (t < 0) std::snprintf(b, sizeof b, "%s", "-");
        else std::snprintf(b, sizeof b, fmt, t);
        return std::string(b);
      };
      std::string kdl = cell(k, "%.3f");
      if (k >= 0 && kdl_dof[robot] != nv[robot]) kdl += "*";
      std::printf("%-16s %3d %-5s %8.3f %8.3f %9.3f %8s %8s %7s %7s\n", robot.c_str(), nv[robot], algorithm, c, e, e - c,
                  cell(d, "%.3f").c_str(), kdl.c_str(), cell(d > 0 ? e / d : -1, "%.2f").c_str(), cell(k > 0 ? e / k : -1, "%.2f").c_str());
    }
  }
  std::printf("\n* KDL's chain has %s dof of the robot's (a chain cannot branch into Panda's two fingers)\n",
              kdl_dof.count("panda") ? std::to_string(kdl_dof["panda"]).c_str() : "fewer");
  keep.clear();
  return 0;
}
