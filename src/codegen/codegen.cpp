#include "eom/codegen/codegen.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/detail/contact_solve_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_factor_impl.hpp"
#include "eom/algorithm/local_frame_algorithms.hpp"
#include "eom/codegen/traced.hpp"
#include "eom/core/error.hpp"
#include "eom/model/lump_fixed_links.hpp"

namespace eom {
namespace {

using Op = ExpressionGraph::Op;

// round-off of exact values (cos(pi/2) = 6e-17) becomes the exact value
double snap(double x) {
  for (double exact : {0.0, 1.0, -1.0}) {
    if (std::abs(x - exact) < 1e-14) return exact;
  }
  return x;
}

// the model with every number a constant of the current graph (round-off of
// exact values snapped; the masses as they are)
ModelTpl<Traced> traced_model(const Model& m) {
  ModelTpl<Traced> t = m.cast<Traced>([](double x) { return Traced(snap(x)); });
  for (int i = 0; i < m.nlink; ++i) t.link_mass[static_cast<std::size_t>(i)] = Traced(m.link_mass[static_cast<std::size_t>(i)]);
  return t;
}

VecX<Traced> inputs(const char* name, int n) {
  VecX<Traced> x(n);
  for (int k = 0; k < n; ++k) x[k] = Traced::input(fmt::format("{}[{}]", name, k));
  return x;
}

// prints the graph's operations that the outputs need, in evaluation order
std::string function_body(const ExpressionGraph& g, const std::vector<std::pair<std::string, int>>& outputs, int* count) {
  const auto& nodes = g.nodes();
  std::vector<char> live(nodes.size(), 0);
  std::vector<int> stack;
  for (const auto& o : outputs) stack.push_back(o.second);
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (live[id]) continue;
    live[id] = 1;
    if (nodes[id].a >= 0) stack.push_back(nodes[id].a);
    if (nodes[id].b >= 0) stack.push_back(nodes[id].b);
  }
  const auto operand = [&](int id) {
    const auto& n = nodes[id];
    if (n.op == Op::kConstant) return n.value < 0 ? fmt::format("({:.17g})", n.value) : fmt::format("{:.17g}", n.value);
    if (n.op == Op::kInput) return g.input_names()[n.input];
    return fmt::format("t{}", id);
  };
  std::string out;
  int operations = 0;
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    if (!live[id]) continue;
    const auto& n = nodes[id];
    std::string rhs;
    switch (n.op) {
      case Op::kConstant:
      case Op::kInput: continue;
      case Op::kAdd: rhs = operand(n.a) + " + " + operand(n.b); break;
      case Op::kSub: rhs = operand(n.a) + " - " + operand(n.b); break;
      case Op::kMul: rhs = operand(n.a) + " * " + operand(n.b); break;
      case Op::kDiv: rhs = operand(n.a) + " / " + operand(n.b); break;
      case Op::kNeg: rhs = "-" + operand(n.a); break;
      case Op::kSin: rhs = "std::sin(" + operand(n.a) + ")"; break;
      case Op::kCos: rhs = "std::cos(" + operand(n.a) + ")"; break;
      case Op::kSqrt: rhs = "std::sqrt(" + operand(n.a) + ")"; break;
    }
    ++operations;
    out += fmt::format("  const double t{} = {};\n", id, rhs);
  }
  for (const auto& [target, id] : outputs) out += fmt::format("  {} = {};\n", target, operand(id));
  if (count) *count = operations;
  return out;
}

// the functions that hold contacts
bool needs_contacts(const std::string& f) { return f.rfind("constrained", 0) == 0 || f.rfind("impact", 0) == 0; }

}  // namespace

const std::vector<std::string>& generated_function_names() {
  static const std::vector<std::string> names = {
      "mass_matrix",      "coriolis_vector",  "gravity", "inverse_dynamics", "forward_dynamics", "constrained_dynamics",
      "impact",           "inverse_dynamics_derivatives",  "forward_dynamics_derivatives",
      "constrained_dynamics_derivatives", "impact_derivatives"};
  return names;
}

std::string codegen_selection_error(const std::vector<std::string>& only, bool with_contacts) {
  const std::vector<std::string>& known = generated_function_names();
  for (const std::string& f : only) {
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      return fmt::format("unknown function '{}'{}; the functions are {}", f, did_you_mean(f, known), fmt::join(known, ", "));
    }
    if (needs_contacts(f) && !with_contacts) return f + " needs --contact: the contacts it holds";
  }
  return "";
}

std::string generate_dynamics_header(const Model& full, const std::string& name, GeneratedCodeStats* stats,
                                     bool derivatives, const std::vector<std::string>& only) {
  CodegenOptions options;
  options.derivatives = derivatives;
  options.only = only;
  return generate_dynamics_header(full, name, options, stats);
}

std::string generate_dynamics_header(const Model& full, const std::string& name, const CodegenOptions& options,
                                     GeneratedCodeStats* stats) {
  const bool derivatives = options.derivatives;
  const std::vector<std::string>& only = options.only;
  const std::string wrong = codegen_selection_error(only, !options.contacts.empty());
  if (!wrong.empty()) throw ArgumentError("generate_dynamics_header: " + wrong);
  // all of them (the partials with `derivatives`, the contacts' with `contacts`), or those in `only`
  const auto wanted = [&](const std::string& f) {
    if (!only.empty()) return std::find(only.begin(), only.end(), f) != only.end();
    if (needs_contacts(f) && options.contacts.empty()) return false;
    return derivatives || f.find("_derivatives") == std::string::npos;
  };
  const Model model = lump_fixed_links(full);
  const ContactSet held = model.contacts(options.contacts);
  const int nrow = detail::active_rows(model, held);  // the held contacts' rows, in the model's order
  if (!(options.restitution >= 0 && options.restitution <= 1)) {
    throw ArgumentError("generate_dynamics_header: restitution must be in [0, 1], got " + std::to_string(options.restitution));
  }
  const int nq = model.nq, nv = model.nv;
  GeneratedCodeStats counts;
  counts.contact_rows = nrow;

  // one traced run per function, each in its own graph
  using Outputs = std::vector<std::pair<std::string, int>>;
  const auto trace = [&](const std::function<Outputs(const ModelTpl<Traced>&)>& run, int* count) {
    ExpressionGraph graph;
    const GraphScope scope(graph);
    const ModelTpl<Traced> m = traced_model(model);
    return function_body(graph, run(m), count);
  };
  const auto vector_outputs = [&](const char* name_, const VecX<Traced>& x, Outputs out = {}) {
    for (int k = 0; k < x.size(); ++k) out.push_back({fmt::format("{}[{}]", name_, k), x[k].id()});
    return out;
  };
  // nv x nv matrices, column major, interleaved
  const auto matrix_outputs = [&](std::vector<std::pair<const char*, const MatX<Traced>*>> matrices, Outputs out = {}) {
    for (int c = 0; c < nv; ++c) {
      for (int r = 0; r < nv; ++r) {
        for (const auto& [label, M] : matrices) out.push_back({fmt::format("{}[{}]", label, r + nv * c), (*M)(r, c).id()});
      }
    }
    return out;
  };
  // the held rows of ncontact_row-row matrices (or vectors): nrow x nv, column major
  const auto held_row_outputs = [&](const DataTpl<Traced>& data, std::vector<std::pair<const char*, const MatX<Traced>*>> matrices,
                                    Outputs out = {}) {
    for (const auto& [label, M] : matrices) {
      for (Eigen::Index c = 0; c < M->cols(); ++c) {
        for (int a = 0; a < nrow; ++a) {
          out.push_back({fmt::format("{}[{}]", label, a + nrow * c), (*M)(data.active_row[static_cast<std::size_t>(a)], c).id()});
        }
      }
    }
    return out;
  };

  // each function: its name, its doc comment, its raw-array signature, its body; then its Eigen overload
  struct Function {
    std::string name, doc, signature, body, overload;
  };
  std::vector<Function> functions;
  const auto add = [&](const std::string& f, int* count, const std::function<Outputs(const ModelTpl<Traced>&)>& run,
                       std::string doc, std::string signature, std::string overload) {
    if (!wanted(f)) return;
    counts.functions.push_back(f);
    functions.push_back({f, std::move(doc), std::move(signature), trace(run, count), std::move(overload)});
  };
  add("mass_matrix", &counts.mass_matrix,
      [&](const ModelTpl<Traced>& m) {
        const MatX<Traced> M = local::mass_matrix(m, inputs("q", nq));
        return matrix_outputs({{"D", &M}});
      },
      "/// The mass matrix D(q), nv x nv, column major.\n", "mass_matrix(const double* q, double* D)",
      "inline Matrix mass_matrix(const Configuration& q) {\n  Matrix D;\n  mass_matrix(q.data(), D.data());\n  return D;\n}\n");
  add("coriolis_vector", &counts.coriolis_vector,
      [&](const ModelTpl<Traced>& m) {
        return vector_outputs("Cqd", local::inverse_dynamics(m, inputs("q", nq), inputs("v", nv), nullptr, false));
      },
      "/// C(q, v) v, the Coriolis and centrifugal forces.\n",
      "coriolis_vector(const double* q, const double* v, double* Cqd)",
      "inline Vector coriolis_vector(const Configuration& q, const Vector& v) {\n  Vector c;\n"
      "  coriolis_vector(q.data(), v.data(), c.data());\n  return c;\n}\n");
  add("gravity", &counts.gravity,
      [&](const ModelTpl<Traced>& m) {
        const VecX<Traced> zero = VecX<Traced>::Constant(nv, Traced(0.0));
        return vector_outputs("G", local::inverse_dynamics(m, inputs("q", nq), zero, nullptr, true));
      },
      "/// G(q), the gravity forces.\n", "gravity(const double* q, double* G)",
      "inline Vector gravity(const Configuration& q) {\n  Vector g;\n  gravity(q.data(), g.data());\n  return g;\n}\n");
  add("inverse_dynamics", &counts.inverse_dynamics,
      [&](const ModelTpl<Traced>& m) {
        const VecX<Traced> a = inputs("a", nv);
        return vector_outputs("tau", local::inverse_dynamics(m, inputs("q", nq), inputs("v", nv), &a, true));
      },
      "/// tau = D(q) a + C(q, v) v + G(q), by recursive Newton-Euler.\n",
      "inverse_dynamics(const double* q, const double* v, const double* a, double* tau)",
      "inline Vector inverse_dynamics(const Configuration& q, const Vector& v, const Vector& a) {\n  Vector tau;\n"
      "  inverse_dynamics(q.data(), v.data(), a.data(), tau.data());\n  return tau;\n}\n");
  // qdd = D^-1 (tau - C v - G): the local-frame D and C v + G above, then the
  // library's factor of D along the tree and its two sparse solves, traced
  add("forward_dynamics", &counts.forward_dynamics,
      [&](const ModelTpl<Traced>& m) {
        const VecX<Traced> q = inputs("q", nq);
        DataTpl<Traced> data(m);
        data.D = local::mass_matrix(m, q);
        detail::factor_mass_matrix("forward_dynamics", m, data);
        VecX<Traced> x = inputs("tau", nv) - local::inverse_dynamics(m, q, inputs("v", nv), nullptr, true);
        detail::solve_mass_matrix(data, x);
        return vector_outputs("qdd", x);
      },
      "/// qdd = D(q)^-1 (tau - C(q, v) v - G(q)), by the factor of D along the tree. D must be positive\n"
      "/// definite (every joint moves some mass): the code does not check (the library's functions do).\n",
      "forward_dynamics(const double* q, const double* v, const double* tau, double* qdd)",
      "inline Vector forward_dynamics(const Configuration& q, const Vector& v, const Vector& tau) {\n  Vector qdd;\n"
      "  forward_dynamics(q.data(), v.data(), tau.data(), qdd.data());\n  return qdd;\n}\n");
  // with contacts held: the library's KKT solves traced (an unpivoted Cholesky of J D^-1 J^T)
  const std::string rows_doc = fmt::format("the {} rows of the held contacts ({}), in the model's order", nrow,
                                           fmt::join(options.contacts, ", "));
  add("constrained_dynamics", &counts.constrained_dynamics,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v", nv), tau = inputs("tau", nv);
        compute_constrained_dynamics_tau(m, data, VecRef<Traced>(q), VecRef<Traced>(v), VecRef<Traced>(tau), held);
        const MatX<Traced> force = data.contact_force;
        return held_row_outputs(data, {{"lambda", &force}}, vector_outputs("qdd", data.qdd));
      },
      "/// qdd and the contact forces lambda (N, " + rows_doc + ") with those contacts held:\n"
      "/// D qdd + C v + G = tau + J^T lambda, J qdd + dJ/dt v = 0. Their Jacobian must have full rank (unchecked).\n",
      "constrained_dynamics(const double* q, const double* v, const double* tau, double* qdd, double* lambda)",
      "inline void constrained_dynamics(const Configuration& q, const Vector& v, const Vector& tau, Vector& qdd, ContactVector& lambda) {\n"
      "  constrained_dynamics(q.data(), v.data(), tau.data(), qdd.data(), lambda.data());\n}\n");
  add("impact", &counts.impact,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v_minus", nv);
        compute_impact(m, data, VecRef<Traced>(q), VecRef<Traced>(v), held, {options.restitution});
        const MatX<Traced> impulse = data.contact_impulse;
        return held_row_outputs(data, {{"impulse", &impulse}}, vector_outputs("v_plus", data.qd_plus));
      },
      fmt::format("/// The impact map with those contacts closing and held: v_plus and the impulse (N s, {}),\n"
                  "/// restitution {}. Full rank as above.\n", rows_doc, options.restitution),
      "impact(const double* q, const double* v_minus, double* v_plus, double* impulse)",
      "inline void impact(const Configuration& q, const Vector& v_minus, Vector& v_plus, ContactVector& impulse) {\n"
      "  impact(q.data(), v_minus.data(), v_plus.data(), impulse.data());\n}\n");
  // the partials: the library's world-frame sweeps themselves, traced (see traced_instances.cpp)
  add("inverse_dynamics_derivatives", &counts.inverse_dynamics_derivatives,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v", nv), a = inputs("a", nv);
        compute_inverse_dynamics_derivatives(m, data, VecRef<Traced>(q), VecRef<Traced>(v), VecRef<Traced>(a));
        return matrix_outputs({{"dtau_dq", &data.dtau_dq}, {"dtau_dv", &data.dtau_dv}});
      },
      "/// d tau / d q and d tau / d v (nv x nv each, column major; d tau / d a is D). Column k of d tau / d q is\n"
      "/// the derivative along integrate()'s k-th tangent direction (a free joint: its body-frame twist).\n",
      "inverse_dynamics_derivatives(const double* q, const double* v, const double* a, double* dtau_dq,\n"
      "                                         double* dtau_dv)",
      "inline void inverse_dynamics_derivatives(const Configuration& q, const Vector& v, const Vector& a, Matrix& dtau_dq,\n"
      "                                         Matrix& dtau_dv) {\n"
      "  inverse_dynamics_derivatives(q.data(), v.data(), a.data(), dtau_dq.data(), dtau_dv.data());\n}\n");
  add("forward_dynamics_derivatives", &counts.forward_dynamics_derivatives,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v", nv), tau = inputs("tau", nv);
        compute_forward_dynamics_derivatives(m, data, VecRef<Traced>(q), VecRef<Traced>(v), VecRef<Traced>(tau));
        return matrix_outputs({{"dqdd_dq", &data.dqdd_dq}, {"dqdd_dv", &data.dqdd_dv}, {"dqdd_dtau", &data.dqdd_dtau}},
                              vector_outputs("qdd", data.qdd));
      },
      "/// qdd and its partials d qdd / d q, d qdd / d v, d qdd / d tau = D^-1 (nv x nv each, column major; d q\n"
      "/// along integrate()'s tangents, as inverse_dynamics_derivatives). D positive definite, as above.\n",
      "forward_dynamics_derivatives(const double* q, const double* v, const double* tau, double* qdd,\n"
      "                                         double* dqdd_dq, double* dqdd_dv, double* dqdd_dtau)",
      "inline void forward_dynamics_derivatives(const Configuration& q, const Vector& v, const Vector& tau, Vector& qdd,\n"
      "                                         Matrix& dqdd_dq, Matrix& dqdd_dv, Matrix& dqdd_dtau) {\n"
      "  forward_dynamics_derivatives(q.data(), v.data(), tau.data(), qdd.data(), dqdd_dq.data(), dqdd_dv.data(),\n"
      "                               dqdd_dtau.data());\n}\n");
  add("constrained_dynamics_derivatives", &counts.constrained_dynamics_derivatives,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v", nv), tau = inputs("tau", nv);
        compute_constrained_dynamics_derivatives(m, data, VecRef<Traced>(q), VecRef<Traced>(v), VecRef<Traced>(tau), held);
        const MatX<Traced> force = data.contact_force;
        Outputs out = held_row_outputs(data, {{"lambda", &force}}, vector_outputs("qdd", data.qdd));
        out = matrix_outputs({{"dqdd_dq", &data.dqdd_dq}, {"dqdd_dv", &data.dqdd_dv}, {"dqdd_dtau", &data.dqdd_dtau}}, out);
        return held_row_outputs(
            data, {{"dlambda_dq", &data.dlambda_dq}, {"dlambda_dv", &data.dlambda_dv}, {"dlambda_dtau", &data.dlambda_dtau}}, out);
      },
      "/// constrained_dynamics and its partials: d qdd / d (q, v, tau) (nv x nv each) and d lambda / d (q, v, tau)\n"
      "/// (ncontact_row x nv each), column major, d q along integrate()'s tangents. Full rank as above.\n",
      "constrained_dynamics_derivatives(const double* q, const double* v, const double* tau, double* qdd,\n"
      "                                             double* lambda, double* dqdd_dq, double* dqdd_dv, double* dqdd_dtau,\n"
      "                                             double* dlambda_dq, double* dlambda_dv, double* dlambda_dtau)",
      "");
  add("impact_derivatives", &counts.impact_derivatives,
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v_minus", nv);
        compute_impact_derivatives(m, data, VecRef<Traced>(q), VecRef<Traced>(v), held, {options.restitution});
        return matrix_outputs({{"dv_plus_dq", &data.dqd_plus_dq}, {"dv_plus_dv_minus", &data.dqd_plus_dqd_minus}},
                              vector_outputs("v_plus", data.qd_plus));
      },
      "/// impact's v_plus and its partials d v_plus / d q and d v_plus / d v_minus (nv x nv each, column major,\n"
      "/// d q along integrate()'s tangents). Full rank as above.\n",
      "impact_derivatives(const double* q, const double* v_minus, double* v_plus, double* dv_plus_dq,\n"
      "                               double* dv_plus_dv_minus)",
      "");
  if (stats) *stats = counts;

  std::string coordinates, velocities, operations;
  for (const auto& c : model.coordinate_name) coordinates += (coordinates.empty() ? "" : " ") + c;
  for (const auto& c : model.velocity_name) velocities += (velocities.empty() ? "" : " ") + c;
  for (const Function& f : functions) {
    operations += fmt::format("{}{} {}", operations.empty() ? "" : ", ", f.name, counts.operations(f.name));
  }
  std::ostringstream h;
  h << "// Generated by `eom codegen` for the model '" << full.name << "': its equations of motion\n"
    << "// D(q) a + C(q, v) v + G(q) = tau as straight-line code. Do not edit; regenerate.\n"
    << "// Coordinates q (" << nq << "): " << coordinates << "\n"
    << "// Velocities  v (" << nv << "): " << velocities << "\n"
    << "// Units SI; D is column major; a free joint's quaternion (x y z w) must be unit.\n"
    << "// Operations: " << operations << ".\n"
    << "#pragma once\n\n#include <cmath>\n\n#include <Eigen/Core>\n\n"
    << "namespace eom_generated::" << name << " {\n\n"
    << "inline constexpr int nq = " << nq << ";\ninline constexpr int nv = " << nv << ";\n"
    << "inline constexpr int ncontact_row = " << nrow << ";  // the held contacts' rows (--contact)\n\n";
  for (const Function& f : functions) h << f.doc << "inline void " << f.signature << " {\n" << f.body << "}\n\n";
  h << "using Configuration = Eigen::Matrix<double, nq, 1>;\n"
    << "using Vector = Eigen::Matrix<double, nv, 1>;\n"
    << "using Matrix = Eigen::Matrix<double, nv, nv>;\n"
    << "using ContactVector = Eigen::Matrix<double, ncontact_row, 1>;\n\n";
  for (const Function& f : functions) h << f.overload;
  h << "\n}  // namespace eom_generated::" << name << "\n";
  return h.str();
}

int GeneratedCodeStats::operations(const std::string& function) const {
  if (function == "mass_matrix") return mass_matrix;
  if (function == "coriolis_vector") return coriolis_vector;
  if (function == "gravity") return gravity;
  if (function == "inverse_dynamics") return inverse_dynamics;
  if (function == "forward_dynamics") return forward_dynamics;
  if (function == "inverse_dynamics_derivatives") return inverse_dynamics_derivatives;
  if (function == "forward_dynamics_derivatives") return forward_dynamics_derivatives;
  if (function == "constrained_dynamics") return constrained_dynamics;
  if (function == "impact") return impact;
  if (function == "constrained_dynamics_derivatives") return constrained_dynamics_derivatives;
  if (function == "impact_derivatives") return impact_derivatives;
  return 0;
}

}  // namespace eom
