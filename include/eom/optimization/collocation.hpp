// Direct collocation of a GaitProblem: the nonlinear program
//   min J(z)  s.t.  z_lower <= z <= z_upper,  c_lower <= c(z) <= c_upper
// with z = per phase its duration, then per node (q, qd, u). The dynamics
// are explicit: qdd and the held contacts' forces lambda come from eom's
// constrained forward dynamics at each node, with their exact partials
// (compute_constrained_dynamics_derivatives), so lambda and the impact
// impulse are functions of the nodes, not variables. The constraint
// Jacobian's sparsity is fixed when the program is built (structurally:
// every block the equations touch), its values exact. Independent of the
// solver: solve_gait hands it to IPOPT, tests and the benchmarks use it
// directly.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "eom/model/data.hpp"
#include "eom/optimization/gait_problem.hpp"

namespace eom {

/// What a constraint row stands for (for reports and failures).
struct ConstraintRow {
  enum class Kind {
    kDefect,         // collocation defect of coordinate `index` (index >= nv: its velocity)
    kNormalForce,    // held contact `index`'s normal force
    kFriction,       // held contact `index` inside its friction cone
    kPath,           // problem.constraints[index]
    kHeld,           // held contact `index` still on the ground at the phase's end
    kGuard,          // the striking contact `index` at the ground at the phase's end
    kGuardVelocity,  // ... coming down
    kLiftOff,        // released contact `index` leaving the ground after the impact
    kImpulse,        // contact `index` closed by the impact: its normal impulse pushes
    kImpulseFriction,  // ... and the impulse is inside its friction cone
    kStep,           // the step length at the phase's end
    kClearance,      // phase.clearance[index]
    kReset,          // the next phase starts where the reset puts coordinate `index` (>= nq: velocity)
    kGauge,          // where the cycle starts on the ground (coordinate `index`)
    kSpeed,          // the cycle's average speed
    kOutput,         // virtual constraint `index` (an input's B^T q minus its Bezier polynomial)
    kPhaseProgress,  // the phase grows over the domain
    kPhaseEnd,       // the variable theta+ (index 0) or theta- (1) is the phase at the first or last node
  } kind = Kind::kDefect;
  int phase = 0, node = 0, index = 0;
};

class GaitProgram {
 public:
  /// Checks the problem (sizes, bounds, indices, a model with nq == nv) and
  /// lays out the program. Throws ArgumentError naming what is wrong.
  explicit GaitProgram(GaitProblem problem);

  const GaitProblem& problem() const { return problem_; }
  int num_variables() const { return num_variables_; }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  int num_nonzeros() const { return static_cast<int>(jac_rows_.size()); }
  const Eigen::VectorXd& variable_lower() const { return z_lower_; }
  const Eigen::VectorXd& variable_upper() const { return z_upper_; }
  const Eigen::VectorXd& constraint_lower() const { return c_lower_; }
  const Eigen::VectorXd& constraint_upper() const { return c_upper_; }
  /// The Jacobian's nonzeros: row and column of each, in the order of jacobian()'s values.
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  const ConstraintRow& row(int r) const { return rows_[static_cast<std::size_t>(r)]; }
  /// One line naming row r: "guard foot2 at the end of single_support".
  std::string describe(int r) const;

  // layout
  int num_phases() const { return static_cast<int>(problem_.phases.size()); }
  int num_nodes(int phase) const;
  /// Index in z of phase p's duration, and of node k's q (qd follows at +nv, u at +2 nv).
  int duration_index(int phase) const { return phase_offset_[static_cast<std::size_t>(phase)]; }
  int node_index(int phase, int node) const { return phase_offset_[static_cast<std::size_t>(phase)] + 1 + node * node_size_; }
  /// Index in z of phase p's Bezier coefficients (nu rows of hzd_degree + 1, row by row); -1 without.
  int alpha_index(int phase) const;
  /// With virtual constraints: theta+ and theta- (two variables after alpha), else -1.
  int theta_index(int phase) const;
  /// Node k's time as a fraction of its phase's duration.
  double node_fraction(int phase, int node) const;

  /// The cost, its gradient, the constraints and the Jacobian's values at z
  /// (num_variables() doubles). Evaluations at the same z share their work.
  double cost(const double* z);
  void cost_gradient(const double* z, double* gradient);
  void constraints(const double* z, double* c);
  void jacobian(const double* z, double* values);

  /// The guess interpolated to the nodes (clamped into the bounds).
  Eigen::VectorXd initial_point(const GaitGuess& guess) const;
  /// The nodes of z as trajectories (t, q, qd, u and the held contacts' forces).
  std::vector<PhaseTrajectory> trajectories(const double* z);
  /// Seconds spent in evaluations (dynamics, partials, assembly) so far.
  double evaluation_seconds() const { return eval_seconds_; }
  long evaluations() const { return evaluations_; }

 private:
  struct NodeCache {
    Eigen::VectorXd qdd, lambda;
    Eigen::MatrixXd qdd_dq, qdd_dv, qdd_du;  // nv x nv, nv x nv, nv x nu
    Eigen::MatrixXd lambda_dq, lambda_dv, lambda_du;
    Eigen::Matrix3Xd contact_p;   // every contact's position (3 x ncontact)
    Eigen::MatrixXd contact_J;    // every contact row's Jacobian (ncontact_row x nv)
    Eigen::MatrixXd contact_dv_dq;  // d(J qd)/dq (ncontact_row x nv)
    Eigen::VectorXd path;           // every path constraint's value and gradient, stacked
    double theta = 0;               // the HZD phase and its gradient (with virtual constraints)
    Eigen::VectorXd theta_dq;
  };
  struct ResetCache {
    Eigen::VectorXd q_plus, qd_plus;  // after the impact and the relabelling
    Eigen::MatrixXd qd_plus_dq, qd_plus_dqd;
    Eigen::VectorXd released_v;       // the released contacts' normal velocity after the impact
    Eigen::MatrixXd released_v_dq, released_v_dqd;
    Eigen::VectorXd impulse;          // the impact's impulse on the contacts it closes (ncontact_row)
    Eigen::MatrixXd impulse_dq, impulse_dqd;
  };
  struct Sink;
  void evaluate(const double* z);
  double quadrature(const double* z, double* gradient);
  void assemble(const double* z, double* c, Sink& sink);
  void layout();

  GaitProblem problem_;
  int nq_ = 0, nv_ = 0, nu_ = 0, node_size_ = 0, num_variables_ = 0;
  std::vector<int> phase_offset_;
  std::vector<int> translation_;  // coordinates free at the closing reset (the gauge fixes them)
  Eigen::Matrix3Xd translation_axis_;
  std::vector<double> row_lower_, row_upper_, scratch_values_, scratch_rows_;
  Eigen::MatrixXd relabel_A_, relabel_Av_;
  Eigen::VectorXd relabel_b_;
  Eigen::VectorXd z_lower_, z_upper_, c_lower_, c_upper_;
  std::vector<ConstraintRow> rows_;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<std::vector<NodeCache>> nodes_;
  std::vector<ResetCache> resets_;
  std::vector<int> path_offset_;  // each path constraint's place in NodeCache::path
  Data data_;
  Eigen::VectorXd z_cached_;
  bool cached_ = false;
  Eigen::VectorXd work_in_, work_out_, work_;
  double eval_seconds_ = 0;
  long evaluations_ = 0;
};

}  // namespace eom
