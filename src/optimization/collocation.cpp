#include "eom/optimization/collocation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "eom/algorithm/configuration.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/derivatives.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/core/check.hpp"

namespace eom {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a contact's stacked rows as a world 3-vector (planar contacts: x, y)
Eigen::Vector3d rows3(const Model& model, int c, const Eigen::VectorXd& rows) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const int row = model.contact_row[static_cast<std::size_t>(c)];
  for (int r = 0; r < contact_dim(model.contact_type[static_cast<std::size_t>(c)]); ++r) v[r] = rows[row + r];
  return v;
}

// dir . (contact c's rows of M): the derivative of dir . x_c when M holds dx/dz
Eigen::RowVectorXd along(const Model& model, int c, const Eigen::MatrixXd& M, const Eigen::Vector3d& dir) {
  Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(M.cols());
  const int row = model.contact_row[static_cast<std::size_t>(c)];
  for (int r = 0; r < contact_dim(model.contact_type[static_cast<std::size_t>(c)]); ++r) out += dir[r] * M.row(row + r);
  return out;
}

// the directions along the ground in which friction acts: one in a planar model, two in 3-D
std::vector<Eigen::Vector3d> tangents(const Model& model, int c, const Ground& ground) {
  std::vector<Eigen::Vector3d> t{ground.forward()};
  if (model.contact_type[static_cast<std::size_t>(c)] == ContactType::kPoint) t.push_back(ground.normal.cross(ground.forward()));
  return t;
}

// one interval's collocation: x-coefficients s and f-coefficients w (times h) on its nodes
struct Scheme {
  int nodes;         // nodes in the stencil
  double s[3], w[3]; // c = sum s_X x_X + h sum w_X f_X
};
// Hermite-Simpson, separated (Kelly 2017, eqs. 4.9-4.10): the midpoint's
// interpolation, then Simpson's quadrature
constexpr Scheme kHsMidpoint{3, {-0.5, 1, -0.5}, {-1.0 / 8, 0, 1.0 / 8}};
constexpr Scheme kHsSimpson{3, {-1, 0, 1}, {-1.0 / 6, -4.0 / 6, -1.0 / 6}};
constexpr Scheme kTrapezoid{2, {-1, 1, 0}, {-0.5, -0.5, 0}};

}  // namespace

void bezier_basis(int n, double s, double* b, double* db) {
  // b_j = C(n, j) s^j (1 - s)^(n - j); b_j' = n (b_{j-1}^{n-1} - b_j^{n-1})
  double lower[32];
  for (int j = 0; j <= n; ++j) {
    double c = 1;
    for (int k = 1; k <= j; ++k) c = c * (n - j + k) / k;
    b[j] = c * std::pow(s, j) * std::pow(1 - s, n - j);
  }
  if (!db) return;
  for (int j = 0; j < n; ++j) {
    double c = 1;
    for (int k = 1; k <= j; ++k) c = c * (n - 1 - j + k) / k;
    lower[j] = c * std::pow(s, j) * std::pow(1 - s, n - 1 - j);
  }
  for (int j = 0; j <= n; ++j) db[j] = n * ((j > 0 ? lower[j - 1] : 0.0) - (j < n ? lower[j] : 0.0));
}

const char* transcription_name(Transcription t) {
  return t == Transcription::kHermiteSimpson ? "hermite_simpson" : "trapezoidal";
}

bool transcription_from_name(const std::string& name, Transcription& t) {
  if (name == "hermite_simpson") return t = Transcription::kHermiteSimpson, true;
  if (name == "trapezoidal") return t = Transcription::kTrapezoidal, true;
  return false;
}

std::vector<int> translation_coordinates(const Model& model, const Ground& ground) {
  std::vector<int> out;
  Data data(model);
  const Eigen::VectorXd q = neutral_configuration(model);
  compute_forward_kinematics(model, data, q);
  for (int link = 0; link < model.nlink; ++link) {
    bool prismatic_chain = true;
    for (int i = link; i >= 0; i = model.link_parent[static_cast<std::size_t>(i)]) {
      const JointType t = model.joint_type[static_cast<std::size_t>(i)];
      if (t != JointType::kPrismatic && t != JointType::kFixed) prismatic_chain = false;
    }
    const int k = model.joint_v_index[static_cast<std::size_t>(link)];
    if (!prismatic_chain || k < 0 || model.joint_type[static_cast<std::size_t>(link)] != JointType::kPrismatic) continue;
    const Eigen::Vector3d axis = data.joint_S_W.col(k).head<3>();
    if (std::abs(axis.dot(ground.normal)) < 1e-12) out.push_back(model.joint_q_index[static_cast<std::size_t>(link)]);
  }
  return out;
}

GaitGuess straight_line_guess(const GaitProblem& problem, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end) {
  const Model& m = problem.system.model;
  detail::check_size("straight_line_guess", "q_start", q_start.size(), "nq", m.nq);
  detail::check_size("straight_line_guess", "q_end", q_end.size(), "nq", m.nq);
  GaitGuess guess;
  for (const GaitPhase& phase : problem.phases) {
    PhaseTrajectory p;
    p.duration = 0.5 * (phase.duration_min + phase.duration_max);
    p.t = Eigen::Vector2d(0, p.duration);
    p.q.resize(m.nq, 2);
    p.q << q_start, q_end;
    const Eigen::VectorXd qd = (q_end - q_start) / p.duration;
    p.qd.resize(m.nv, 2);
    p.qd << qd, qd;
    p.u = Eigen::MatrixXd::Zero(m.nu, 2);
    guess.phases.push_back(p);
  }
  return guess;
}

// ---------------------------------------------------------------------------

struct GaitProgram::Sink {
  bool structure = true;
  std::vector<int>* rows = nullptr;
  std::vector<int>* cols = nullptr;
  double* values = nullptr;
  std::size_t cursor = 0;
  void add(int r, int c, double v) {
    if (structure) {
      rows->push_back(r);
      cols->push_back(c);
    } else {
      values[cursor] = v;
    }
    ++cursor;
  }
};

GaitProgram::GaitProgram(GaitProblem problem) : problem_(std::move(problem)), data_(problem_.system.model) {
  const HybridSystem& s = problem_.system;
  const Model& m = s.model;
  const char* f = "optimize";
  if (m.nq != m.nv) throw ArgumentError("optimize: models with free joints (nq != nv) are not optimised yet");
  if (problem_.phases.empty()) throw ArgumentError("optimize: the gait has no phases");
  nq_ = m.nq, nv_ = m.nv, nu_ = m.nu;
  node_size_ = nq_ + nv_ + nu_;
  const auto check_bounds = [&](Eigen::VectorXd& lo, Eigen::VectorXd& up, int n, const char* name) {
    if (lo.size() == 0) lo = Eigen::VectorXd::Constant(n, -kInf);
    if (up.size() == 0) up = Eigen::VectorXd::Constant(n, kInf);
    detail::check_size(f, name, lo.size(), "its dimension", n);
    detail::check_size(f, name, up.size(), "its dimension", n);
    for (int k = 0; k < n; ++k) {
      if (std::isnan(lo[k]) || std::isnan(up[k]) || lo[k] > up[k]) {
        throw ArgumentError(fmt::format("optimize: the bounds of {} {} are empty ([{}, {}])", name, k, lo[k], up[k]));
      }
    }
  };
  if (problem_.q_lower.size() == 0) problem_.q_lower = m.position_lower;
  if (problem_.q_upper.size() == 0) problem_.q_upper = m.position_upper;
  check_bounds(problem_.q_lower, problem_.q_upper, nq_, "q");
  check_bounds(problem_.qd_lower, problem_.qd_upper, nv_, "qd");
  check_bounds(problem_.u_lower, problem_.u_upper, nu_, "u");
  for (std::size_t p = 0; p < problem_.phases.size(); ++p) {
    const GaitPhase& ph = problem_.phases[p];
    if (ph.domain < 0 || ph.domain >= static_cast<int>(s.domains.size())) throw ArgumentError("optimize: a phase's domain is out of range");
    if (ph.transition < 0 || ph.transition >= static_cast<int>(s.transitions.size()))
      throw ArgumentError("optimize: a phase's transition is out of range");
    const Transition& tr = s.transitions[static_cast<std::size_t>(ph.transition)];
    const std::string& name = s.domains[static_cast<std::size_t>(ph.domain)].name;
    if (tr.from != ph.domain) throw ArgumentError(fmt::format("optimize: phase {} ({}) is not ended by its transition", p, name));
    const int next = problem_.phases[(p + 1) % problem_.phases.size()].domain;
    if (tr.to != next) throw ArgumentError(fmt::format("optimize: the transition after {} does not lead to the next phase's domain", name));
    if (ph.intervals < 1) throw ArgumentError(fmt::format("optimize: {} needs at least one collocation interval", name));
    if (ph.intervals > 100000) throw ArgumentError(fmt::format("optimize: {} has more than 100000 intervals", name));
    if (!(ph.duration_min > 0) || !(ph.duration_min <= ph.duration_max) || !std::isfinite(ph.duration_max)) {
      throw ArgumentError(fmt::format("optimize: the duration of {} must lie in bounds 0 < min <= max < inf ([{}, {}])", name,
                                      ph.duration_min, ph.duration_max));
    }
    if (striking_contact(m, tr) < 0) throw ArgumentError(fmt::format("optimize: the transition after {} needs a contact guard", name));
    if ((std::isfinite(ph.step_min) || std::isfinite(ph.step_max) || std::isfinite(problem_.speed_min) ||
         std::isfinite(problem_.speed_max)) && first_contact(m, tr.releasing) < 0) {
      throw ArgumentError(fmt::format("optimize: a step length after {} needs a released contact to measure it from", name));
    }
    if (ph.step_min > ph.step_max) throw ArgumentError(fmt::format("optimize: the step bounds of {} are empty", name));
    if (ph.hzd_degree >= 0) {
      if (nu_ == 0) throw ArgumentError(fmt::format("optimize: virtual constraints in {} need inputs; the model has none", name));
      if (ph.hzd_degree < 1 || ph.hzd_degree > 20)
        throw ArgumentError(fmt::format("optimize: the Bezier degree of {} must be 1 to 20, not {}", name, ph.hzd_degree));
      if (num_nodes(static_cast<int>(p)) < ph.hzd_degree + 1)
        throw ArgumentError(fmt::format("optimize: {} has {} nodes, too few for Bezier polynomials of degree {}", name,
                                        num_nodes(static_cast<int>(p)), ph.hzd_degree));
      if (ph.hzd_phase.num_inputs() != nq_ || ph.hzd_phase.num_outputs() != 1 + nq_)
        throw ArgumentError(fmt::format("optimize: the HZD phase of {} must be a function of q with its gradient", name));
    }
    for (const Clearance& c : ph.clearance) {
      if (c.contact < 0 || c.contact >= m.ncontact || !(c.at <= 1) || !std::isfinite(c.height))
        throw ArgumentError(fmt::format("optimize: a clearance of {} needs a contact, a height and 0 <= at <= 1 (or every node)", name));
    }
  }
  if (problem_.speed_min > problem_.speed_max) throw ArgumentError("optimize: the speed bounds are empty");
  for (const PathConstraint& c : problem_.constraints) {
    const int inputs = 1 + nq_ + nv_ + nu_;
    if (c.program.num_inputs() != inputs || c.program.num_outputs() != 1 + inputs)
      throw ArgumentError(fmt::format("optimize: constraint {} must be a function of (t, q, qd, u) with its gradient", c.name));
    if (c.phase >= num_phases()) throw ArgumentError(fmt::format("optimize: constraint {} names no phase", c.name));
    if (std::isnan(c.lower) || std::isnan(c.upper) || c.lower > c.upper)
      throw ArgumentError(fmt::format("optimize: the bounds of constraint {} are empty", c.name));
  }
  if (!problem_.objective.integrand.empty()) {
    const int inputs = 1 + nq_ + nv_ + nu_;
    if (problem_.objective.integrand.num_inputs() != inputs || problem_.objective.integrand.num_outputs() != 1 + inputs)
      throw ArgumentError("optimize: the cost's integrand must be a function of (t, q, qd, u) with its gradient");
  }
  translation_ = problem_.periodic_except_given ? problem_.periodic_except : translation_coordinates(m, s.ground);
  for (int j : translation_) {
    if (j < 0 || j >= nq_) throw ArgumentError("optimize: a coordinate left free at the reset is out of range");
  }
  // each free coordinate's direction in the world (zero: not a prismatic joint)
  translation_axis_ = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(translation_.size()));
  compute_forward_kinematics(m, data_, neutral_configuration(m));
  for (std::size_t a = 0; a < translation_.size(); ++a) {
    for (int link = 0; link < m.nlink; ++link) {
      if (m.joint_q_index[static_cast<std::size_t>(link)] == translation_[a] &&
          m.joint_type[static_cast<std::size_t>(link)] == JointType::kPrismatic) {
        translation_axis_.col(static_cast<Eigen::Index>(a)) = data_.joint_S_W.col(m.joint_v_index[static_cast<std::size_t>(link)]).head<3>();
      }
    }
  }
  if (m.relabel.empty()) {
    relabel_A_ = Eigen::MatrixXd::Identity(nq_, nq_), relabel_Av_ = Eigen::MatrixXd::Identity(nv_, nv_);
    relabel_b_ = Eigen::VectorXd::Zero(nq_);
  } else {
    relabel_A_ = m.relabel.A, relabel_Av_ = m.relabel.A_v, relabel_b_ = m.relabel.b;
  }
  layout();
}

int GaitProgram::num_nodes(int phase) const {
  const GaitPhase& p = problem_.phases[static_cast<std::size_t>(phase)];
  return p.transcription == Transcription::kHermiteSimpson ? 2 * p.intervals + 1 : p.intervals + 1;
}

int GaitProgram::alpha_index(int phase) const {
  if (problem_.phases[static_cast<std::size_t>(phase)].hzd_degree < 0) return -1;
  return node_index(phase, num_nodes(phase));
}

int GaitProgram::theta_index(int phase) const {
  const int a = alpha_index(phase);
  return a < 0 ? -1 : a + nu_ * (problem_.phases[static_cast<std::size_t>(phase)].hzd_degree + 1);
}

double GaitProgram::node_fraction(int phase, int node) const { return static_cast<double>(node) / (num_nodes(phase) - 1); }

void GaitProgram::layout() {
  const Model& m = problem_.system.model;
  int offset = 0;
  phase_offset_.clear();
  nodes_.clear();
  for (int p = 0; p < num_phases(); ++p) {
    phase_offset_.push_back(offset);
    const int degree = problem_.phases[static_cast<std::size_t>(p)].hzd_degree;
    // the nodes, then with virtual constraints alpha and the phase's ends theta+, theta- (variables: a
    // row through theta(q_first) and theta(q_last) in every output's would couple every node to both ends)
    offset += 1 + num_nodes(p) * node_size_ + (degree >= 0 ? nu_ * (degree + 1) + 2 : 0);
    NodeCache blank;
    blank.qdd = Eigen::VectorXd::Zero(nv_), blank.lambda = Eigen::VectorXd::Zero(m.ncontact_row);
    blank.qdd_dq = blank.qdd_dv = Eigen::MatrixXd::Zero(nv_, nv_), blank.qdd_du = Eigen::MatrixXd::Zero(nv_, nu_);
    blank.lambda_dq = blank.lambda_dv = Eigen::MatrixXd::Zero(m.ncontact_row, nv_);
    blank.lambda_du = Eigen::MatrixXd::Zero(m.ncontact_row, nu_);
    blank.contact_p = Eigen::Matrix3Xd::Zero(3, m.ncontact);
    blank.contact_J = blank.contact_dv_dq = Eigen::MatrixXd::Zero(m.ncontact_row, nv_);
    blank.theta_dq = Eigen::VectorXd::Zero(nq_);
    nodes_.emplace_back(static_cast<std::size_t>(num_nodes(p)), blank);
  }
  num_variables_ = offset;
  int path_size = 0;
  path_offset_.clear();
  for (const PathConstraint& c : problem_.constraints) {
    path_offset_.push_back(path_size);
    path_size += c.program.num_outputs();
  }
  for (auto& phase : nodes_) {
    for (NodeCache& n : phase) n.path = Eigen::VectorXd::Zero(path_size);
  }
  ResetCache r;
  r.q_plus = Eigen::VectorXd::Zero(nq_), r.qd_plus = Eigen::VectorXd::Zero(nv_);
  r.qd_plus_dq = r.qd_plus_dqd = Eigen::MatrixXd::Zero(nv_, nv_);
  r.impulse = Eigen::VectorXd::Zero(problem_.system.model.ncontact_row);
  r.impulse_dq = r.impulse_dqd = Eigen::MatrixXd::Zero(problem_.system.model.ncontact_row, nv_);
  resets_.assign(static_cast<std::size_t>(num_phases()), r);
  for (int p = 0; p < num_phases(); ++p) {
    const int released = problem_.system.transitions[static_cast<std::size_t>(problem_.phases[static_cast<std::size_t>(p)].transition)]
                             .releasing.size();
    resets_[static_cast<std::size_t>(p)].released_v = Eigen::VectorXd::Zero(released);
    resets_[static_cast<std::size_t>(p)].released_v_dq = resets_[static_cast<std::size_t>(p)].released_v_dqd =
        Eigen::MatrixXd::Zero(released, nv_);
  }
  int max_program = 0;
  for (const PathConstraint& c : problem_.constraints) max_program = std::max(max_program, c.program.workspace_size());
  for (const GaitPhase& ph : problem_.phases) max_program = std::max(max_program, ph.hzd_phase.workspace_size());
  max_program = std::max(max_program, problem_.objective.integrand.workspace_size());
  work_in_.resize(1 + node_size_), work_out_.resize(2 + node_size_), work_.resize(max_program);

  // bounds on z
  z_lower_.resize(num_variables_), z_upper_.resize(num_variables_);
  for (int p = 0; p < num_phases(); ++p) {
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    z_lower_[duration_index(p)] = ph.duration_min, z_upper_[duration_index(p)] = ph.duration_max;
    for (int k = 0; k < num_nodes(p); ++k) {
      const int i = node_index(p, k);
      z_lower_.segment(i, nq_) = problem_.q_lower, z_upper_.segment(i, nq_) = problem_.q_upper;
      z_lower_.segment(i + nq_, nv_) = problem_.qd_lower, z_upper_.segment(i + nq_, nv_) = problem_.qd_upper;
      z_lower_.segment(i + nq_ + nv_, nu_) = problem_.u_lower, z_upper_.segment(i + nq_ + nv_, nu_) = problem_.u_upper;
    }
    if (alpha_index(p) >= 0) {
      const int n = nu_ * (ph.hzd_degree + 1);
      z_lower_.segment(alpha_index(p), n + 2).setConstant(-kInf), z_upper_.segment(alpha_index(p), n + 2).setConstant(kInf);
    }
  }
  // the rows and the Jacobian's structure
  rows_.clear(), jac_rows_.clear(), jac_cols_.clear();
  std::vector<double> lo, up;
  Sink sink;
  sink.rows = &jac_rows_, sink.cols = &jac_cols_;
  row_lower_.clear(), row_upper_.clear();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(num_variables_);
  for (int p = 0; p < num_phases(); ++p) z[duration_index(p)] = problem_.phases[static_cast<std::size_t>(p)].duration_min;
  assemble(z.data(), nullptr, sink);
  c_lower_ = Eigen::Map<const Eigen::VectorXd>(row_lower_.data(), static_cast<Eigen::Index>(row_lower_.size()));
  c_upper_ = Eigen::Map<const Eigen::VectorXd>(row_upper_.data(), static_cast<Eigen::Index>(row_upper_.size()));
  scratch_values_.assign(jac_rows_.size(), 0.0);
  scratch_rows_.assign(rows_.size(), 0.0);
}

void GaitProgram::evaluate(const double* z) {
  if (cached_ && std::memcmp(z_cached_.data(), z, sizeof(double) * static_cast<std::size_t>(num_variables_)) == 0) return;
  const auto start = std::chrono::steady_clock::now();
  const HybridSystem& s = problem_.system;
  const Model& m = s.model;
  Eigen::VectorXd tau(nv_);
  for (int p = 0; p < num_phases(); ++p) {
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    const ContactSet held = s.domains[static_cast<std::size_t>(ph.domain)].contacts;
    const double T = z[duration_index(p)];
    for (int k = 0; k < num_nodes(p); ++k) {
      const int i = node_index(p, k);
      const Eigen::Map<const Eigen::VectorXd> q(z + i, nq_), qd(z + i + nq_, nv_), u(z + i + nq_ + nv_, nu_);
      NodeCache& n = nodes_[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)];
      tau.noalias() = m.input_matrix * u;
      compute_constrained_dynamics_derivatives(m, data_, q, qd, tau, held);
      n.qdd = data_.qdd;
      n.lambda = data_.contact_force;
      n.qdd_dq = data_.dqdd_dq, n.qdd_dv = data_.dqdd_dv;
      n.qdd_du.noalias() = data_.dqdd_dtau * m.input_matrix;
      n.lambda_dq = data_.dlambda_dq, n.lambda_dv = data_.dlambda_dv;
      n.lambda_du.noalias() = data_.dlambda_dtau * m.input_matrix;
      compute_contact_kinematics(m, data_, q, qd);
      compute_contact_velocity_derivatives(m, data_, qd);
      n.contact_p = data_.contact_p_W, n.contact_J = data_.contact_J, n.contact_dv_dq = data_.contact_dJu_dq;
      if (ph.hzd_degree >= 0) {
        ph.hzd_phase.evaluate(z + i, work_out_.data(), work_.data());
        n.theta = work_out_[0];
        n.theta_dq = work_out_.segment(1, nq_);
      }
      if (!problem_.constraints.empty()) {
        work_in_[0] = T * node_fraction(p, k);
        work_in_.tail(node_size_) = Eigen::Map<const Eigen::VectorXd>(z + i, node_size_);
        for (std::size_t c = 0; c < problem_.constraints.size(); ++c) {
          const ExpressionProgram& prog = problem_.constraints[c].program;
          prog.evaluate(work_in_.data(), n.path.data() + path_offset_[c], work_.data());
        }
      }
    }
    // the reset at the phase's end
    const Transition& tr = s.transitions[static_cast<std::size_t>(ph.transition)];
    const ContactSet closed = ContactSet::from_bits(held.bits() & ~tr.releasing.bits()) | tr.arriving;
    const int i = node_index(p, num_nodes(p) - 1);
    const Eigen::Map<const Eigen::VectorXd> q(z + i, nq_), qd(z + i + nq_, nv_);
    ResetCache& r = resets_[static_cast<std::size_t>(p)];
    ImpactOptions impact;
    impact.restitution = tr.restitution;
    compute_impact_derivatives(m, data_, q, qd, closed, impact);
    r.impulse = data_.contact_impulse;
    r.impulse_dq = data_.dimpulse_dq;
    r.impulse_dqd = data_.dimpulse_dqd_minus;
    const bool relabel = tr.relabel;
    r.q_plus = relabel ? Eigen::VectorXd(relabel_A_ * q + relabel_b_) : Eigen::VectorXd(q);
    r.qd_plus = relabel ? Eigen::VectorXd(relabel_Av_ * data_.qd_plus) : data_.qd_plus;
    r.qd_plus_dq = relabel ? Eigen::MatrixXd(relabel_Av_ * data_.dqd_plus_dq) : data_.dqd_plus_dq;
    r.qd_plus_dqd = relabel ? Eigen::MatrixXd(relabel_Av_ * data_.dqd_plus_dqd_minus) : data_.dqd_plus_dqd_minus;
    // released contacts after the impact, before the relabelling: n . J qd+
    const Eigen::VectorXd qd_plus = data_.qd_plus;
    const Eigen::MatrixXd dqdp_dq = data_.dqd_plus_dq, dqdp_dqd = data_.dqd_plus_dqd_minus;
    compute_contact_kinematics(m, data_, q, qd_plus);
    compute_contact_velocity_derivatives(m, data_, qd_plus);
    int a = 0;
    for (int c = 0; c < m.ncontact; ++c) {
      if (!tr.releasing.contains(c)) continue;
      const Eigen::RowVectorXd nJ = along(m, c, data_.contact_J, s.ground.normal);
      r.released_v[a] = nJ.dot(qd_plus);
      r.released_v_dq.row(a) = along(m, c, data_.contact_dJu_dq, s.ground.normal) + nJ * dqdp_dq;
      r.released_v_dqd.row(a) = nJ * dqdp_dqd;
      ++a;
    }
  }
  z_cached_ = Eigen::Map<const Eigen::VectorXd>(z, num_variables_);
  cached_ = true;
  ++evaluations_;
  eval_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void GaitProgram::assemble(const double* z, double* c, Sink& sink) {
  const HybridSystem& s = problem_.system;
  const Model& m = s.model;
  const Eigen::Vector3d& normal = s.ground.normal;
  const Eigen::Vector3d forward = s.ground.forward();
  const bool structure = sink.structure;
  int r = -1;  // the current row
  const auto begin = [&](ConstraintRow::Kind kind, int phase, int node, int index, double lower, double upper, double value) {
    ++r;
    if (structure) {
      rows_.push_back({kind, phase, node, index});
      row_lower_.push_back(lower), row_upper_.push_back(upper);
    } else {
      c[r] = value;
    }
  };
  const auto add = [&](int col, double v) { sink.add(r, col, v); };
  // a row's derivative by one node's (q, qd, u) from blocks (empty: none)
  const auto add_node = [&](int i, const Eigen::RowVectorXd* dq, const Eigen::RowVectorXd* dqd, const Eigen::RowVectorXd* du) {
    if (dq) for (int k = 0; k < nq_; ++k) add(i + k, (*dq)[k]);
    if (dqd) for (int k = 0; k < nv_; ++k) add(i + nq_ + k, (*dqd)[k]);
    if (du) for (int k = 0; k < nu_; ++k) add(i + nq_ + nv_ + k, (*du)[k]);
  };
  double speed_length = 0, speed_time = 0;
  std::vector<Eigen::RowVectorXd> step_dq(static_cast<std::size_t>(num_phases()));

  for (int p = 0; p < num_phases(); ++p) {
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    const Domain& domain = s.domains[static_cast<std::size_t>(ph.domain)];
    const Transition& tr = s.transitions[static_cast<std::size_t>(ph.transition)];
    const int K = num_nodes(p), N = ph.intervals, iT = duration_index(p);
    const double T = z[iT], h = T / N;
    const auto& nodes = nodes_[static_cast<std::size_t>(p)];
    const auto x = [&](int node, int j) { return z[node_index(p, node) + j]; };  // j < nq: q, else qd

    // 1. defects, interval by interval
    const auto defects = [&](const Scheme& sc, const int* stencil) {
      for (int j = 0; j < 2 * nv_; ++j) {
        const bool velocity = j >= nv_;
        const int jj = velocity ? j - nv_ : j;
        double value = 0, dT = 0;
        for (int a = 0; a < sc.nodes; ++a) {
          const double f = velocity ? nodes[static_cast<std::size_t>(stencil[a])].qdd[jj] : x(stencil[a], nq_ + jj);
          value += sc.s[a] * x(stencil[a], j) + h * sc.w[a] * f;
          dT += sc.w[a] * f / N;
        }
        begin(ConstraintRow::Kind::kDefect, p, stencil[0], j, 0, 0, value);
        add(iT, dT);
        for (int a = 0; a < sc.nodes; ++a) {
          const int i = node_index(p, stencil[a]);
          const NodeCache& n = nodes[static_cast<std::size_t>(stencil[a])];
          const double w = h * sc.w[a];
          if (!velocity) {
            if (sc.s[a] != 0) add(i + jj, sc.s[a]);
            if (sc.w[a] != 0) add(i + nq_ + jj, w);
          } else if (sc.w[a] != 0) {
            for (int k = 0; k < nq_; ++k) add(i + k, w * n.qdd_dq(jj, k));
            for (int k = 0; k < nv_; ++k) add(i + nq_ + k, w * n.qdd_dv(jj, k) + (k == jj ? sc.s[a] : 0.0));
            for (int k = 0; k < nu_; ++k) add(i + nq_ + nv_ + k, w * n.qdd_du(jj, k));
          } else if (sc.s[a] != 0) {
            add(i + nq_ + jj, sc.s[a]);
          }
        }
      }
    };
    for (int iv = 0; iv < N; ++iv) {
      if (ph.transcription == Transcription::kHermiteSimpson) {
        const int st[3] = {2 * iv, 2 * iv + 1, 2 * iv + 2};
        defects(kHsMidpoint, st);
        defects(kHsSimpson, st);
      } else {
        const int st[3] = {iv, iv + 1, 0};
        defects(kTrapezoid, st);
      }
    }

    // 2. at every node: the held contacts push, inside their cones; the path constraints
    for (int k = 0; k < K; ++k) {
      const int i = node_index(p, k);
      const NodeCache& n = nodes[static_cast<std::size_t>(k)];
      for (int ct = 0; ct < m.ncontact; ++ct) {
        if (!domain.contacts.contains(ct)) continue;
        const Eigen::Vector3d lam = rows3(m, ct, n.lambda);
        const double N_ = normal.dot(lam);
        const Eigen::RowVectorXd Nq = along(m, ct, n.lambda_dq, normal), Nv = along(m, ct, n.lambda_dv, normal),
                                 Nu = along(m, ct, n.lambda_du, normal);
        if (std::isfinite(problem_.min_normal_force)) {
          begin(ConstraintRow::Kind::kNormalForce, p, k, ct, problem_.min_normal_force, kInf, N_);
          add_node(i, &Nq, &Nv, &Nu);
        }
        const double mu = s.friction(ct);
        if (!problem_.friction_cone || !std::isfinite(mu)) continue;
        for (const Eigen::Vector3d& t : tangents(m, ct, s.ground)) {
          const Eigen::RowVectorXd Tq = along(m, ct, n.lambda_dq, t), Tv = along(m, ct, n.lambda_dv, t), Tu = along(m, ct, n.lambda_du, t);
          for (double sign : {-1.0, 1.0}) {
            begin(ConstraintRow::Kind::kFriction, p, k, ct, 0, kInf, mu * N_ + sign * t.dot(lam));
            const Eigen::RowVectorXd a = mu * Nq + sign * Tq, b = mu * Nv + sign * Tv, cu = mu * Nu + sign * Tu;
            add_node(i, &a, &b, &cu);
          }
        }
      }
      for (std::size_t pc = 0; pc < problem_.constraints.size(); ++pc) {
        const PathConstraint& con = problem_.constraints[pc];
        if (con.phase >= 0 && con.phase != p) continue;
        const double* g = n.path.data() + path_offset_[pc];
        begin(ConstraintRow::Kind::kPath, p, k, static_cast<int>(pc), con.lower, con.upper, g[0]);
        add(iT, g[1] * node_fraction(p, k));
        for (int j = 0; j < node_size_; ++j) add(i + j, g[2 + j]);
      }
    }

    // 2b. virtual constraints: B^T q = Bezier(alpha; s(theta)) at every node, s = (theta - theta+) / (theta- - theta+)
    // with theta+ and theta- variables tied to the first and last node's phase; the phase growing
    if (ph.hzd_degree >= 0) {
      const int M = ph.hzd_degree, ia = alpha_index(p), it = theta_index(p);
      const NodeCache& first = nodes[0];
      const NodeCache& final = nodes[static_cast<std::size_t>(K - 1)];
      const double theta_plus = z[it], theta_minus = z[it + 1];
      begin(ConstraintRow::Kind::kPhaseEnd, p, 0, 0, 0, 0, theta_plus - first.theta);
      {
        const Eigen::RowVectorXd b = -first.theta_dq.transpose();
        add(it, 1);
        add_node(node_index(p, 0), &b, nullptr, nullptr);
      }
      begin(ConstraintRow::Kind::kPhaseEnd, p, K - 1, 1, 0, 0, theta_minus - final.theta);
      {
        const Eigen::RowVectorXd b = -final.theta_dq.transpose();
        add(it + 1, 1);
        add_node(node_index(p, K - 1), &b, nullptr, nullptr);
      }
      const double span = theta_minus - theta_plus;
      begin(ConstraintRow::Kind::kPhaseProgress, p, K - 1, 0, 1e-3, kInf, span);
      add(it + 1, 1);
      add(it, -1);
      double basis[32], dbasis[32];
      for (int k = 0; k < K; ++k) {
        const NodeCache& n = nodes[static_cast<std::size_t>(k)];
        const bool end = k == 0 || k == K - 1;  // s is 0 or 1 whatever the phase
        const double sk = k == 0 ? 0.0 : k == K - 1 ? 1.0 : (span != 0 ? (n.theta - theta_plus) / span : 0.0);
        bezier_basis(M, sk, basis, dbasis);
        const int i = node_index(p, k);
        for (int out = 0; out < nu_; ++out) {
          double value = 0, slope = 0;  // B^T q - sum alpha b, and d/ds of the polynomial
          for (int j = 0; j < nq_; ++j) value += m.input_matrix(j, out) * z[i + j];
          for (int j = 0; j <= M; ++j) {
            value -= z[ia + out * (M + 1) + j] * basis[j];
            slope += z[ia + out * (M + 1) + j] * dbasis[j];
          }
          begin(ConstraintRow::Kind::kOutput, p, k, out, 0, 0, value);
          // d/dq_k: B^T row - slope ds/dtheta_k grad theta_k; d/dtheta+-: through s
          Eigen::RowVectorXd dk = m.input_matrix.col(out).transpose();
          if (!end) dk -= (span != 0 ? slope / span : 0.0) * n.theta_dq.transpose();
          add_node(i, &dk, nullptr, nullptr);
          if (!end) {
            add(it, -(span != 0 ? slope * (sk - 1) / span : 0.0));
            add(it + 1, -(span != 0 ? slope * (-sk) / span : 0.0));
          }
          for (int j = 0; j <= M; ++j) add(ia + out * (M + 1) + j, -basis[j]);
        }
      }
    }

    // 3. the phase's end: the guard, the step, the clearance
    const int last = K - 1, il = node_index(p, last);
    const NodeCache& end = nodes[static_cast<std::size_t>(last)];
    const int ahead = striking_contact(m, tr), behind = first_contact(m, tr.releasing);
    // the held contacts still on the ground: the dynamics keep them there up
    // to the scheme's error, which the next phase would start from
    for (int ct = 0; ct < m.ncontact; ++ct) {
      if (!domain.contacts.contains(ct)) continue;
      const Eigen::RowVectorXd dq = along(m, ct, end.contact_J, normal);
      begin(ConstraintRow::Kind::kHeld, p, last, ct, 0, 0, s.ground.height_of(end.contact_p.col(ct)));
      add_node(il, &dq, nullptr, nullptr);
    }
    {
      const Eigen::RowVectorXd dq = along(m, ahead, end.contact_J, normal);
      begin(ConstraintRow::Kind::kGuard, p, last, ahead, 0, 0, s.ground.height_of(end.contact_p.col(ahead)));
      add_node(il, &dq, nullptr, nullptr);
      const Eigen::Map<const Eigen::VectorXd> qd(z + il + nq_, nv_);
      const Eigen::RowVectorXd vq = along(m, ahead, end.contact_dv_dq, normal);
      begin(ConstraintRow::Kind::kGuardVelocity, p, last, ahead, -kInf, 0, dq.dot(qd));
      add_node(il, &vq, &dq, nullptr);
    }
    if (behind >= 0) {
      step_dq[static_cast<std::size_t>(p)] = along(m, ahead, end.contact_J, forward) - along(m, behind, end.contact_J, forward);
      const double step = forward.dot(end.contact_p.col(ahead) - end.contact_p.col(behind));
      speed_length += step, speed_time += T;
      // the transition's own minimum step (its guard counts no shorter one) bounds it too
      const double step_min = std::max(ph.step_min, tr.min_step);
      if (std::isfinite(step_min) || std::isfinite(ph.step_max)) {
        begin(ConstraintRow::Kind::kStep, p, last, ahead, step_min, ph.step_max, step);
        add_node(il, &step_dq[static_cast<std::size_t>(p)], nullptr, nullptr);
      }
    }
    for (std::size_t a = 0; a < ph.clearance.size(); ++a) {
      const Clearance& cl = ph.clearance[a];
      // at a fraction of the phase, or (at < 0) at every node between its ends
      const int k0 = cl.at < 0 ? 1 : static_cast<int>(std::lround(cl.at * last)), k1 = cl.at < 0 ? last - 1 : k0;
      for (int k = k0; k <= k1; ++k) {
        const NodeCache& n = nodes[static_cast<std::size_t>(k)];
        const Eigen::RowVectorXd dq = along(m, cl.contact, n.contact_J, normal);
        begin(ConstraintRow::Kind::kClearance, p, k, static_cast<int>(a), cl.height, kInf, s.ground.height_of(n.contact_p.col(cl.contact)));
        add_node(node_index(p, k), &dq, nullptr, nullptr);
      }
    }

    // 4. the reset: released contacts leave the ground; the next phase starts where it puts the robot
    const ResetCache& rs = resets_[static_cast<std::size_t>(p)];
    for (int a = 0; a < rs.released_v.size(); ++a) {
      int ct = -1;
      for (int c2 = 0, seen = 0; c2 < m.ncontact; ++c2) {
        if (tr.releasing.contains(c2) && seen++ == a) ct = c2;
      }
      begin(ConstraintRow::Kind::kLiftOff, p, last, ct, 0, kInf, rs.released_v[a]);
      const Eigen::RowVectorXd dq = rs.released_v_dq.row(a), dqd = rs.released_v_dqd.row(a);
      add_node(il, &dq, &dqd, nullptr);
    }
    // the impact's impulse on the contacts it closes: the ground pushes, and the feet do not slip
    // (the held contacts' rows for the impact; the physical checks of eom gait ask the same)
    const ContactSet closed = ContactSet::from_bits(domain.contacts.bits() & ~tr.releasing.bits()) | tr.arriving;
    for (int ct = 0; ct < m.ncontact; ++ct) {
      if (!closed.contains(ct)) continue;
      const Eigen::Vector3d L = rows3(m, ct, rs.impulse);
      const double N_ = normal.dot(L);
      const Eigen::RowVectorXd Nq = along(m, ct, rs.impulse_dq, normal), Nv = along(m, ct, rs.impulse_dqd, normal);
      if (std::isfinite(problem_.min_normal_force)) {
        begin(ConstraintRow::Kind::kImpulse, p, last, ct, 0, kInf, N_);
        add_node(il, &Nq, &Nv, nullptr);
      }
      const double mu = s.friction(ct);
      if (!problem_.friction_cone || !std::isfinite(mu)) continue;
      for (const Eigen::Vector3d& t : tangents(m, ct, s.ground)) {
        const Eigen::RowVectorXd Tq = along(m, ct, rs.impulse_dq, t), Tv = along(m, ct, rs.impulse_dqd, t);
        for (double sign : {-1.0, 1.0}) {
          begin(ConstraintRow::Kind::kImpulseFriction, p, last, ct, 0, kInf, mu * N_ + sign * t.dot(L));
          const Eigen::RowVectorXd a = mu * Nq + sign * Tq, b = mu * Nv + sign * Tv;
          add_node(il, &a, &b, nullptr);
        }
      }
    }
    const int next = (p + 1) % num_phases();
    const bool closing = next == 0;
    const int i0 = node_index(next, 0);
    for (int j = 0; j < nq_; ++j) {
      if (closing && std::find(translation_.begin(), translation_.end(), j) != translation_.end()) continue;
      begin(ConstraintRow::Kind::kReset, p, last, j, 0, 0, z[i0 + j] - rs.q_plus[j]);
      add(i0 + j, 1);
      const bool relabel = tr.relabel;
      for (int k = 0; k < nq_; ++k) {
        const double a = relabel ? relabel_A_(j, k) : (j == k ? 1.0 : 0.0);
        if (a != 0) add(il + k, -a);
      }
    }
    for (int j = 0; j < nv_; ++j) {
      begin(ConstraintRow::Kind::kReset, p, last, nq_ + j, 0, 0, z[i0 + nq_ + j] - rs.qd_plus[j]);
      add(i0 + nq_ + j, 1);
      for (int k = 0; k < nq_; ++k) add(il + k, -rs.qd_plus_dq(j, k));
      for (int k = 0; k < nv_; ++k) add(il + nq_ + k, -rs.qd_plus_dqd(j, k));
    }
  }

  // 5. where the cycle starts on the ground: the first held contact (or the coordinate) at the origin
  {
    const GaitPhase& ph = problem_.phases[0];
    const int held = first_contact(m, s.domains[static_cast<std::size_t>(ph.domain)].contacts);
    const NodeCache& n = nodes_[0][0];
    const int i0 = node_index(0, 0);
    for (std::size_t a = 0; a < translation_.size(); ++a) {
      const int j = translation_[a];
      const Eigen::Vector3d axis = translation_axis_.col(static_cast<Eigen::Index>(a));
      if (held >= 0 && axis.squaredNorm() > 0) {
        const Eigen::RowVectorXd dq = along(m, held, n.contact_J, axis);
        begin(ConstraintRow::Kind::kGauge, 0, 0, j, 0, 0, axis.dot(n.contact_p.col(held) - s.ground.point));
        add_node(i0, &dq, nullptr, nullptr);
      } else {
        begin(ConstraintRow::Kind::kGauge, 0, 0, j, 0, 0, z[i0 + j]);
        add(i0 + j, 1);
      }
    }
  }
  // 6. the average speed
  if (std::isfinite(problem_.speed_min) || std::isfinite(problem_.speed_max)) {
    const double v = speed_time > 0 ? speed_length / speed_time : 0;
    begin(ConstraintRow::Kind::kSpeed, 0, 0, 0, problem_.speed_min, problem_.speed_max, v);
    for (int p = 0; p < num_phases(); ++p) {
      add(duration_index(p), speed_time > 0 ? -v / speed_time : 0);
      const int il = node_index(p, num_nodes(p) - 1);
      for (int k = 0; k < nq_; ++k) add(il + k, speed_time > 0 ? step_dq[static_cast<std::size_t>(p)][k] / speed_time : 0);
    }
  }
}

// The cost by the scheme's quadrature, and its gradient when asked
double GaitProgram::quadrature(const double* z, double* gradient) {
  const GaitObjective& o = problem_.objective;
  if (gradient) Eigen::Map<Eigen::VectorXd>(gradient, num_variables_).setZero();
  double J = 0;
  for (int p = 0; p < num_phases(); ++p) {
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    const double T = z[duration_index(p)], h = T / ph.intervals;
    const int K = num_nodes(p);
    for (int k = 0; k < K; ++k) {
      // Simpson's weights on Hermite-Simpson's nodes (midpoints 4/6), the trapezoidal rule's
      const double w = ph.transcription == Transcription::kHermiteSimpson
                           ? (k == 0 || k == K - 1 ? 1.0 / 6 : (k % 2 ? 4.0 / 6 : 2.0 / 6))
                           : (k == 0 || k == K - 1 ? 0.5 : 1.0);
      const int i = node_index(p, k);
      const Eigen::Map<const Eigen::VectorXd> u(z + i + nq_ + nv_, nu_);
      double L = o.input_weight * u.squaredNorm();
      if (gradient) Eigen::Map<Eigen::VectorXd>(gradient + i + nq_ + nv_, nu_) += w * h * 2 * o.input_weight * u;
      if (!o.integrand.empty()) {
        const double frac = node_fraction(p, k);
        work_in_[0] = T * frac;
        work_in_.tail(node_size_) = Eigen::Map<const Eigen::VectorXd>(z + i, node_size_);
        o.integrand.evaluate(work_in_.data(), work_out_.data(), work_.data());
        L += o.integrand_weight * work_out_[0];
        if (gradient) {
          Eigen::Map<Eigen::VectorXd>(gradient + i, node_size_) += w * h * o.integrand_weight * work_out_.segment(2, node_size_);
          gradient[duration_index(p)] += w * h * o.integrand_weight * work_out_[1] * frac;
        }
      }
      if (gradient) gradient[duration_index(p)] += w * L / ph.intervals;
      J += w * h * L;
    }
  }
  return J;
}

double GaitProgram::cost(const double* z) { return quadrature(z, nullptr); }

void GaitProgram::cost_gradient(const double* z, double* gradient) { quadrature(z, gradient); }

void GaitProgram::constraints(const double* z, double* c) {
  evaluate(z);
  const auto start = std::chrono::steady_clock::now();
  Sink sink;
  sink.structure = false;
  sink.values = scratch_values_.data();
  assemble(z, c, sink);
  eval_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void GaitProgram::jacobian(const double* z, double* values) {
  evaluate(z);
  const auto start = std::chrono::steady_clock::now();
  Sink sink;
  sink.structure = false;
  sink.values = values;
  assemble(z, scratch_rows_.data(), sink);
  eval_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Eigen::VectorXd GaitProgram::initial_point(const GaitGuess& guess) const {
  if (static_cast<int>(guess.phases.size()) != num_phases())
    throw ArgumentError(fmt::format("optimize: the initial guess has {} phases, the gait {}", guess.phases.size(), num_phases()));
  Eigen::VectorXd z(num_variables_);
  for (int p = 0; p < num_phases(); ++p) {
    const PhaseTrajectory& g = guess.phases[static_cast<std::size_t>(p)];
    const Eigen::Index S = g.t.size();
    if (S < 1 || g.q.cols() != S || g.qd.cols() != S || g.u.cols() != S || g.q.rows() != nq_ || g.qd.rows() != nv_ ||
        g.u.rows() != nu_ || !(g.duration > 0)) {
      throw ArgumentError(fmt::format("optimize: the initial guess of phase {} does not fit the model", p));
    }
    z[duration_index(p)] = g.duration;
    for (int k = 0; k < num_nodes(p); ++k) {
      const double t = node_fraction(p, k) * g.duration;
      Eigen::Index a = 0;
      while (a + 1 < S && g.t[a + 1] < t) ++a;
      const Eigen::Index b = std::min<Eigen::Index>(a + 1, S - 1);
      const double span = g.t[b] - g.t[a];
      const double w = span > 0 ? std::clamp((t - g.t[a]) / span, 0.0, 1.0) : 0.0;
      const int i = node_index(p, k);
      z.segment(i, nq_) = (1 - w) * g.q.col(a) + w * g.q.col(b);
      z.segment(i + nq_, nv_) = (1 - w) * g.qd.col(a) + w * g.qd.col(b);
      z.segment(i + nq_ + nv_, nu_) = (1 - w) * g.u.col(a) + w * g.u.col(b);
    }
  }
  // virtual constraints: their coefficients by least squares on the guess's nodes
  for (int p = 0; p < num_phases(); ++p) {
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    if (ph.hzd_degree < 0) continue;
    const int K = num_nodes(p), M = ph.hzd_degree;
    Eigen::VectorXd theta(K), out(ph.hzd_phase.num_outputs()), work(ph.hzd_phase.workspace_size());
    for (int k = 0; k < K; ++k) {
      ph.hzd_phase.evaluate(z.data() + node_index(p, k), out.data(), work.data());
      theta[k] = out[0];
    }
    const double span = theta[K - 1] - theta[0];
    Eigen::MatrixXd A(K, M + 1), Y(K, nu_);
    double basis[32];
    for (int k = 0; k < K; ++k) {
      const double sk = std::abs(span) > 1e-12 ? (theta[k] - theta[0]) / span : node_fraction(p, k);
      bezier_basis(M, sk, basis, nullptr);
      for (int j = 0; j <= M; ++j) A(k, j) = basis[j];
      Y.row(k) = (problem_.system.model.input_matrix.transpose() * z.segment(node_index(p, k), nq_)).transpose();
    }
    const Eigen::MatrixXd alpha = A.colPivHouseholderQr().solve(Y).transpose();  // nu x (M + 1)
    for (int o = 0; o < nu_; ++o) z.segment(alpha_index(p) + o * (M + 1), M + 1) = alpha.row(o).transpose();
    z[theta_index(p)] = theta[0], z[theta_index(p) + 1] = theta[K - 1];
  }
  return z.cwiseMax(z_lower_).cwiseMin(z_upper_);
}

std::vector<PhaseTrajectory> GaitProgram::trajectories(const double* z) {
  evaluate(z);
  std::vector<PhaseTrajectory> out;
  for (int p = 0; p < num_phases(); ++p) {
    PhaseTrajectory t;
    const int K = num_nodes(p);
    t.duration = z[duration_index(p)];
    t.t.resize(K), t.q.resize(nq_, K), t.qd.resize(nv_, K), t.u.resize(nu_, K);
    t.contact_force.resize(problem_.system.model.ncontact_row, K);
    for (int k = 0; k < K; ++k) {
      const int i = node_index(p, k);
      t.t[k] = node_fraction(p, k) * t.duration;
      t.q.col(k) = Eigen::Map<const Eigen::VectorXd>(z + i, nq_);
      t.qd.col(k) = Eigen::Map<const Eigen::VectorXd>(z + i + nq_, nv_);
      t.u.col(k) = Eigen::Map<const Eigen::VectorXd>(z + i + nq_ + nv_, nu_);
      t.contact_force.col(k) = nodes_[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)].lambda;
    }
    const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(p)];
    if (ph.hzd_degree >= 0) {
      const int M = ph.hzd_degree;
      t.alpha.resize(nu_, M + 1);
      for (int o = 0; o < nu_; ++o) t.alpha.row(o) = Eigen::Map<const Eigen::RowVectorXd>(z + alpha_index(p) + o * (M + 1), M + 1);
      t.theta_plus = z[theta_index(p)];
      t.theta_minus = z[theta_index(p) + 1];
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string GaitProgram::describe(int r) const {
  const ConstraintRow& row = rows_[static_cast<std::size_t>(r)];
  const HybridSystem& s = problem_.system;
  const Model& m = s.model;
  const GaitPhase& ph = problem_.phases[static_cast<std::size_t>(row.phase)];
  const std::string& domain = s.domains[static_cast<std::size_t>(ph.domain)].name;
  const auto contact = [&](int c) { return c >= 0 && c < m.ncontact ? m.contact_name[static_cast<std::size_t>(c)] : std::string("?"); };
  const auto coordinate = [&](int j) {
    return j < nq_ ? m.coordinate_name[static_cast<std::size_t>(j)] : "the rate of " + m.coordinate_name[static_cast<std::size_t>(j - nq_)];
  };
  const std::string at = fmt::format("node {} of {}", row.node, domain);
  switch (row.kind) {
    case ConstraintRow::Kind::kDefect: return fmt::format("dynamics of {} after {}", coordinate(row.index), at);
    case ConstraintRow::Kind::kNormalForce: return fmt::format("normal force of {} at {}", contact(row.index), at);
    case ConstraintRow::Kind::kFriction: return fmt::format("friction cone of {} at {}", contact(row.index), at);
    case ConstraintRow::Kind::kPath:
      return fmt::format("constraint {} at {}", problem_.constraints[static_cast<std::size_t>(row.index)].name, at);
    case ConstraintRow::Kind::kHeld: return fmt::format("held contact {} on the ground at the end of {}", contact(row.index), domain);
    case ConstraintRow::Kind::kGuard: return fmt::format("guard {} at the end of {}", contact(row.index), domain);
    case ConstraintRow::Kind::kGuardVelocity: return fmt::format("guard {} coming down at the end of {}", contact(row.index), domain);
    case ConstraintRow::Kind::kLiftOff: return fmt::format("{} leaving the ground after the impact that ends {}", contact(row.index), domain);
    case ConstraintRow::Kind::kImpulse: return fmt::format("normal impulse of {} at the impact that ends {}", contact(row.index), domain);
    case ConstraintRow::Kind::kImpulseFriction:
      return fmt::format("friction cone of {}'s impulse at the impact that ends {}", contact(row.index), domain);
    case ConstraintRow::Kind::kStep: return fmt::format("step length at the end of {}", domain);
    case ConstraintRow::Kind::kClearance:
      return fmt::format("clearance of {} at {}", contact(ph.clearance[static_cast<std::size_t>(row.index)].contact), at);
    case ConstraintRow::Kind::kReset: return fmt::format("reset of {} after {}", coordinate(row.index), domain);
    case ConstraintRow::Kind::kGauge: return fmt::format("start of the cycle along {}", coordinate(row.index));
    case ConstraintRow::Kind::kSpeed: return "average speed";
    case ConstraintRow::Kind::kOutput:
      return fmt::format("virtual constraint of input {} ({}) at {}", row.index + 1, m.input_name[static_cast<std::size_t>(row.index)], at);
    case ConstraintRow::Kind::kPhaseProgress: return fmt::format("the HZD phase growing over {}", domain);
    case ConstraintRow::Kind::kPhaseEnd:
      return fmt::format("theta{} the HZD phase at the {} of {}", row.index == 0 ? "+" : "-", row.index == 0 ? "start" : "end", domain);
  }
  return "?";
}

}  // namespace eom
