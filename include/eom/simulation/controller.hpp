// What drives a walking robot's inputs u in a domain: nothing, PD loops on
// named inputs, torques as expressions of (t, q, qd), or a hybrid-zero-
// dynamics controller (Westervelt, Grizzle et al., "Feedback Control of
// Dynamic Bipedal Robot Locomotion", 2007, ch. 5-6): virtual constraints
// y = h0(q) - h_d(theta(q)) driven to zero by input-output linearisation,
//   u = (L_g L_f h)^-1 (-L_f^2 h - kp/eps^2 y - kd/eps ydot),
// with L_f^2 h, L_g L_f h from the exact derivatives of h (compiled from the
// user's expressions) and the constrained dynamics of the held contacts.
#pragma once

#include <string>

#include <Eigen/LU>

#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/simulation/expression_program.hpp"

namespace eom {

struct Controller {
  enum class Kind {
    kPassive,  // u = 0
    kPd,       // u = -kp (B^T q - reference) - kd B^T qd, per input (gain 0: the input is off)
    kTorque,   // u = torque(t, q, qd)
    kHzd,      // virtual constraints by input-output linearisation
  } kind = Kind::kPassive;
  Eigen::VectorXd kp, kd, reference;  // kPd: one each per input (nu)
  /// kTorque: inputs (t, q, qd), nu outputs.
  ExpressionProgram torque;
  /// kHzd: inputs (q, qd); outputs y (nu), H = dy/dq (nu x nv, row by row),
  /// qd^T (d^2 y / dq^2) qd (nu), then the phase theta(q).
  ExpressionProgram virtual_constraints;
  double hzd_kp = 0, hzd_kd = 0, epsilon = 1;  // v = -kp/eps^2 y - kd/eps ydot
  /// kHzd with Bezier polynomials: their coefficients (one row per output)
  /// and phase range as the program was compiled from them, after impact
  /// invariance chose alpha_0, alpha_1 and theta+. For reports and peers.
  Eigen::MatrixXd bezier_alpha;
  double theta_plus = 0, theta_minus = 0;
  /// |u_i| <= torque_limit[i] (empty: no limit). Saturation breaks the
  /// linearisation; the zero dynamics hold only while no limit is reached.
  Eigen::VectorXd torque_limit;
};

/// A controller kind's name in files ("passive", "pd", "torque", "hzd") and
/// back (false when `name` is none of them).
const char* controller_kind_name(Controller::Kind kind);
bool controller_kind_from_name(const std::string& name, Controller::Kind& kind);

/// What evaluating a controller needs, allocated once (ControllerWorkspace(model)).
struct ControllerWorkspace {
  explicit ControllerWorkspace(const Model& model, const Controller& controller);
  Eigen::VectorXd inputs, outputs, work;   // program in/out and its workspace
  Eigen::VectorXd y, ydot, kappa, v;       // HZD outputs, rates, drift, command
  double theta = 0;                        // HZD phase
  Eigen::MatrixXd H, decoupling;           // dy/dq; L_g L_f h = H dqdd/du (dqdd/du is Data::qdd_du)
  Eigen::VectorXd a0, zero_input, qdd;     // qdd at u = 0; u = 0; qdd at the computed u
  Eigen::VectorXd actuated_rate;           // B^T qd (kPd)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool qdd_valid = false;                  // qdd holds the constrained qdd at u (kHzd)
  Eigen::VectorXd force;                   // the held contacts' forces at u, stacked rows (kHzd: lambda(0) + dlambda/du u)
};

/// The inputs `controller` gives at (t, q, qd) with `contacts` held (for the
/// HZD controller's constrained dynamics; `options` their stabilisation).
/// No allocation. Throws ArgumentError when the HZD decoupling matrix is
/// singular at the state (saying where).
void compute_controller_inputs(const Model& model, Data& data, const Controller& controller, double t,
                               const VecRef<double>& q, const VecRef<double>& qd, ContactSet contacts,
                               const ConstraintOptions& options, ControllerWorkspace& w, VecX<double>& u);

}  // namespace eom
