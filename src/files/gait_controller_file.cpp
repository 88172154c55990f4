#include "eom/files/gait_controller_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <Eigen/QR>
#include <fmt/format.h>

#include "eom/algorithm/impact.hpp"
#include "eom/core/check.hpp"

namespace eom {
namespace {

std::string num(double v) { return fmt::format("{:.17g}", v); }

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index k = 0; k < v.size(); ++k) s += (k ? ", " : "") + num(v[k]);
  return s + "]";
}

// input j's actuated quantity B^T q as an expression of the coordinates (the
// model's `actuated:` without its constant, which the coefficients absorb)
std::string output_expression(const Model& m, int j) {
  std::string s;
  for (int k = 0; k < m.nq; ++k) {
    const double c = m.input_matrix(k, j);
    if (c == 0) continue;
    const std::string& name = m.coordinate_name[static_cast<std::size_t>(k)];
    const std::string mag = std::abs(c) == 1 ? name : fmt::format("{}*{}", num(std::abs(c)), name);
    s += s.empty() ? (c < 0 ? "-" + mag : mag) : (c < 0 ? " - " : " + ") + mag;
  }
  return s.empty() ? "0" : s;
}

std::string contact_list(const Model& m, ContactSet set) {
  std::string s = "[";
  bool first = true;
  for (int c = 0; c < m.ncontact; ++c) {
    if (!set.contains(c)) continue;
    s += (first ? "" : ", ") + m.contact_name[static_cast<std::size_t>(c)];
    first = false;
  }
  return s + "]";
}

// Bezier coefficients of B^T q over a phase's nodes: the first and last
// interpolate the phase's ends (so that the controller's step ends where the
// optimum's does, on the guard), the others by least squares
Eigen::MatrixXd fit(const Model& m, const PhaseTrajectory& t, const Eigen::VectorXd& theta, int degree) {
  const Eigen::Index K = t.q.cols();
  const double span = theta[K - 1] - theta[0];
  const Eigen::MatrixXd Y = (m.input_matrix.transpose() * t.q).transpose();  // K x nu
  Eigen::MatrixXd alpha(m.nu, degree + 1);
  alpha.col(0) = Y.row(0).transpose(), alpha.col(degree) = Y.row(K - 1).transpose();
  if (degree < 2) return alpha;
  Eigen::MatrixXd A(K, degree - 1), R(K, m.nu);
  std::vector<double> b(static_cast<std::size_t>(degree + 1));
  for (Eigen::Index k = 0; k < K; ++k) {
    bezier_basis(degree, (theta[k] - theta[0]) / span, b.data(), nullptr);
    for (int j = 1; j < degree; ++j) A(k, j - 1) = b[static_cast<std::size_t>(j)];
    R.row(k) = Y.row(k) - b[0] * alpha.col(0).transpose() - b[static_cast<std::size_t>(degree)] * alpha.col(degree).transpose();
  }
  alpha.middleCols(1, degree - 1) = A.colPivHouseholderQr().solve(R).transpose();
  return alpha;
}

}  // namespace

std::string hzd_hybrid_yaml(const HybridFile& source, const GaitProgram& program, const GaitSolution& solution,
                            const std::string& output_path, const HzdGains& gains) {
  const GaitProblem& problem = program.problem();
  const HybridSystem& s = problem.system;
  const Model& m = s.model;
  if (solution.phases.size() != problem.phases.size()) throw ArgumentError("write-hybrid: the solution does not fit the problem");
  namespace fs = std::filesystem;
  const fs::path out_dir = fs::absolute(fs::path(output_path)).parent_path();
  const std::string model = fs::relative(fs::absolute(fs::path(source.model_file)), out_dir).generic_string();
  std::ostringstream y;
  y << fmt::format("# The gait eom optimize found for {} ({}): cost {}, {} iterations.\n", m.name, source.file, num(solution.cost),
                   solution.iterations);
  y << "# Its HZD controller holds the actuated quantities on Bezier polynomials of the phase:\n";
  y << "#   eom gait " << output_path << "\n";
  y << "name: " << (m.name.empty() ? "optimised" : m.name) << "_gait\n";
  y << "model: " << model << "\n";
  y << source.robot_yaml;  // the base, contacts and relabel map the source gave its model
  if (!source.model_parameters.empty()) {
    y << "parameters:";
    const char* sep = " {";
    for (const auto& [name, value] : source.model_parameters) {
      y << sep << name << ": " << num(value);
      sep = ", ";
    }
    y << "}\n";
  }
  // the ground as Ground::sloped wrote it: up turned towards +x by the slope, through height * up
  const Vec3<double> up = ground_normal(m);
  const double slope = std::atan2(s.ground.normal.dot(Eigen::Vector3d::UnitX()), s.ground.normal.dot(up));
  y << "ground: {slope: " << num(slope) << ", height: " << num(s.ground.point.dot(up));
  if (std::isfinite(s.ground.friction)) y << ", friction: " << num(s.ground.friction);
  y << "}\n";
  // the source's penetration allowance (a kneeless walker's scuff), the other checks at their defaults
  if (s.checks.penetration_tolerance != PhysicalChecks{}.penetration_tolerance)
    y << "checks:\n  penetration: {tolerance: " << num(s.checks.penetration_tolerance) << "}\n";
  double limit = 0;
  for (Eigen::Index k = 0; k < problem.u_upper.size(); ++k) limit = std::max({limit, std::abs(problem.u_upper[k]), std::abs(problem.u_lower[k])});
  y << "domains:\n";
  std::vector<int> written;
  for (std::size_t p = 0; p < problem.phases.size(); ++p) {
    const GaitPhase& ph = problem.phases[p];
    if (std::find(written.begin(), written.end(), ph.domain) != written.end()) continue;  // a domain visited twice keeps its first controller
    written.push_back(ph.domain);
    const Domain& d = s.domains[static_cast<std::size_t>(ph.domain)];
    if (ph.hzd_phase_text.empty()) {
      throw ArgumentError("write-hybrid: domain '" + d.name + "' has no HZD phase: give its phase hzd: {phase: theta(q)}");
    }
    const PhaseTrajectory& t = solution.phases[p];
    y << "  - name: " << d.name << "\n";
    y << "    contacts: " << contact_list(m, d.contacts) << "\n";
    y << "    controller:\n      type: hzd\n";
    y << "      phase: \"" << ph.hzd_phase_text << "\"\n";
    y << "      outputs:\n";
    for (int j = 0; j < m.nu; ++j) y << "        - \"" << output_expression(m, j) << "\"\n";
    y << "      desired:\n        bezier:\n";
    Eigen::MatrixXd alpha;
    if (ph.hzd_degree >= 0) {
      alpha = t.alpha;
      y << "          phase: [" << num(t.theta_plus) << ", " << num(t.theta_minus) << "]   # theta+ and theta-: the optimiser's\n";
    } else {
      Eigen::VectorXd theta(t.q.cols()), out(ph.hzd_phase.num_outputs()), work(ph.hzd_phase.workspace_size());
      for (Eigen::Index k = 0; k < t.q.cols(); ++k) {
        ph.hzd_phase.evaluate(t.q.col(k).data(), out.data(), work.data());
        theta[k] = out[0];
      }
      alpha = fit(m, t, theta, ph.hzd_fit_degree);
      y << "          phase: " << num(theta[theta.size() - 1]) << "   # theta-; theta+ follows from the impact\n";
      y << "          impact_invariant: true   # alpha_0, alpha_1 below are recomputed\n";
    }
    y << "          alpha:\n";
    for (Eigen::Index j = 0; j < alpha.rows(); ++j) y << "            - " << list(alpha.row(j).transpose()) << "\n";
    y << "      kp: " << num(gains.kp) << "\n      kd: " << num(gains.kd) << "\n      epsilon: " << num(gains.epsilon) << "\n";
    if (limit > 0 && std::isfinite(limit)) y << "      torque_limit: " << num(limit) << "\n";
  }
  y << "transitions:\n";
  for (std::size_t p = 0; p < problem.phases.size(); ++p) {
    const Transition& tr = s.transitions[static_cast<std::size_t>(problem.phases[p].transition)];
    y << "  - from: " << s.domains[static_cast<std::size_t>(tr.from)].name << "\n";
    y << "    to: " << s.domains[static_cast<std::size_t>(tr.to)].name << "\n";
    y << "    guard: {contact: " << m.contact_name[static_cast<std::size_t>(striking_contact(m, tr))];
    if (tr.ignore_before > 0) y << ", after: " << num(tr.ignore_before);
    if (std::isfinite(tr.min_step)) y << ", min_step: " << num(tr.min_step);
    y << "}\n";
    y << "    reset: {impact: " << contact_list(m, tr.arriving) << ", release: " << contact_list(m, tr.releasing)
      << ", relabel: " << (tr.relabel ? "true" : "false");
    if (tr.restitution != 0) y << ", restitution: " << num(tr.restitution);
    y << "}\n";
  }
  const PhaseTrajectory& first = solution.phases.front();
  y << "# the optimal gait's first state, just after the impact\n";
  y << "initial:\n  domain: " << s.domains[static_cast<std::size_t>(problem.phases.front().domain)].name << "\n";
  y << "  q: " << list(first.q.col(0)) << "\n  qd: " << list(first.qd.col(0)) << "\n";
  y << "# its first step, which eom gait compares with the orbit it finds\n";
  y << "optimum: {period: " << num(first.duration) << ", intervals: " << problem.phases.front().intervals
    << ", fitted: " << (problem.phases.front().hzd_degree >= 0 ? "false" : "true") << "}\n";
  return y.str();
}

}  // namespace eom
