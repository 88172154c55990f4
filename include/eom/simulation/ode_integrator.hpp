// Integration of x' = f(t, x) with event location, by SUNDIALS CVODE (the
// field's variable-order, variable-step integrator with root finding): the
// continuous half of a hybrid simulation. A thin owner of CVODE's objects.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace eom {

/// The integrator failed (too much work, step size underflow, a NaN from the
/// right-hand side): the message says at what time and state.
class IntegrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IntegratorOptions {
  double rtol = 1e-8;    // relative tolerance
  double atol = 1e-10;   // absolute tolerance, every component
  double max_step = 0;   // largest step, s (0: no limit)
  long max_steps = 500000;  // steps per call to advance() before giving up
  /// Adams-Moulton with fixed-point iteration (non-stiff mechanics, no
  /// Jacobian), or BDF with a dense Newton solve (stiff: high gains).
  enum class Method { kAdams, kBdf } method = Method::kAdams;
};

class OdeIntegrator {
 public:
  using Vector = Eigen::VectorXd;
  using ConstRef = Eigen::Ref<const Eigen::VectorXd>;
  using Ref = Eigen::Ref<Eigen::VectorXd>;
  /// x' = f(t, x): writes xdot. May throw; the exception reaches advance()'s caller.
  using Rhs = std::function<void(double t, ConstRef x, Ref xdot)>;
  /// Event functions g(t, x) (nroots of them): an event is a zero crossing.
  using Roots = std::function<void(double t, ConstRef x, Ref g)>;

  /// `direction[i]`: +1 only rising crossings of g_i, -1 only falling, 0 both.
  OdeIntegrator(int n, Rhs f, int nroots, Roots g, std::vector<int> direction, const IntegratorOptions& options = {});
  ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  /// Starts (or restarts after a reset) at (t0, x0). `first_step` (s): the
  /// first step to try; 0 lets CVODE estimate it (after a jump in the state).
  void reset(double t0, const ConstRef& x0, double first_step = 0);
  /// The size of the last step taken (0 before any).
  double last_step() const;

  struct Stop {
    double t = 0;            // where it stopped
    bool event = false;      // an event function crossed zero at t
    std::vector<int> fired;  // per event function: +1 rising, -1 falling, 0 not
    bool out_of_steps = false;  // the step limit (set_step_limit) was reached before t_out: t is where
  };
  /// Integrates towards t_out; stops at t_out or at the first event (located
  /// by CVODE's root finding to within ~1e-14 |t| of its time).
  Stop advance(double t_out);

  /// The state where the integrator is (after advance()).
  const Vector& state() const { return x_; }
  /// The state at any t within the last step (CVODE's interpolant).
  void interpolate(double t, Ref x) const;

  /// Steps taken since the first reset() (all resets included).
  long steps() const;
  /// A budget of steps (counted as steps() counts them): advance() stops
  /// with out_of_steps when it is spent. -1: none. (IntegratorOptions::
  /// max_steps, the most steps one advance() may take, is an error instead.)
  void set_step_limit(long steps);
  /// The end of CVODE's last internal step (>= the time advance() returned:
  /// at an event, the step that went past it).
  double current_time() const;
  long rhs_evaluations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Vector x_;
};

}  // namespace eom
