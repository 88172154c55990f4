// Periodic gaits: fixed points of the Poincaré map on the section just after
// an impact, by Newton's method, and their stability from the eigenvalues of
// the map's Jacobian (Westervelt et al. 2007, ch. 4; Garcia et al. 1998).
#pragma once

#include <complex>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "eom/simulation/hybrid_system.hpp"

namespace eom {

/// No periodic gait: Newton's method did not converge, a step never ended,
/// or the orbit found breaks a physical check whose policy is `error`.
class GaitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GaitOptions {
  double tolerance = 1e-10;  // |P(z) - z| at the fixed point
  int max_iterations = 30;
  double fd_step = 1e-5;     // central differences for the Jacobian of P (the integrator's 1e-11 noise / h, against h^2)
  double max_step_time = 10; // s a step may take before the guess is called a fall
  /// CVODE steps a step may take (a good one takes a few hundred at the map's
  /// 1e-11 tolerance): a start that falls and chatters against the torque
  /// limits is given up in well under a second instead of crawling to
  /// max_step_time (IntegrationError).
  long max_integrator_steps = 20000;
  /// Called after every Newton iteration with (iteration, |P(z) - z|): progress reports.
  std::function<void(int, double)> progress;
};

/// The section's coordinates: just after a reset into `domain`, the held
/// contacts fix some coordinates (`dependent`, e.g. a planar hip's x, y)
/// given the others (`independent`): z = (q_ind, qd_ind), with the stance
/// contact at the ground's origin and at rest.
struct PoincareSection {
  int domain = 0;
  std::vector<int> independent, dependent;  // coordinate indices
};

struct PeriodicGait {
  PoincareSection section;
  Eigen::VectorXd z;          // the fixed point (q_ind, qd_ind)
  Eigen::VectorXd q, qd;      // the full state there
  double period = 0, step_length = 0, speed = 0;
  Eigen::MatrixXd jacobian;   // dP/dz at the fixed point
  Eigen::VectorXcd eigenvalues;
  double spectral_radius = 0;
  /// The orbit's held contact forces and clearance (StepMetrics over one
  /// step of it, sampled 400 times; NaN where nothing is held or free).
  double min_normal_force = NAN, max_friction_ratio = NAN, min_clearance = NAN;
  /// Checks the orbit breaks under policy `warn` (under `error` the search throws).
  std::vector<CheckViolation> violations;
  bool stable = false;        // all |eigenvalues| < 1, and no check broken
  int iterations = 0;
  std::vector<double> residuals;  // |P(z) - z| per Newton iteration
};

/// Chooses the section for `domain`: the coordinates the held contacts'
/// Jacobian columns can solve for (column-pivoted QR at q), the rest free.
PoincareSection poincare_section(const HybridSystem& system, int domain, const Eigen::VectorXd& q);

/// The full state on the section from z (Newton on the contact positions for
/// the dependent coordinates, the velocity constraint for their rates).
void section_state(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                   const Eigen::VectorXd& q_guess, Eigen::VectorXd& q, Eigen::VectorXd& qd);

/// One step of the Poincaré map: from z through one impact back to the
/// section. Returns P(z); `period` and `step_length` when given. Throws
/// GaitError when the step does not end (within options' time and steps).
Eigen::VectorXd poincare_map(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& q_guess, const GaitOptions& options, double* period = nullptr,
                             double* step_length = nullptr);

/// Newton's method for P(z) = z from the state (q0, qd0) in `domain` (taken
/// onto the section first), then the Jacobian's eigenvalues, and one step of
/// the orbit run with system.checks (the iterations run without them). Throws
/// GaitError when Newton does not converge (saying the last residual) or
/// the orbit breaks a check whose policy is `error` (saying which, where in
/// the step and by how much).
PeriodicGait find_periodic_gait(const HybridSystem& system, int domain, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& qd0, const GaitOptions& options = {});

/// A gait found elsewhere, to check find_periodic_gait's answer against:
/// eom optimize's (the hybrid file it writes records it as `optimum:`).
struct GaitRecord {
  Eigen::VectorXd q, qd;  // its first state, just after the impact
  double period = NAN;    // s, of its first step
  int intervals = 0;      // the collocation intervals of that step; 0: not a collocation's
  bool fitted = false;    // its controller is a Bezier fit of it (not its own variables)
};

/// How far a periodic gait is from a recorded one: the period and the fixed
/// point (on the gait's section) relative to the record's, and one sentence
/// saying whether they agree to `tolerance` and, if not, why.
struct GaitAgreement {
  double period_error = NAN;       // |T - T_record| / T_record
  double fixed_point_error = NAN;  // max |z - z_record| / max |z_record|
  bool agrees = false;
  std::string explanation;
};
GaitAgreement compare_with_record(const PeriodicGait& gait, const GaitRecord& record, double tolerance = 1e-4);

/// dP/dz by central differences with step h.
Eigen::MatrixXd poincare_jacobian(const HybridSystem& system, const PoincareSection& section, const Eigen::VectorXd& z,
                                  const Eigen::VectorXd& q_guess, double h, const GaitOptions& options);

}  // namespace eom
