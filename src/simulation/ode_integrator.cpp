#include "eom/simulation/ode_integrator.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <fmt/format.h>

namespace eom {

struct OdeIntegrator::Impl {
  int n = 0, nroots = 0;
  Rhs f;
  Roots g;
  std::vector<int> direction;
  IntegratorOptions options;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* cvode = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver linear = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  bool started = false;
  long steps_before = 0;  // steps of the integrations before the last reset
  long step_limit = -1;   // set_step_limit
  realtype t_last = 0;    // where advance() last returned (state() is there)
  std::exception_ptr error;  // thrown by f or g inside CVODE: rethrown after it returns
  std::string cvode_message;

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->n);
      Eigen::Map<Eigen::VectorXd> xd(N_VGetArrayPointer(ydot), self->n);
      self->f(t, x, xd);
      return xd.allFinite() ? 0 : 1;  // > 0: recoverable, CVODE retries a smaller step
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  static int roots(realtype t, N_Vector y, realtype* gout, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->n);
      Eigen::Map<Eigen::VectorXd> g(gout, self->nroots);
      self->g(t, x, g);
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  static void on_error(int, const char*, const char*, char* message, void* data) {
    static_cast<Impl*>(data)->cvode_message = message;
  }
};

namespace {
// CVodeGetReturnFlagName returns a string it allocated for the caller to free
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "unknown flag";
  std::free(name);
  return out;
}

void check(int flag, const char* what) {
  if (flag < 0) throw IntegrationError(fmt::format("CVODE: {} failed ({})", what, flag_name(flag)));
}
}  // namespace

OdeIntegrator::OdeIntegrator(int n, Rhs f, int nroots, Roots g, std::vector<int> direction, const IntegratorOptions& options)
    : impl_(std::make_unique<Impl>()), x_(Vector::Zero(n)) {
  Impl& m = *impl_;
  m.n = n;
  m.nroots = nroots;
  m.f = std::move(f);
  m.g = std::move(g);
  m.direction = std::move(direction);
  m.direction.resize(static_cast<std::size_t>(nroots), 0);
  m.options = options;
  if (!(options.rtol > 0) || !(options.atol > 0)) throw IntegrationError("tolerances must be positive");
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.context);
  if (m.y == nullptr) throw IntegrationError("CVODE: N_VNew_Serial failed");
  const bool bdf = options.method == IntegratorOptions::Method::kBdf;
  m.cvode = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, m.context);
  if (m.cvode == nullptr) throw IntegrationError("CVODE: CVodeCreate failed");
}

OdeIntegrator::~OdeIntegrator() {
  Impl& m = *impl_;
  if (m.cvode != nullptr) CVodeFree(&m.cvode);
  if (m.nonlinear != nullptr) SUNNonlinSolFree(m.nonlinear);
  if (m.linear != nullptr) SUNLinSolFree(m.linear);
  if (m.A != nullptr) SUNMatDestroy(m.A);
  if (m.y != nullptr) N_VDestroy(m.y);
  if (m.context != nullptr) SUNContext_Free(&m.context);
}

double OdeIntegrator::last_step() const {
  realtype h = 0;
  if (impl_->started) CVodeGetLastStep(impl_->cvode, &h);
  return h;
}

void OdeIntegrator::reset(double t0, const ConstRef& x0, double first_step) {
  Impl& m = *impl_;
  if (x0.size() != m.n) throw IntegrationError(fmt::format("initial state has {} entries, the system {}", x0.size(), m.n));
  if (!x0.allFinite()) throw IntegrationError(fmt::format("initial state at t = {} is not finite", t0));
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(m.y), m.n) = x0;
  x_ = x0;
  m.t_last = t0;
  if (!m.started) {
    check(CVodeInit(m.cvode, &Impl::rhs, t0, m.y), "CVodeInit");
    check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(m.cvode, &Impl::on_error, &m), "CVodeSetErrHandlerFn");
    check(CVodeSStolerances(m.cvode, m.options.rtol, m.options.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(m.cvode, m.options.max_steps), "CVodeSetMaxNumSteps");
    if (m.options.max_step > 0) check(CVodeSetMaxStep(m.cvode, m.options.max_step), "CVodeSetMaxStep");
    if (m.options.method == IntegratorOptions::Method::kBdf) {
      m.A = SUNDenseMatrix(m.n, m.n, m.context);
      m.linear = SUNLinSol_Dense(m.y, m.A, m.context);
      check(CVodeSetLinearSolver(m.cvode, m.linear, m.A), "CVodeSetLinearSolver");
    } else {
      m.nonlinear = SUNNonlinSol_FixedPoint(m.y, 0, m.context);
      check(CVodeSetNonlinearSolver(m.cvode, m.nonlinear), "CVodeSetNonlinearSolver");
    }
    if (m.nroots > 0) {
      check(CVodeRootInit(m.cvode, m.nroots, &Impl::roots), "CVodeRootInit");
      check(CVodeSetRootDirection(m.cvode, m.direction.data()), "CVodeSetRootDirection");
      check(CVodeSetNoInactiveRootWarn(m.cvode), "CVodeSetNoInactiveRootWarn");
    }
    m.started = true;
  } else {
    long n = 0;
    CVodeGetNumSteps(m.cvode, &n);  // CVodeReInit counts from 0 again
    m.steps_before += n;
    check(CVodeReInit(m.cvode, t0, m.y), "CVodeReInit");
  }
  check(CVodeSetInitStep(m.cvode, first_step), "CVodeSetInitStep");  // 0: CVODE's own estimate
}

OdeIntegrator::Stop OdeIntegrator::advance(double t_out) {
  Impl& m = *impl_;
  if (!m.started) throw IntegrationError("advance() before reset()");
  realtype t = 0;
  m.error = nullptr;
  m.cvode_message.clear();
  // the step budget: this call may take what is left of it, if less than max_steps
  bool soft = false;
  long limit = m.options.max_steps;
  if (m.step_limit >= 0) {
    const long left = m.step_limit - steps();
    if (left <= 0) {
      Stop stop;
      stop.t = m.t_last;
      stop.fired.assign(static_cast<std::size_t>(m.nroots), 0);
      stop.out_of_steps = true;
      return stop;
    }
    if (left < limit) {
      limit = left;
      soft = true;
    }
  }
  check(CVodeSetMaxNumSteps(m.cvode, limit), "CVodeSetMaxNumSteps");
  const int flag = CVode(m.cvode, t_out, m.y, &t, CV_NORMAL);
  Eigen::Map<const Eigen::VectorXd> y(N_VGetArrayPointer(m.y), m.n);
  x_ = y;
  m.t_last = t;
  if (m.error) std::rethrow_exception(m.error);
  if (flag == CV_TOO_MUCH_WORK && soft) {
    Stop stop;
    stop.t = t;
    stop.fired.assign(static_cast<std::size_t>(m.nroots), 0);
    stop.out_of_steps = true;
    return stop;
  }
  if (flag < 0) {
    realtype now = 0;
    CVodeGetCurrentTime(m.cvode, &now);
    std::string state;
    for (int k = 0; k < m.n && k < 12; ++k) state += fmt::format("{}{:.6g}", k > 0 ? ", " : "", y[k]);
    if (m.n > 12) state += ", ...";
    throw IntegrationError(fmt::format("the integrator failed at t = {:.9g} s, state ({}): {} ({})", now, state,
                                       m.cvode_message.empty() ? "CVODE gave up" : m.cvode_message, flag_name(flag)));
  }
  Stop stop;
  stop.t = t;
  stop.fired.assign(static_cast<std::size_t>(m.nroots), 0);
  if (flag == CV_ROOT_RETURN) {
    stop.event = true;
    check(CVodeGetRootInfo(m.cvode, stop.fired.data()), "CVodeGetRootInfo");
  }
  return stop;
}

void OdeIntegrator::interpolate(double t, Ref x) const {
  const Impl& m = *impl_;
  N_Vector out = N_VMake_Serial(m.n, x.data(), m.context);
  const int flag = CVodeGetDky(m.cvode, t, 0, out);
  N_VDestroy(out);
  check(flag, "CVodeGetDky (interpolating outside the last step)");
}

long OdeIntegrator::steps() const {
  long n = 0;
  if (impl_->started) CVodeGetNumSteps(impl_->cvode, &n);
  return impl_->steps_before + n;
}

void OdeIntegrator::set_step_limit(long steps) { impl_->step_limit = steps; }

double OdeIntegrator::current_time() const {
  realtype t = 0;
  if (impl_->started) CVodeGetCurrentTime(impl_->cvode, &t);
  return t;
}

long OdeIntegrator::rhs_evaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->cvode, &n);
  return n;
}

}  // namespace eom
