// Virtual constraints of a hybrid-zero-dynamics controller, as the walking
// literature writes them (Westervelt, Grizzle, Chevallereau, Choi & Morris,
// "Feedback Control of Dynamic Bipedal Robot Locomotion", CRC 2007, ch. 6):
//   y = h0(q) - h_d(theta(q)),
// h0 the actuated quantities to control, theta a phase variable that grows
// monotonically over a step, h_d Bezier polynomials in
// s = (theta - theta+) / (theta- - theta+) or any expressions of theta.
// Symbolic (GiNaC): the controller gets their exact derivatives, compiled.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "eom/simulation/hybrid_system.hpp"

namespace eom {

struct VirtualConstraints {
  std::vector<GiNaC::symbol> q, qd;  // the model's coordinates and velocities (inputs of the compiled programs)
  GiNaC::ex phase;                   // theta(q)
  std::vector<GiNaC::ex> actuated;   // h0(q), one per input
  /// h_d as Bezier polynomials: one row of M + 1 coefficients per output ...
  Eigen::MatrixXd alpha;
  double theta_plus = 0, theta_minus = 1;  // the phase at the start and the end of a step
  /// ... or, when alpha is empty, expressions of `theta`.
  std::vector<GiNaC::ex> desired;
  GiNaC::symbol theta{"theta"};

  /// h_d(theta(q)), one per output.
  std::vector<GiNaC::ex> desired_of_q() const;
};

/// The program Controller::virtual_constraints evaluates: y, dy/dq, qd' d2y/dq2 qd, theta.
ExpressionProgram compile_virtual_constraints(const VirtualConstraints& vc);

/// What make_impact_invariant found: the end of a step on the zero dynamics
/// and where the impact sends it (velocities per unit phase rate at the end).
struct ImpactInvariance {
  Eigen::VectorXd q_minus, qd_minus;  // theta = theta-, y = 0, ydot = 0, the held contacts on the ground
  Eigen::VectorXd q_plus, qd_plus;    // after the impact and the relabelling
  double guard_height = 0;            // the striking point's height at q_minus (should be 0)
};

/// Makes Bezier virtual constraints invariant under the impact of
/// `transition` (Westervelt et al. 2007, Thm 6.5 and eq. 6.60-6.61): from
/// the step's end (alpha_M, alpha_{M-1}, theta-) it finds q- (y = 0, the held
/// contacts at the ground's point), its velocity on the zero dynamics, and
/// sets theta+ = theta(q+), alpha_0 = h0(q+) and alpha_1 so that ydot = 0
/// after the impact: the zero dynamics' surface maps into itself, and a gait
/// of them is a gait of the whole robot. Needs one degree of underactuation
/// (nu + 1 + held rows = nv) and M >= 3. `q_guess` starts the search for q-.
/// Throws ArgumentError saying what fails (no q-, the striking point off the
/// ground at q-, a phase that does not advance through the impact).
ImpactInvariance make_impact_invariant(VirtualConstraints& vc, const HybridSystem& system, int transition,
                                       const Eigen::VectorXd& q_guess);

}  // namespace eom
