// A periodic gait as an optimal-control problem (plain data): which domains
// the cycle passes through, how each is transcribed, the bounds and
// constraints a walking robot must respect, and the cost. What
// transcribe_gait (collocation.hpp) turns into a nonlinear program and
// solve_gait (solve_gait.hpp) hands to IPOPT. Hybrid files' `optimize:`
// section (docs/optimization.md) is read into one.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eom/simulation/expression_program.hpp"
#include "eom/simulation/hybrid_system.hpp"

namespace eom {

/// How a domain's dynamics become algebraic constraints between nodes.
enum class Transcription {
  kHermiteSimpson,  // separated form: a midpoint node per interval, 4th order (Kelly 2017, sec. 4)
  kTrapezoidal,     // 2nd order
};
/// "hermite_simpson", "trapezoidal" and back (false when unknown).
const char* transcription_name(Transcription transcription);
bool transcription_from_name(const std::string& name, Transcription& transcription);

/// A contact at least `height` above the ground at fraction `at` (0..1) of
/// its phase (at the node nearest it): swing-foot clearance; at < 0: at every
/// node between the phase's ends (height may be negative: how far a
/// kneeless walker's foot may scuff).
struct Clearance {
  int contact = -1;
  double height = 0;  // m
  double at = 0.5;
};

/// One domain's stretch of the cycle, ended by a transition.
struct GaitPhase {
  int domain = 0;      // into system.domains
  int transition = 0;  // into system.transitions: ends this phase and starts the next (the last one closes the cycle)
  int intervals = 20;
  Transcription transcription = Transcription::kHermiteSimpson;
  /// Its duration, s; equal bounds fix it.
  double duration_min = 0.5, duration_max = 0.5;
  /// The step at its end: the striking contact ahead of the first contact
  /// the transition releases, along the ground (m); unbounded: free.
  double step_min = -std::numeric_limits<double>::infinity();
  double step_max = std::numeric_limits<double>::infinity();
  std::vector<Clearance> clearance;
  /// FROST's formulation (Hereid & Ames, IROS 2017), with a state-based
  /// phase: at every node the actuated quantities B^T q equal Bezier
  /// polynomials of degree hzd_degree in s = (theta(q) - theta+) / (theta- -
  /// theta+), theta+ and theta- the phase at the first and last node, whose
  /// coefficients are variables: the answer is an HZD controller. < 0: none.
  int hzd_degree = -1;
  /// theta(q): inputs q, outputs theta and its gradient; it must grow over
  /// the phase (a row keeps theta- - theta+ >= 1e-3).
  ExpressionProgram hzd_phase;
  std::string hzd_phase_text;  // as the file wrote it (for writing controllers)
  /// Without virtual constraints but with a phase: the degree of the Bezier
  /// fit of the optimal trajectory that a written controller follows.
  int hzd_fit_degree = 5;
};

/// g(t, q, qd, u) within [lower, upper] at every node of phase `phase`
/// (-1: of every phase). The program's inputs are (t, q, qd, u), its
/// outputs g and then g's gradient by each input, in that order.
struct PathConstraint {
  std::string name;
  ExpressionProgram program;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  int phase = -1;
};

/// The cost: input_weight * integral of |u|^2 dt over the cycle, plus
/// integrand_weight * the integral of `integrand` (a program like a
/// PathConstraint's: inputs (t, q, qd, u), outputs L and its gradient).
struct GaitObjective {
  double input_weight = 1;
  ExpressionProgram integrand;
  double integrand_weight = 1;
};

struct GaitProblem {
  HybridSystem system;
  std::vector<GaitPhase> phases;
  /// Bounds at every node (empty: none; u: the model's effort limits where
  /// it has them).
  Eigen::VectorXd q_lower, q_upper, qd_lower, qd_upper, u_lower, u_upper;
  /// The held contacts push: their normal force at least this (N) at every
  /// node; and stay inside the friction cone (the system's coefficients).
  double min_normal_force = 0;
  bool friction_cone = true;
  /// Average speed over the cycle (the steps' lengths over the durations), m/s.
  double speed_min = -std::numeric_limits<double>::infinity();
  double speed_max = std::numeric_limits<double>::infinity();
  std::vector<PathConstraint> constraints;
  GaitObjective objective;
  /// Coordinates left free by the reset that closes the cycle: a gait
  /// repeats up to where it is on the ground. Empty: the translations along
  /// the ground (prismatic joints at the root whose axis lies in the
  /// ground), which translation_coordinates() finds.
  std::vector<int> periodic_except;
  bool periodic_except_given = false;
};

/// The coordinates of `model` that translate the whole robot along the
/// ground: prismatic joints with only prismatic joints above them and their
/// axis perpendicular to the ground's normal.
std::vector<int> translation_coordinates(const Model& model, const Ground& ground);

/// Samples of one phase's motion: columns of q, qd, u (and the held
/// contacts' forces, stacked contact rows) at times t (s, from the phase's
/// start).
struct PhaseTrajectory {
  double duration = 0;
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, u, contact_force;
  /// With virtual constraints: their Bezier coefficients (one row per input)
  /// and the phase at the first and last node.
  Eigen::MatrixXd alpha;
  double theta_plus = 0, theta_minus = 0;
};

/// The Bernstein polynomials of degree n at s (n + 1 values) and their
/// derivatives by s.
void bezier_basis(int n, double s, double* b, double* db);

/// A starting point for the solver: one trajectory per phase, interpolated
/// linearly to the nodes.
struct GaitGuess {
  std::vector<PhaseTrajectory> phases;
};

/// The straight line from q_start to q_end in `duration` (qd constant, u = 0),
/// for every phase: the guess of Kelly's examples.
GaitGuess straight_line_guess(const GaitProblem& problem, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_end);

/// The system's own motion as the guess, where it walks: problem.system run
/// from (q0, qd0) in the first phase's domain with its controllers through
/// one impact per phase (`options`: its integrator and budgets), each phase's
/// samples from its start to its impact. Throws ArgumentError, saying what
/// happened, when the run does not pass through the problem's phases in
/// order (a fall, another transition, no impact before options.t_final).
GaitGuess simulation_guess(const GaitProblem& problem, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                           SimulationOptions options);

}  // namespace eom
