// Hybrid systems (eom simulate, eom gait): loading, simulating, periodic
// gaits. A HybridSystem pickles as the text of its two files, the parameter
// values and the controller gains set since, so a worker that has neither
// file nor shared disk rebuilds it exactly (eom/_hybrid.py, docs/python.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <functional>

#include <unistd.h>

#include <fmt/format.h>

#include "bindings.hpp"
#include "eom/files/gait_controller_file.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/io/text_file.hpp"
#include "eom/optimization/gait_summary.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/simulation/periodic_gait.hpp"

namespace eom::python {

namespace {

constexpr int kHybridStateVersion = 2;  // 2: with the Bezier polynomials set by with_bezier

/// A hybrid system file as loaded, with the sources it was read from.
struct PyHybrid {
  HybridFile file;
  std::string hybrid_name;    // the file's name, for messages
  std::string model_relpath;  // the model file, relative to the hybrid file's folder
  std::string hybrid_text, model_text;
  ParameterValues set;
  BezierOverrides bezier;  // set by with_bezier, by domain
};

PyHybrid load_hybrid(const std::string& path, const ParameterValues& set, const std::string& required_model = "",
                     const BezierOverrides& bezier = {}) {
  PyHybrid h;
  h.file = read_hybrid_yaml(path, set, required_model, bezier);
  h.hybrid_name = path;
  h.set = set;
  h.bezier = bezier;
  h.hybrid_text = read_text_file(path, "hybrid system file");
  h.model_text = read_text_file(h.file.model_file, "model file");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  h.model_relpath = std::filesystem::path(h.file.model_file).lexically_relative(folder.empty() ? "." : folder).string();
  return h;
}

// Writes `text` to `path` whole or not at all: a file beside it, then renamed.
void write_whole(const std::string& path, const std::string& text) {
  const std::string tmp = path + fmt::format(".{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      std::remove(tmp.c_str());
      throw ArgumentError("cannot write " + path);
    }
  }
  std::filesystem::rename(tmp, path);
}

// Writes the two sources into a private folder (named by their hash, so a
// worker writes them once) with the same relative layout, and reads them.
PyHybrid restore_hybrid(const std::string& name, const std::string& relpath, const std::string& hybrid_text,
                        const std::string& model_text, const ParameterValues& set, const BezierOverrides& bezier = {}) {
  namespace fs = std::filesystem;
  const std::size_t hash = std::hash<std::string>{}(hybrid_text + '\0' + model_text + '\0' + relpath);
  fs::path root = fs::temp_directory_path() / fmt::format("eom-hybrid-{:016x}", hash);
  // the hybrid file sits as deep as the model path climbs out of its folder
  fs::path folder = root;
  for (const auto& part : fs::path(relpath)) {
    if (part == "..") folder /= "h";
  }
  const fs::path hybrid_path = folder / fs::path(name).filename();
  const fs::path model_path = (folder / relpath).lexically_normal();
  if (model_path.string().rfind(root.string(), 0) != 0) throw ArgumentError("a pickled eom.HybridSystem with a model path outside it");
  const auto write = [](const fs::path& p, const std::string& text) {
    if (fs::exists(p) && fs::file_size(p) == text.size()) return;  // written before (the folder is named by the hash)
    fs::create_directories(p.parent_path());
    write_whole(p.string(), text);  // workers sharing the folder never read half a file
  };
  write(model_path, model_text);
  write(hybrid_path, hybrid_text);
  // errors name the user's files, not the private folder's copies
  const std::string model_name = (fs::path(name).parent_path() / relpath).lexically_normal().string();
  try {
    PyHybrid h = load_hybrid(hybrid_path.string(), set, model_path.string(), bezier);
    h.hybrid_name = name;
    return h;
  } catch (const InputError& e) {
    const std::string file = e.where().file == hybrid_path.string() ? name : e.where().file == model_path.string() ? model_name : e.where().file;
    std::string message = e.message();
    for (const auto& [from, to] : {std::pair{hybrid_path.string(), name}, std::pair{model_path.string(), model_name}}) {
      for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) message.replace(at, from.size(), to);
    }
    throw InputError({file, e.where().line}, message);
  }
}

// the gains a user may set (set_gains), which a pickle carries
py::dict gains_of(const Controller& c) {
  py::dict g;
  g["epsilon"] = c.epsilon;
  g["hzd_kp"] = c.hzd_kp;
  g["hzd_kd"] = c.hzd_kd;
  g["kp"] = c.kp;
  g["kd"] = c.kd;
  g["reference"] = c.reference;
  g["torque_limit"] = c.torque_limit;
  return g;
}

py::dict controller_dict(const Controller& c) {
  py::dict d;
  d["kind"] = controller_kind_name(c.kind);
  for (const auto& [key, value] : gains_of(c)) d[key] = value;
  d["bezier_alpha"] = c.bezier_alpha;
  d["theta_plus"] = c.theta_plus;
  d["theta_minus"] = c.theta_minus;
  return d;
}

// Arguments from Python: a wrong type is a TypeError that names the argument
double number_argument(const py::object& x, const char* what) {
  if (!py::isinstance<py::float_>(x) && !py::isinstance<py::int_>(x) && !py::hasattr(x, "__float__")) {
    throw py::type_error(fmt::format("{} must be a number, not {}", what, py::str(py::type::of(x).attr("__name__")).cast<std::string>()));
  }
  const double v = x.cast<double>();
  if (!std::isfinite(v)) throw ArgumentError(fmt::format("{} must be finite, not {}", what, v));
  return v;
}

int count_argument(const py::object& x, const char* what) {
  const double v = number_argument(x, what);
  if (v != std::floor(v) || v < 0 || v > 1e9) throw ArgumentError(fmt::format("{} must be a whole number from 0 to 10^9, not {:.6g}", what, v));
  return static_cast<int>(v);
}

Eigen::VectorXd vector_argument(const py::object& x, const char* what) {
  try {
    return x.cast<Eigen::VectorXd>();
  } catch (const py::cast_error&) {
    throw py::type_error(fmt::format("{} must be a sequence of numbers, not {}", what, py::str(py::type::of(x).attr("__name__")).cast<std::string>()));
  }
}

CheckPolicy policy_argument(const py::handle& x, const std::string& what) {
  if (!py::isinstance<py::str>(x)) throw py::type_error(what + " must be 'error', 'warn' or 'off'");
  const std::string p = x.cast<std::string>();
  if (const auto parsed = parse_check_policy(p)) return *parsed;
  throw ArgumentError("unknown policy '" + p + "' for " + what + "; the policies are error, warn and off");
}

// checks=None (the file's), a policy for all, or {check: policy}
void set_checks(PhysicalChecks& c, const py::object& checks) {
  if (checks.is_none()) return;
  if (py::isinstance<py::str>(checks)) {
    c.set_all(policy_argument(checks, "checks"));
    return;
  }
  if (!py::isinstance<py::dict>(checks)) throw py::type_error("checks must be a policy ('error', 'warn', 'off') or a dict of them");
  for (const auto& [key, value] : checks.cast<py::dict>()) {
    const std::string k = py::str(key).cast<std::string>();
    CheckPolicy* p = c.policy(k);
    if (p == nullptr) throw ArgumentError("unknown check '" + k + "'" + did_you_mean(k, PhysicalChecks::names()));
    *p = policy_argument(value, "check '" + k + "'");
  }
}

int domain_argument(const HybridSystem& s, const py::handle& domain) {
  if (py::isinstance<py::str>(domain)) {
    const std::string name = domain.cast<std::string>();
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.domains.size(); ++k) {
      if (s.domains[k].name == name) return static_cast<int>(k);
      names.push_back(s.domains[k].name);
    }
    throw ArgumentError("the hybrid system has no domain '" + name + "'" + did_you_mean(name, names));
  }
  if (!py::isinstance<py::int_>(domain)) throw py::type_error("domain must be a domain's name or index");
  const int k = domain.cast<int>();
  if (k < 0 || k >= static_cast<int>(s.domains.size())) throw ArgumentError(fmt::format("domain index {} is out of range", k));
  return k;
}

void set_gains(HybridSystem& s, int domain, const py::dict& gains) {
  Controller& c = s.domains[static_cast<std::size_t>(domain)].controller;
  for (const auto& item : gains) {
    const py::handle value = item.second;  // a name the lambdas below may capture (not a structured binding)
    const std::string k = item.first.cast<std::string>();
    const auto vector = [&](Eigen::VectorXd& v, Eigen::Index size, const char* what) {
      Eigen::VectorXd x = value.cast<Eigen::VectorXd>();
      // empty: none (no PD gains on an HZD controller, no torque limit)
      if (x.size() != size && x.size() != 0) throw ArgumentError(fmt::format("{} needs {} values, one per input (or none); {} given", what, size, x.size()));
      v = x;
    };
    const auto positive = [&](double& v, bool strictly) {
      const double x = value.cast<double>();
      if (!std::isfinite(x) || x < 0 || (strictly && x == 0)) throw ArgumentError(fmt::format("{} must be a {} number, not {}", k, strictly ? "positive" : "non-negative", x));
      v = x;
    };
    if (k == "epsilon") positive(c.epsilon, true);
    else if (k == "hzd_kp") positive(c.hzd_kp, false);
    else if (k == "hzd_kd") positive(c.hzd_kd, false);
    else if (k == "kp") vector(c.kp, s.model.nu, "kp");
    else if (k == "kd") vector(c.kd, s.model.nu, "kd");
    else if (k == "reference") vector(c.reference, s.model.nu, "reference");
    else if (k == "torque_limit") vector(c.torque_limit, s.model.nu, "torque_limit");
    else throw ArgumentError("unknown controller gain '" + k + "'" + did_you_mean(k, {"epsilon", "hzd_kp", "hzd_kd", "kp", "kd", "reference", "torque_limit"}));
  }
}

py::list gain_state(const HybridSystem& s) {
  py::list out;
  for (const Domain& d : s.domains) out.append(gains_of(d.controller));
  return out;
}

void restore_gains(HybridSystem& s, const py::list& gains) {
  if (gains.size() != s.domains.size()) throw ArgumentError("a pickled eom.HybridSystem whose gains do not fit its domains");
  for (std::size_t k = 0; k < s.domains.size(); ++k) set_gains(s, static_cast<int>(k), gains[k].cast<py::dict>());
}

Eigen::MatrixXd rows_of(const std::vector<Eigen::VectorXd>& items, Eigen::Index width) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(items.size()), width);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].size() == width) out.row(static_cast<Eigen::Index>(i)) = items[i].transpose();
    else out.row(static_cast<Eigen::Index>(i)).setConstant(std::numeric_limits<double>::quiet_NaN());  // no HZD outputs here
  }
  return out;
}

void initial_state(const PyHybrid& h, const py::object& q0, const py::object& qd0, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const Model& model = h.file.system.model;
  q = q0.is_none() ? h.file.q0 : vector_argument(q0, "q0");
  qd = qd0.is_none() ? (h.file.qd0.size() > 0 ? h.file.qd0 : Eigen::VectorXd::Zero(model.nv)) : vector_argument(qd0, "qd0");
  if (!q.allFinite() || !qd.allFinite()) throw ArgumentError("q0 and qd0 must be finite");
  if (q.size() == 0) throw InputError({h.hybrid_name, 0}, "no initial state: give 'initial: {q: [...], qd: [...]}' in the file or q0 and qd0");
  if (q.size() != model.nq) throw ArgumentError(fmt::format("q0 has {} values; {} has nq = {}", q.size(), model.name, model.nq));
  if (qd.size() != model.nv) throw ArgumentError(fmt::format("qd0 has {} values; {} has nv = {}", qd.size(), model.name, model.nv));
}

py::list violations_list(const std::vector<CheckViolation>& vs) {
  py::list out;
  for (const CheckViolation& v : vs) {
    py::dict d;
    d["check"] = v.check;
    d["subject"] = v.subject;
    d["t"] = v.t;
    d["worst"] = v.worst;
    d["t_worst"] = v.t_worst;
    d["message"] = v.message;
    out.append(d);
  }
  return out;
}

py::dict trajectory_dict(const HybridSystem& s, const HybridTrajectory& r) {
  const Model& model = s.model;
  py::dict d;
  d["t"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.t.data(), static_cast<Eigen::Index>(r.t.size())));
  d["q"] = rows_of(r.q, model.nq);
  d["qd"] = rows_of(r.qd, model.nv);
  d["u"] = rows_of(r.u, model.nu);
  Eigen::Index ny = 0;
  for (const auto& y : r.y) ny = std::max(ny, y.size());
  d["y"] = rows_of(r.y, ny);
  d["domain"] = r.domain;
  py::list events;
  for (const HybridEvent& e : r.events) {
    py::dict x;
    x["t"] = e.t;
    x["transition"] = e.transition;
    x["from_domain"] = e.from;
    x["to_domain"] = e.to;
    x["q"] = e.q;
    x["qd_minus"] = e.qd_minus;
    x["qd_plus"] = e.qd_plus;
    x["q_after"] = e.q_after;
    x["qd_after"] = e.qd_after;
    x["impulse"] = e.impulse;
    x["step_length"] = step_length(s, e);
    events.append(x);
  }
  d["events"] = events;
  d["contact_force"] = rows_of(r.contact_force, model.ncontact_row);
  d["contact_height"] = rows_of(r.contact_height, model.ncontact);
  d["contact_name"] = model.contact_name;
  d["warnings"] = violations_list(r.warnings);
  d["end"] = std::string(run_end_name(r.end));
  d["end_message"] = r.end_message;
  d["integrator_steps"] = r.integrator_steps;
  d["t_final"] = r.t_final;
  d["rhs_evaluations"] = r.rhs_evaluations;
  d["coordinate_name"] = model.coordinate_name;
  d["velocity_name"] = model.velocity_name;
  d["input_name"] = model.input_name;
  return d;
}

py::dict gait_dict(const Model& model, const PeriodicGait& g) {
  py::dict d;
  std::vector<std::string> names;
  for (const int k : g.section.independent) names.push_back(model.coordinate_name[static_cast<std::size_t>(k)]);
  for (const int k : g.section.independent) names.push_back(model.velocity_name[static_cast<std::size_t>(k)]);
  d["section"] = names;
  d["z"] = g.z;
  d["q"] = g.q;
  d["qd"] = g.qd;
  d["period"] = g.period;
  d["step_length"] = g.step_length;
  d["speed"] = g.speed;
  d["jacobian"] = g.jacobian;
  d["eigenvalues"] = g.eigenvalues;
  d["spectral_radius"] = g.spectral_radius;
  d["min_normal_force"] = g.min_normal_force;
  d["max_friction_ratio"] = g.max_friction_ratio;
  d["min_clearance"] = g.min_clearance;
  d["violations"] = violations_list(g.violations);
  d["stable"] = g.stable;
  d["iterations"] = g.iterations;
  d["residuals"] = g.residuals;
  return d;
}

py::dict optimum_dict(const HybridSystem& s, const GaitProgram& program, const GaitSolution& g) {
  py::dict d;
  d["converged"] = g.converged;
  d["status"] = g.status;
  d["advice"] = g.advice;
  d["cost"] = g.cost;
  d["max_violation"] = g.max_violation;
  d["worst"] = g.worst_row >= 0 ? program.describe(g.worst_row) : std::string();
  d["iterations"] = g.iterations;
  d["seconds"] = g.seconds;
  d["evaluation_seconds"] = g.evaluation_seconds;
  const GaitSummary sum = summarize_gait(program, g);
  d["duration"] = sum.duration;
  d["step_length"] = sum.step;
  d["speed"] = sum.speed;
  d["peak_torque"] = sum.peak_torque;
  d["min_normal_force"] = std::isfinite(sum.min_normal) ? sum.min_normal : NAN;
  d["peak_normal_force"] = sum.peak_normal;
  d["max_friction_ratio"] = sum.friction_ratio;
  d["cost_of_transport"] = sum.cost_of_transport;
  d["physical"] = sum.unphysical.empty();
  d["unphysical"] = sum.unphysical;
  py::list phases;
  for (std::size_t p = 0; p < g.phases.size(); ++p) {
    const PhaseTrajectory& t = g.phases[p];
    py::dict ph;
    ph["domain"] = s.domains[static_cast<std::size_t>(program.problem().phases[p].domain)].name;
    ph["duration"] = t.duration;
    ph["t"] = t.t;
    ph["q"] = Eigen::MatrixXd(t.q.transpose());  // one row per node, as Trajectory's
    ph["qd"] = Eigen::MatrixXd(t.qd.transpose());
    ph["u"] = Eigen::MatrixXd(t.u.transpose());
    ph["contact_force"] = Eigen::MatrixXd(t.contact_force.transpose());
    ph["alpha"] = t.alpha;
    ph["theta_plus"] = t.theta_plus;
    ph["theta_minus"] = t.theta_minus;
    phases.append(ph);
  }
  d["phases"] = phases;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PyHybrid> hybrid(m, "HybridSystem", R"(A legged robot as a hybrid system, read from a hybrid system file
(docs/hybrid-format.md): its model, ground, domains with their held contacts
and controllers, transitions (guards, impact, relabel) and default start.

eom.simulate(system) and eom.gait(system) run it. Pickles as the text of its
two files, its parameter values and the controller gains set since (a few kB).)");
  hybrid
      .def_property_readonly("model", [](const PyHybrid& h) { return std::make_shared<Model>(h.file.system.model); },
                             "a copy of the robot model")
      .def_property_readonly("file", [](const PyHybrid& h) { return h.hybrid_name; })
      .def_property_readonly("parameters", [](const PyHybrid& h) { return h.set; }, "the parameter values given to load_hybrid")
      .def_property_readonly("domains", [](const PyHybrid& h) {
        std::vector<std::string> names;
        for (const Domain& d : h.file.system.domains) names.push_back(d.name);
        return names;
      })
      .def_property_readonly("initial_domain", [](const PyHybrid& h) { return h.file.initial_domain; })
      .def_property_readonly("q0", [](const PyHybrid& h) { return h.file.q0; }, "the file's initial configuration (empty if none)")
      .def_property_readonly("qd0", [](const PyHybrid& h) { return h.file.qd0; })
      .def_property_readonly("t_final", [](const PyHybrid& h) { return h.file.options.t_final; })
      .def("controller", [](const PyHybrid& h, const py::object& domain) {
        return controller_dict(h.file.system.domains[static_cast<std::size_t>(domain_argument(h.file.system, domain))].controller);
      }, py::arg("domain") = 0, "The controller of a domain (name or index) as a dict: kind, gains, the HZD design.")
      .def("set_controller_gains", [](PyHybrid& h, const py::object& domain, const py::kwargs& gains) {
        set_gains(h.file.system, domain_argument(h.file.system, domain), gains);
      }, py::arg("domain") = 0,
         "Changes a domain's controller gains: epsilon, hzd_kp, hzd_kd (HZD: v = -kp/eps^2 y - kd/eps ydot), kp, kd, "
         "reference, torque_limit (one per input).")
      .def("with_parameters", [](const PyHybrid& h, const ParameterValues& set) {
        ParameterValues merged = h.set;
        for (const auto& [k, v] : set) merged[k] = v;
        PyHybrid out = restore_hybrid(h.hybrid_name, h.model_relpath, h.hybrid_text, h.model_text, merged, h.bezier);
        restore_gains(out.file.system, gain_state(h.file.system));
        return out;
      }, py::arg("set"),
         "The same system read again from its sources with parameters changed ({\"m_torso\": 12}): the model file's, or the "
         "hybrid file's own (names its Bezier coefficients, phases, gains or states may use). The HZD design (impact "
         "invariance) follows, the controller gains and Bezier polynomials set since are kept.")
      .def("with_bezier", [](const PyHybrid& h, const py::object& domain, const py::object& alpha, const py::object& theta_minus,
                             const py::object& theta_plus) {
        const std::string name = h.file.system.domains[static_cast<std::size_t>(domain_argument(h.file.system, domain))].name;
        BezierOverrides bezier = h.bezier;
        BezierOverride& b = bezier[name];
        if (!alpha.is_none()) b.alpha = alpha.cast<Eigen::MatrixXd>();
        if (!theta_minus.is_none()) b.theta_minus = number_argument(theta_minus, "theta_minus");
        if (!theta_plus.is_none()) b.theta_plus = number_argument(theta_plus, "theta_plus");
        PyHybrid out = restore_hybrid(h.hybrid_name, h.model_relpath, h.hybrid_text, h.model_text, h.set, bezier);
        restore_gains(out.file.system, gain_state(h.file.system));
        return out;
      }, py::arg("domain") = 0, py::arg("alpha") = py::none(), py::arg("theta_minus") = py::none(), py::arg("theta_plus") = py::none(),
         "The same system with a domain's HZD Bezier polynomials replaced: alpha (outputs x (M + 1), any degree M >= 1), "
         "theta_minus and theta_plus (the phase at the end and the start of a step); what is not given stays the file's. "
         "With impact_invariant in the file, alpha_0, alpha_1 and theta+ are recomputed from the rest, as the file's are. "
         "controller(domain) reads them back (bezier_alpha, theta_plus, theta_minus).")
      .def("__repr__", [](const PyHybrid& h) {
        return fmt::format("<eom.HybridSystem '{}' of {}: {} domains, {} transitions>", h.hybrid_name, h.file.system.model.name,
                           h.file.system.domains.size(), h.file.system.transitions.size());
      })
      .def(py::pickle(
          [](const PyHybrid& h) {
            py::list bezier;
            for (const auto& [name, b] : h.bezier) bezier.append(py::make_tuple(name, b.alpha, b.theta_plus, b.theta_minus));
            return py::make_tuple(kHybridStateVersion, h.hybrid_name, h.model_relpath, py::bytes(h.hybrid_text), py::bytes(h.model_text), h.set,
                                  gain_state(h.file.system), bezier);
          },
          [](const py::tuple& t) {
            if (t.size() != 8 || t[0].cast<int>() != kHybridStateVersion) throw ArgumentError("not a pickled eom.HybridSystem of this version");
            BezierOverrides bezier;
            for (const py::handle item : t[7].cast<py::list>()) {
              const auto e = item.cast<py::tuple>();
              bezier[e[0].cast<std::string>()] = {e[1].cast<Eigen::MatrixXd>(), e[2].cast<double>(), e[3].cast<double>()};
            }
            PyHybrid h = restore_hybrid(t[1].cast<std::string>(), t[2].cast<std::string>(), t[3].cast<std::string>(), t[4].cast<std::string>(),
                                        t[5].cast<ParameterValues>(), bezier);
            restore_gains(h.file.system, t[6].cast<py::list>());
            return h;
          }));

  m.def("load_hybrid", [](const std::string& path, const ParameterValues& set) { return load_hybrid(path, set); }, py::arg("path"), py::arg("set") = ParameterValues{},
        "Reads a hybrid system file (what eom simulate and eom gait run); set changes model parameters, {\"m_torso\": 12}.");

  m.def(
      "_simulate",
      [](const PyHybrid& h, const py::object& q0, const py::object& qd0, const py::object& domain, const py::object& tf, const py::object& steps,
         const py::object& dt, const py::object& checks) {
        Eigen::VectorXd q, qd;
        initial_state(h, q0, qd0, q, qd);
        SimulationOptions options = h.file.options;
        if (!tf.is_none()) options.t_final = number_argument(tf, "tf");
        if (!steps.is_none()) options.max_events = count_argument(steps, "steps");
        if (!dt.is_none()) options.sample_dt = number_argument(dt, "dt");
        const int d0 = domain.is_none() ? h.file.initial_domain : domain_argument(h.file.system, domain);
        HybridSystem system = h.file.system;
        set_checks(system.checks, checks);
        HybridTrajectory r;
        {
          const py::gil_scoped_release release;
          r = simulate(system, d0, q, qd, options);
        }
        return trajectory_dict(system, r);
      },
      py::arg("system"), py::arg("q0"), py::arg("qd0"), py::arg("domain"), py::arg("tf"), py::arg("steps"), py::arg("dt"), py::arg("checks"));

  m.def(
      "_gait",
      [](const PyHybrid& h, const py::object& q0, const py::object& qd0, const py::object& domain, const py::object& tolerance,
         const py::object& max_iterations, const py::object& checks) {
        Eigen::VectorXd q, qd;
        initial_state(h, q0, qd0, q, qd);
        GaitOptions options;
        options.tolerance = number_argument(tolerance, "tolerance");
        options.max_iterations = count_argument(max_iterations, "max_iterations");
        if (!(options.tolerance > 0)) throw ArgumentError(fmt::format("tolerance must be positive, not {:.6g}", options.tolerance));
        const int d0 = domain.is_none() ? h.file.initial_domain : domain_argument(h.file.system, domain);
        HybridSystem system = h.file.system;
        set_checks(system.checks, checks);
        PeriodicGait g;
        {
          const py::gil_scoped_release release;
          g = find_periodic_gait(system, d0, q, qd, options);
        }
        py::dict d = gait_dict(system.model, g);
        d["optimum"] = py::none();
        if (h.file.has_optimum) {  // the optimiser's gait the file records (eom optimize --write-hybrid)
          const GaitAgreement a = compare_with_record(g, h.file.optimum);
          py::dict o;
          o["period"] = h.file.optimum.period;
          o["intervals"] = h.file.optimum.intervals;
          o["period_error"] = a.period_error;
          o["fixed_point_error"] = a.fixed_point_error;
          o["agrees"] = a.agrees;
          o["explanation"] = a.explanation;
          d["optimum"] = o;
        }
        return d;
      },
      py::arg("system"), py::arg("q0"), py::arg("qd0"), py::arg("domain"), py::arg("tolerance"), py::arg("max_iterations"), py::arg("checks"));

  m.def(
      "_optimize",
      [](const PyHybrid& h, const py::object& warm_start, const py::object& intervals, const py::object& max_iterations,
         const py::object& write_hybrid) {
        if (!h.file.has_design) throw InputError({h.hybrid_name, 0}, "no 'optimize:' section: what to design (docs/optimization.md)");
        GaitDesign design = h.file.design;
        if (!intervals.is_none()) {
          const int n = count_argument(intervals, "intervals");
          if (n < 1) throw ArgumentError("intervals must be at least 1");
          for (GaitPhase& p : design.problem.phases) p.intervals = n;
        }
        if (!max_iterations.is_none()) design.solver.max_iterations = count_argument(max_iterations, "max_iterations");
        GaitProgram program(design.problem);
        GaitGuess guess = design.guess;
        if (!warm_start.is_none()) {
          // a previous result's phases: (duration, t, q, qd, u) with one row per node
          guess.phases.clear();
          for (const py::handle item : warm_start.cast<py::list>()) {
            const py::dict p = item.cast<py::dict>();
            PhaseTrajectory t;
            t.duration = p["duration"].cast<double>();
            t.t = p["t"].cast<Eigen::VectorXd>();
            t.q = p["q"].cast<Eigen::MatrixXd>().transpose();
            t.qd = p["qd"].cast<Eigen::MatrixXd>().transpose();
            t.u = p["u"].cast<Eigen::MatrixXd>().transpose();
            guess.phases.push_back(t);
          }
        } else if (!design.has_guess) {
          throw ArgumentError("the problem has no guess (optimize: guess: {start, end}): give warm_start");
        }
        const Eigen::VectorXd z0 = program.initial_point(guess);
        GaitSolution g;
        {
          const py::gil_scoped_release release;
          g = solve_gait(program, z0, design.solver);
        }
        py::dict d = optimum_dict(h.file.system, program, g);
        d["hybrid_file"] = "";
        if (!write_hybrid.is_none() && g.converged) {
          const std::string path = write_hybrid.cast<std::string>();
          if (!has_extension(path, ".yaml")) throw ArgumentError("write_hybrid names a hybrid system file: a .yaml path, not '" + path + "'");
          const std::string text = hzd_hybrid_yaml(h.file, program, g, path);
          write_whole(path, text);
          d["hybrid_file"] = path;
        }
        return d;
      },
      py::arg("system"), py::arg("warm_start"), py::arg("intervals"), py::arg("max_iterations"), py::arg("write_hybrid"));
}

}  // namespace eom::python
