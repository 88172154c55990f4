#include "eom/codegen/codegen.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include <fmt/format.h>

#include "eom/algorithm/derivatives.hpp"
#include "eom/codegen/local_frame_algorithms.hpp"
#include "eom/codegen/traced.hpp"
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

template <int R, int C>
Eigen::Matrix<Traced, R, C> traced(const Eigen::Matrix<double, R, C>& m) {
  Eigen::Matrix<Traced, R, C> out(m.rows(), m.cols());
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out(r, c) = Traced(snap(m(r, c)));
  }
  return out;
}

// the model with every number a constant of the current graph
ModelTpl<Traced> traced_model(const Model& m) {
  ModelTpl<Traced> t;
  t.nq = m.nq, t.nv = m.nv, t.nu = m.nu, t.nlink = m.nlink;
  t.link_name = m.link_name;
  t.link_parent = m.link_parent;
  t.joint_type = m.joint_type;
  t.joint_q_index = m.joint_q_index;
  t.joint_v_index = m.joint_v_index;
  for (int i = 0; i < m.nlink; ++i) {
    t.joint_placement.push_back({traced(m.joint_placement[i].R), traced(m.joint_placement[i].p)});
    t.joint_axis.push_back(traced(m.joint_axis[i]));
    t.link_mass.push_back(Traced(m.link_mass[i]));
    t.link_com.push_back(traced(m.link_com[i]));
    t.link_inertia.push_back(traced(m.link_inertia[i]));
  }
  t.gravity = traced(m.gravity);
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
    }
    ++operations;
    out += fmt::format("  const double t{} = {};\n", id, rhs);
  }
  for (const auto& [target, id] : outputs) out += fmt::format("  {} = {};\n", target, operand(id));
  if (count) *count = operations;
  return out;
}

}  // namespace

std::string generate_dynamics_header(const Model& full, const std::string& name, GeneratedCodeStats* stats,
                                     bool derivatives) {
  const Model model = lump_fixed_links(full);
  const int nq = model.nq, nv = model.nv;
  GeneratedCodeStats counts;

  // one traced run per function, each in its own graph
  const auto trace = [&](const std::function<std::vector<std::pair<std::string, int>>(const ModelTpl<Traced>&)>& run,
                         int* count) {
    ExpressionGraph graph;
    const GraphScope scope(graph);
    const ModelTpl<Traced> m = traced_model(model);
    return function_body(graph, run(m), count);
  };
  const auto vector_outputs = [&](const char* name_, const VecX<Traced>& x) {
    std::vector<std::pair<std::string, int>> out;
    for (int k = 0; k < x.size(); ++k) out.push_back({fmt::format("{}[{}]", name_, k), x[k].id()});
    return out;
  };
  const std::string D = trace(
      [&](const ModelTpl<Traced>& m) {
        const MatX<Traced> M = local::mass_matrix(m, inputs("q", nq));
        std::vector<std::pair<std::string, int>> out;
        for (int c = 0; c < nv; ++c) {
          for (int r = 0; r < nv; ++r) out.push_back({fmt::format("D[{}]", r + nv * c), M(r, c).id()});
        }
        return out;
      },
      &counts.mass_matrix);
  const std::string Cqd = trace(
      [&](const ModelTpl<Traced>& m) {
        return vector_outputs("Cqd", local::inverse_dynamics(m, inputs("q", nq), inputs("v", nv), nullptr, false));
      },
      &counts.coriolis_vector);
  const std::string G = trace(
      [&](const ModelTpl<Traced>& m) {
        const VecX<Traced> zero = VecX<Traced>::Constant(nv, Traced(0.0));
        return vector_outputs("G", local::inverse_dynamics(m, inputs("q", nq), zero, nullptr, true));
      },
      &counts.gravity);
  const std::string tau = trace(
      [&](const ModelTpl<Traced>& m) {
        const VecX<Traced> a = inputs("a", nv);
        return vector_outputs("tau", local::inverse_dynamics(m, inputs("q", nq), inputs("v", nv), &a, true));
      },
      &counts.inverse_dynamics);
  // the partials: the library's world-frame sweep itself, traced (see traced_instances.cpp)
  const std::string dtau = !derivatives ? std::string() : trace(
      [&](const ModelTpl<Traced>& m) {
        DataTpl<Traced> data(m);
        const VecX<Traced> q = inputs("q", nq), v = inputs("v", nv), a = inputs("a", nv);
        compute_inverse_dynamics_derivatives(m, data, VecRef<Traced>(q), VecRef<Traced>(v), VecRef<Traced>(a));
        std::vector<std::pair<std::string, int>> out;
        for (int c = 0; c < nv; ++c) {
          for (int r = 0; r < nv; ++r) {
            out.push_back({fmt::format("dtau_dq[{}]", r + nv * c), data.dtau_dq(r, c).id()});
            out.push_back({fmt::format("dtau_dv[{}]", r + nv * c), data.dtau_dv(r, c).id()});
          }
        }
        return out;
      },
      &counts.inverse_dynamics_derivatives);
  if (stats) *stats = counts;

  std::string coordinates, velocities;
  for (const auto& c : model.coordinate_name) coordinates += (coordinates.empty() ? "" : " ") + c;
  for (const auto& c : model.velocity_name) velocities += (velocities.empty() ? "" : " ") + c;
  std::ostringstream h;
  h << "// Generated by `eom codegen` for the model '" << full.name << "': its equations of motion\n"
    << "// D(q) a + C(q, v) v + G(q) = tau as straight-line code. Do not edit; regenerate.\n"
    << "// Coordinates q (" << nq << "): " << coordinates << "\n"
    << "// Velocities  v (" << nv << "): " << velocities << "\n"
    << "// Units SI; D is column major; a free joint's quaternion (x y z w) must be unit.\n"
    << "// Operations: D " << counts.mass_matrix << ", C v " << counts.coriolis_vector << ", G " << counts.gravity
    << ", inverse dynamics " << counts.inverse_dynamics
    << (derivatives ? ", its partials " + std::to_string(counts.inverse_dynamics_derivatives) : std::string()) << ".\n"
    << "#pragma once\n\n#include <cmath>\n\n#include <Eigen/Core>\n\n"
    << "namespace eom_generated::" << name << " {\n\n"
    << "inline constexpr int nq = " << nq << ";\ninline constexpr int nv = " << nv << ";\n\n"
    << "/// The mass matrix D(q), nv x nv, column major.\n"
    << "inline void mass_matrix(const double* q, double* D) {\n" << D << "}\n\n"
    << "/// C(q, v) v, the Coriolis and centrifugal forces.\n"
    << "inline void coriolis_vector(const double* q, const double* v, double* Cqd) {\n" << Cqd << "}\n\n"
    << "/// G(q), the gravity forces.\n"
    << "inline void gravity(const double* q, double* G) {\n" << G << "}\n\n"
    << "/// tau = D(q) a + C(q, v) v + G(q), by recursive Newton-Euler.\n"
    << "inline void inverse_dynamics(const double* q, const double* v, const double* a, double* tau) {\n" << tau
    << "}\n\n"
    << (derivatives ? "/// d tau / d q and d tau / d v (nv x nv each, column major; d tau / d a is D). Column k of d tau / d q is\n"
                      "/// the derivative along integrate()'s k-th tangent direction (a free joint: its body-frame twist).\n"
                      "inline void inverse_dynamics_derivatives(const double* q, const double* v, const double* a, double* dtau_dq,\n"
                      "                                         double* dtau_dv) {\n" + dtau + "}\n\n"
                    : std::string())
    << "using Configuration = Eigen::Matrix<double, nq, 1>;\n"
    << "using Vector = Eigen::Matrix<double, nv, 1>;\n"
    << "using Matrix = Eigen::Matrix<double, nv, nv>;\n\n"
    << "inline Matrix mass_matrix(const Configuration& q) {\n  Matrix D;\n  mass_matrix(q.data(), D.data());\n  return D;\n}\n"
    << "inline Vector coriolis_vector(const Configuration& q, const Vector& v) {\n  Vector c;\n"
    << "  coriolis_vector(q.data(), v.data(), c.data());\n  return c;\n}\n"
    << "inline Vector gravity(const Configuration& q) {\n  Vector g;\n  gravity(q.data(), g.data());\n  return g;\n}\n"
    << "inline Vector inverse_dynamics(const Configuration& q, const Vector& v, const Vector& a) {\n  Vector tau;\n"
    << "  inverse_dynamics(q.data(), v.data(), a.data(), tau.data());\n  return tau;\n}\n"
    << (derivatives
            ? "inline void inverse_dynamics_derivatives(const Configuration& q, const Vector& v, const Vector& a, Matrix& dtau_dq,\n"
              "                                         Matrix& dtau_dv) {\n"
              "  inverse_dynamics_derivatives(q.data(), v.data(), a.data(), dtau_dq.data(), dtau_dv.data());\n}\n"
            : "")
    << "\n"
    << "}  // namespace eom_generated::" << name << "\n";
  return h.str();
}

}  // namespace eom
