#include "eom/simulation/hybrid_system.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "eom/core/check.hpp"
#include "eom/algorithm/energy.hpp"
#include "check_margins.hpp"

namespace eom {
using detail::CheckMargins;
using detail::contact_split;

Ground Ground::level(const Model& model, double height) {
  Ground g;
  g.normal = ground_normal(model);
  g.point = height * g.normal;
  return g;
}

Vec3<double> Ground::forward() const {
  Vec3<double> f = Vec3<double>::UnitX() - normal.x() * normal;
  if (f.norm() < 1e-12) f = Vec3<double>::UnitY() - normal.y() * normal;  // gravity along x
  return f.normalized();
}

Ground Ground::sloped(const Model& model, double angle) {
  Ground g;
  const Vec3<double> up = ground_normal(model);
  g.normal = up;
  g.normal = std::cos(angle) * up + std::sin(angle) * g.forward();
  return g;
}

int first_contact(const Model& model, ContactSet set) {
  for (int c = 0; c < model.ncontact; ++c) {
    if (set.contains(c)) return c;
  }
  return -1;
}

int striking_contact(const Model& model, const Transition& transition) {
  return transition.guard_contact >= 0 ? transition.guard_contact : first_contact(model, transition.arriving);
}

double step_length(const HybridSystem& system, const HybridEvent& event) {
  const Model& model = system.model;
  const Transition& tr = system.transitions[static_cast<std::size_t>(event.transition)];
  const int behind = first_contact(model, tr.releasing), ahead = striking_contact(model, tr);
  if (behind < 0 || ahead < 0) return 0;
  Data data(model);
  compute_contact_kinematics(model, data, event.q, event.qd_minus);
  return system.ground.forward().dot(data.contact_p_W.col(ahead) - data.contact_p_W.col(behind));
}

namespace {

void check_system(const HybridSystem& s, int domain0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
  const Model& m = s.model;
  if (m.nq != m.nv) throw ArgumentError("simulate: models with free joints (nq != nv) are not simulated yet");
  detail::check_size("simulate", "q0", q0.size(), "nq", m.nq);
  detail::check_size("simulate", "qd0", qd0.size(), "nv", m.nv);
  const int nd = static_cast<int>(s.domains.size());
  if (domain0 < 0 || domain0 >= nd) throw ArgumentError(fmt::format("simulate: the first domain {} is not one of the {}", domain0, nd));
  for (const Domain& d : s.domains) {
    const Controller& c = d.controller;
    const std::string where = "simulate: domain '" + d.name + "': ";
    if (c.kind == Controller::Kind::kPd && (c.kp.size() != m.nu || c.kd.size() != m.nu || c.reference.size() != m.nu)) {
      throw ArgumentError(where + "PD gains and reference need nu = " + std::to_string(m.nu) + " entries");
    }
    if (c.kind == Controller::Kind::kTorque && (c.torque.num_inputs() != 1 + m.nq + m.nv || c.torque.num_outputs() != m.nu)) {
      throw ArgumentError(where + "the torque program needs inputs (t, q, qd) and nu outputs");
    }
    if (c.kind == Controller::Kind::kHzd &&
        (m.nu == 0 || c.virtual_constraints.num_inputs() != 2 * m.nv || c.virtual_constraints.num_outputs() != m.nu * (m.nv + 2) + 1)) {
      throw ArgumentError(where + "the virtual constraints program needs inputs (q, qd) and outputs (y, dy/dq, qd' d2y/dq2 qd, theta)");
    }
    if (c.torque_limit.size() != 0 && c.torque_limit.size() != m.nu) throw ArgumentError(where + "torque limits need nu entries");
  }
  for (const Transition& t : s.transitions) {
    if (t.from < 0 || t.from >= nd || t.to < 0 || t.to >= nd) throw ArgumentError("simulate: a transition names a domain that is not there");
    if (t.guard_contact >= m.ncontact || (t.guard_contact < 0 && t.guard.num_outputs() != 1)) {
      throw ArgumentError("simulate: a transition's guard names no contact and has no expression");
    }
    if (t.guard_contact < 0 && t.guard.num_inputs() != 2 * m.nv) throw ArgumentError("simulate: a guard expression needs inputs (q, qd)");
    if (t.relabel && m.relabel.empty()) throw ArgumentError("simulate: a transition relabels, but the model has no relabel map");
    if (t.guard_contact >= 0 && s.domains[static_cast<std::size_t>(t.from)].contacts.contains(t.guard_contact)) {
      throw ArgumentError("simulate: the guard's contact '" + m.contact_name[static_cast<std::size_t>(t.guard_contact)] +
                          "' is held in domain '" + s.domains[static_cast<std::size_t>(t.from)].name + "': it cannot come down to the ground");
    }
  }
}

}  // namespace

const char* run_end_name(RunEnd end) {
  switch (end) {
    case RunEnd::kTime: return "tf";
    case RunEnd::kSteps: return "steps";
    case RunEnd::kIntegratorBudget: return "integrator step budget";
    case RunEnd::kEventBudget: return "event budget";
  }
  return "";
}

std::optional<CheckPolicy> parse_check_policy(std::string_view name) {
  if (name == "error") return CheckPolicy::kError;
  if (name == "warn") return CheckPolicy::kWarn;
  if (name == "off") return CheckPolicy::kOff;
  return std::nullopt;
}

const std::vector<std::string>& PhysicalChecks::names() {
  static const std::vector<std::string> kNames = {"lift_off", "slip", "penetration", "impact", "fall", "joint_limits", "start"};
  return kNames;
}

const CheckPolicy* PhysicalChecks::policy(std::string_view name) const {
  const CheckPolicy* slots[] = {&lift_off, &slip, &penetration, &impact, &fall, &joint_limits, &start};  // in names() order
  for (std::size_t k = 0; k < names().size(); ++k) {
    if (names()[k] == name) return slots[k];
  }
  return nullptr;
}

CheckPolicy* PhysicalChecks::policy(std::string_view name) {
  return const_cast<CheckPolicy*>(static_cast<const PhysicalChecks*>(this)->policy(name));
}

namespace {

void check_options(const SimulationOptions& o) {
  if (!(std::isfinite(o.t_final) && o.t_final >= 0)) throw ArgumentError(fmt::format("simulate: tf must be a finite time >= 0 s, not {:.6g}", o.t_final));
  if (!(std::isfinite(o.sample_dt) && o.sample_dt > 0)) {
    throw ArgumentError(fmt::format("simulate: dt (the time between samples) must be positive and finite, not {:.6g}", o.sample_dt));
  }
  if (o.max_events < -1) throw ArgumentError(fmt::format("simulate: steps must be >= 0 (or -1: no limit), not {}", o.max_events));
  if (o.step_budget <= 0 || o.event_budget <= 0 || o.sample_budget <= 0) throw ArgumentError("simulate: the budgets must be positive");
  if (o.max_events > o.event_budget) {
    throw ArgumentError(fmt::format("simulate: {} steps asked, beyond the budget of {} impacts a run", o.max_events, o.event_budget));
  }
  if (o.t_final / o.sample_dt > static_cast<double>(o.sample_budget)) {
    throw ArgumentError(fmt::format("simulate: tf / dt = {:.3g} / {:.3g} = {:.3g} samples, beyond the budget of {} (a larger dt or a shorter tf)",
                                    o.t_final, o.sample_dt, o.t_final / o.sample_dt, o.sample_budget));
  }
  const IntegratorOptions& i = o.integrator;
  if (!(std::isfinite(i.rtol) && i.rtol > 0) || !(std::isfinite(i.atol) && i.atol > 0)) {
    throw ArgumentError(fmt::format("simulate: the tolerances must be positive and finite (rtol {:.3g}, atol {:.3g})", i.rtol, i.atol));
  }
  if (!(std::isfinite(i.max_step) && i.max_step >= 0)) throw ArgumentError(fmt::format("simulate: max_step must be >= 0 s (0: no limit), not {:.6g}", i.max_step));
  if (i.max_steps <= 0) throw ArgumentError("simulate: the integrator's max_steps must be positive");
}

void check_checks(const HybridSystem& s) {
  const Model& m = s.model;
  const PhysicalChecks& c = s.checks;
  if (c.fall_link >= m.nlink) throw ArgumentError(fmt::format("simulate: the fall check's link {} is not one of the model's {}", c.fall_link, m.nlink));
  for (const double x : {c.penetration_tolerance, c.start_tolerance}) {
    if (!(std::isfinite(x) && x >= 0)) throw ArgumentError(fmt::format("simulate: a check's tolerance must be >= 0 and finite, not {:.6g}", x));
  }
  if (!std::isfinite(c.fall_height)) throw ArgumentError("simulate: the fall height is not finite");
  for (int k = 0; k < m.ncontact; ++k) {
    if (!(s.friction(k) >= 0)) throw ArgumentError(fmt::format("simulate: the friction coefficient of '{}' must be >= 0, not {:.6g}", m.contact_name[static_cast<std::size_t>(k)], s.friction(k)));
  }
}

// One run of simulate(): the system, CVODE, and the state they share.
class HybridRun {
 public:
  HybridRun(const HybridSystem& system, const SimulationOptions& options)
      : s_(system),
        m_(system.model),
        o_(options),
        n_(system.model.nv),
        nt_(static_cast<int>(system.transitions.size())),
        data_(system.model),
        u_(Eigen::VectorXd::Zero(system.model.nu)),
        force_(Eigen::VectorXd::Zero(system.model.ncontact_row)),
        margins_(system),
        g_(Eigen::VectorXd::Zero(margins_.size())),
        ode_(
            2 * n_, [this](double t, OdeIntegrator::ConstRef x, OdeIntegrator::Ref xd) { rhs(t, x, xd); }, nt_ + margins_.size(),
            [this](double t, OdeIntegrator::ConstRef x, OdeIntegrator::Ref g) { roots(t, x, g); }, directions(), bounded(options.integrator)) {
    for (std::size_t k = 0; k < s_.domains.size(); ++k) {
      workspaces_.emplace_back(m_, s_.domains[k].controller);
      forces_needed_.push_back(margins_.needs_forces(static_cast<int>(k)));
    }
    for (const Transition& tr : s_.transitions) guard_work_.emplace_back(tr.guard.workspace_size());
    ode_.set_step_limit(o_.step_budget);
  }

  HybridTrajectory run(int domain0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0);

 private:
  // CVODE's first step, estimated towards a far sample time (dt: 1e299), can
  // be absurd and pass its error test: no step of a robot's motion is longer
  // than kMaxStep unless the file says so
  static constexpr double kMaxStep = 1;  // s
  static IntegratorOptions bounded(IntegratorOptions o) {
    if (o.max_step == 0) o.max_step = kMaxStep;
    return o;
  }
  std::vector<int> directions() const {
    std::vector<int> d;
    for (const Transition& tr : s_.transitions) d.push_back(tr.guard_contact >= 0 ? -1 : tr.guard_direction);
    d.resize(static_cast<std::size_t>(nt_ + margins_.size()), -1);  // a check fails as its margin falls through zero
    return d;
  }
  const Domain& domain() const { return s_.domains[static_cast<std::size_t>(domain_)]; }
  Vec3<double> contact_point(int c) const { return contact_point_W(m_, data_, c); }
  double contact_height(int c) const { return s_.ground.height_of(contact_point(c)); }
  // a guard's value, after forward kinematics into data
  double guard_value(int k, const OdeIntegrator::ConstRef& x) {
    const Transition& tr = s_.transitions[static_cast<std::size_t>(k)];
    if (tr.guard_contact >= 0) return contact_height(tr.guard_contact);
    double g = 0;
    tr.guard.evaluate(x.data(), &g, guard_work_[static_cast<std::size_t>(k)].data());
    return g;
  }
  std::string guard_name(const Transition& tr) const {
    return tr.guard_contact >= 0 ? "contact '" + m_.contact_name[static_cast<std::size_t>(tr.guard_contact)] + "'" : std::string("the guard expression");
  }
  // the striking point at least min_step ahead of the first released contact, along the ground
  bool far_enough(const Transition& tr) const {
    const int behind = first_contact(m_, tr.releasing), ahead = striking_contact(m_, tr);
    return !std::isfinite(tr.min_step) || behind < 0 || ahead < 0 ||
           s_.ground.forward().dot(contact_point(ahead) - contact_point(behind)) >= tr.min_step;
  }
  const ControllerWorkspace* inputs(double t, const OdeIntegrator::ConstRef& x) {
    ControllerWorkspace& w = workspaces_[static_cast<std::size_t>(domain_)];
    compute_controller_inputs(m_, data_, domain().controller, t, x.head(n_), x.tail(n_), domain().contacts, s_.stabilisation, w, u_);
    return &w;
  }
  // u and the held contacts' forces at x (the constrained dynamics at u)
  void forces(double t, const OdeIntegrator::ConstRef& x) {
    const ControllerWorkspace* w = inputs(t, x);
    if (domain().contacts.empty()) {
      force_.setZero();
      return;
    }
    if (w->qdd_valid) {  // the HZD controller's solve has them already
      force_ = w->force;
      return;
    }
    compute_constrained_dynamics(m_, data_, x.head(n_), x.tail(n_), u_, domain().contacts, s_.stabilisation);
    force_ = data_.contact_force;
  }
  void rhs(double t, OdeIntegrator::ConstRef x, OdeIntegrator::Ref xd) {
    ++rhs_count_;
    if (!x.allFinite()) {  // a trial step that overflowed: CVODE retries a smaller one (the dynamics would blame the model)
      xd.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    try {
      const ControllerWorkspace* w = inputs(t, x);
      xd.head(n_) = x.tail(n_);
      if (w->qdd_valid) {
        xd.tail(n_) = w->qdd;  // the HZD controller solved the constrained dynamics already
      } else {
        xd.tail(n_) = compute_constrained_dynamics(m_, data_, x.head(n_), x.tail(n_), u_, domain().contacts, s_.stabilisation);
      }
    } catch (const ArgumentError& e) {
      // at a trial state of CVODE's (an accepted state was checked by the
      // samples): a recoverable failure, so that it tries a smaller step;
      // if none works, the integrator's error says this
      rhs_failure_ = fmt::format("at t = {:.9g}: {}", t, e.what());
      xd.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
  // the checks' margins at x into g_ (forces and inputs as they need, then world kinematics)
  void margins(double t, const OdeIntegrator::ConstRef& x, bool all_forces) {
    if (all_forces || forces_needed_[static_cast<std::size_t>(domain_)]) {
      forces(t, x);
    } else if (margins_.needs_inputs()) {
      inputs(t, x);
    }
    compute_forward_kinematics(m_, data_, x.head(n_));  // the dynamics leave root-relative poses
    margins_.evaluate(domain_, data_, force_, x.head(n_), x.tail(n_), u_, g_);
  }
  void roots(double t, OdeIntegrator::ConstRef x, OdeIntegrator::Ref g) {
    ++guard_count_;
    if (!x.allFinite()) {
      g.setOnes();
      return;
    }
    margins(t, x, false);
    for (int k = 0; k < nt_; ++k) {
      g[k] = s_.transitions[static_cast<std::size_t>(k)].from == domain_ ? guard_value(k, x) : 1.0;  // inactive: never crosses
    }
    g.tail(margins_.size()) = g_;
  }
  void sample(double t, const Eigen::VectorXd& x);
  void enter(double t, const Eigen::VectorXd& x);
  void fail(CheckViolation v, CheckPolicy policy, int key);
  void check_located(int k, double t, const Eigen::VectorXd& x);
  void check_impact_event(const HybridEvent& e, ContactSet closed, ContactSet released);

  const HybridSystem& s_;
  const Model& m_;
  const SimulationOptions& o_;
  const int n_, nt_;
  Data data_;
  Eigen::VectorXd u_, force_;
  CheckMargins margins_;
  Eigen::VectorXd g_;
  std::vector<ControllerWorkspace> workspaces_;
  std::vector<bool> forces_needed_;
  std::vector<Eigen::VectorXd> guard_work_;
  int domain_ = 0;
  double t_enter_ = 0;
  long rhs_count_ = 0, guard_count_ = 0;
  std::string rhs_failure_;  // the last right-hand side the dynamics refused
  HybridTrajectory out_;
  std::map<int, std::size_t> warned_;  // check key -> out_.warnings index
  OdeIntegrator ode_;
};

// key of a check in warned_: margins by index, the others after them
constexpr int kStartKey = 1 << 20, kImpactKey = 2 << 20;

void HybridRun::fail(CheckViolation v, CheckPolicy policy, int key) {
  if (policy == CheckPolicy::kOff) return;
  if (policy == CheckPolicy::kError) throw PhysicsError(std::move(v));
  const auto it = warned_.find(key);
  if (it == warned_.end()) {
    warned_[key] = out_.warnings.size();
    out_.warnings.push_back(std::move(v));
    return;
  }
  CheckViolation& w = out_.warnings[it->second];
  if (v.worst < w.worst) {  // the worst seen, from the first time
    const double first = w.t;
    w = std::move(v);
    w.t = first;
  }
}

// a margin's root: its value past the crossing, at the end of CVODE's step
void HybridRun::check_located(int k, double t, const Eigen::VectorXd& x) {
  const CheckMargins::Item& item = margins_.item(k);
  if (item.policy == CheckPolicy::kOff) return;
  const double t_end = ode_.current_time();
  double value = g_[k], at = t;
  if (t_end > t) {
    Eigen::VectorXd x_end(2 * n_);
    ode_.interpolate(t_end, x_end);
    margins(t_end, x_end, false);
    if (g_[k] < 0) {
      value = g_[k];
      at = t_end;
    } else {
      margins(t, x, false);
    }
  } else {
    margins(t, x, false);
  }
  CheckViolation v = margins_.violation(k, std::min(value, -0.0), at, data_, force_);
  v.t = t;
  if (at > t) v.message += fmt::format(" (failing from t = {:.6g} s)", t);
  fail(std::move(v), item.policy, k);
}

void HybridRun::sample(double t, const Eigen::VectorXd& x) {
  margins(t, x, true);  // the inputs, the held contacts' forces, world kinematics
  const bool hzd = domain().controller.kind == Controller::Kind::kHzd;
  out_.t.push_back(t);
  out_.q.push_back(x.head(n_));
  out_.qd.push_back(x.tail(n_));
  out_.domain.push_back(domain_);
  out_.y.push_back(hzd ? workspaces_[static_cast<std::size_t>(domain_)].y : Eigen::VectorXd());
  out_.u.push_back(u_);
  out_.contact_force.push_back(force_);
  Eigen::VectorXd heights(m_.ncontact);
  for (int c = 0; c < m_.ncontact; ++c) heights[c] = contact_height(c);
  out_.contact_height.push_back(heights);
  // margins below zero at a sample: where a domain starts (no crossing to
  // locate), or under `warn`, the worst value so far
  for (int k = 0; k < margins_.size(); ++k) {
    if (g_[k] < 0) fail(margins_.violation(k, g_[k], t, data_, force_), margins_.item(k).policy, k);
  }
}

void HybridRun::enter(double t, const Eigen::VectorXd& x) {
  compute_contact_kinematics(m_, data_, x.head(n_), x.tail(n_));
  // a guard that would fire at once: the state starts on the wrong side of it
  for (const Transition& tr : s_.transitions) {
    if (tr.from != domain_ || tr.guard_contact < 0) continue;
    const int c = tr.guard_contact;
    const double height = contact_height(c), rate = s_.ground.normal.dot(data_.contact_v_W.col(c));
    if (far_enough(tr) && (height < -1e-9 || (height <= 1e-9 && rate < -1e-9))) {
      throw ArgumentError(fmt::format("simulate: at t = {:.9g}, entering domain '{}', contact '{}' is {} the ground ({} {:.3g} m, "
                                      "{:.3g} m/s): the state maps off the guard",
                                      t, domain().name, m_.contact_name[static_cast<std::size_t>(c)],
                                      height < -1e-9 ? "below" : "at and moving into", "height", height, rate));
    }
  }
  // the held contacts start at the ground and at rest
  const double tol = s_.checks.start_tolerance;
  for (int c = 0; c < m_.ncontact; ++c) {
    if (!domain().contacts.contains(c)) continue;
    const std::string& name = m_.contact_name[static_cast<std::size_t>(c)];
    const double height = contact_height(c);
    const double speed = data_.contact_v_W.col(c).norm();
    CheckViolation v;
    v.check = "start";
    v.subject = name;
    v.t = v.t_worst = t;
    if (std::abs(height) > tol) {
      v.worst = -std::abs(height);
      v.message = fmt::format("{} is {:.4g} m {} the ground at t = {:.6g} s, where domain '{}' starts holding it (a held contact starts on the "
                              "ground, to within {:.3g} m)",
                              name, std::abs(height), height > 0 ? "above" : "below", t, domain().name, tol);
      fail(std::move(v), s_.checks.start, kStartKey + c);
    } else if (speed > tol) {
      v.worst = -speed;
      v.message = fmt::format("{} moves at {:.4g} m/s at t = {:.6g} s, where domain '{}' starts holding it (a held contact starts at rest, "
                              "to within {:.3g} m/s)",
                              name, speed, t, domain().name, tol);
      fail(std::move(v), s_.checks.start, kStartKey + c);
    }
  }
  anchor_contacts(m_, data_);  // Baumgarte holds the feet where they landed
  ode_.reset(t, x);
  t_enter_ = t;
}

void HybridRun::check_impact_event(const HybridEvent& e, ContactSet closed, ContactSet released) {
  if (s_.checks.impact == CheckPolicy::kOff) return;
  // round-off: the impulses' size, or the momentum's when they are all ~0 (contacts that stay held)
  double scale = m_.total_mass() * std::max(1.0, e.qd_minus.cwiseAbs().maxCoeff());
  for (int c = 0; c < m_.ncontact; ++c) {
    if (closed.contains(c)) scale = std::max(scale, std::abs(contact_split(s_, c, data_.contact_impulse).normal));
  }
  const double tol = 1e-9 * std::max(scale, 1e-300);
  for (int c = 0; c < m_.ncontact; ++c) {
    CheckViolation v;
    v.check = "impact";
    v.subject = m_.contact_name[static_cast<std::size_t>(c)];
    v.t = v.t_worst = e.t;
    if (closed.contains(c)) {
      const NormalSplit s = contact_split(s_, c, data_.contact_impulse);
      const double mu = s_.friction(c);
      if (s.normal < -tol) {
        v.worst = s.normal;
        v.message = fmt::format("{}: the impact at t = {:.6g} s would need a normal impulse of {:.4g} N s (the ground cannot pull)", v.subject, e.t,
                                s.normal);
      } else if (s.tangential > mu * s.normal + tol) {
        v.worst = mu * s.normal - s.tangential;
        v.message = fmt::format("{}: the impact at t = {:.6g} s leaves the friction cone: |tangential| / normal impulse = {} > mu = {:.4g} "
                                "(the contact would slip)",
                                v.subject, e.t, s.normal > 0 ? fmt::format("{:.4g}", s.tangential / s.normal) : std::string("inf"), mu);
      }
    } else if (released.contains(c)) {
      const NormalSplit w = contact_split(s_, c, data_.contact_v_plus);
      if (w.normal < -1e-9 * std::max(1.0, e.qd_plus.cwiseAbs().maxCoeff())) {
        v.worst = w.normal;
        v.message = fmt::format("{}: released at the impact at t = {:.6g} s, but it moves into the ground after it ({:.4g} m/s): it would "
                                "stay on the ground",
                                v.subject, e.t, w.normal);
      }
    }
    if (!v.message.empty()) fail(std::move(v), s_.checks.impact, kImpactKey + c);
  }
}

HybridTrajectory HybridRun::run(int domain0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
  domain_ = domain0;
  Eigen::VectorXd x(2 * n_);
  x << q0, qd0;
  enter(0, x);
  sample(0, x);
  double t = 0, next_sample = o_.sample_dt;
  // crossings passed over since the last impact: a few per step scuff; thousands mean a guard that never counts
  constexpr int kMaxIgnoredCrossings = 1000;
  int ignored = 0;
  out_.end = RunEnd::kTime;
  while (t < o_.t_final) {
    OdeIntegrator::Stop stop;
    try {
      stop = ode_.advance(std::min(next_sample, o_.t_final));
    } catch (const IntegrationError& e) {
      if (rhs_failure_.empty()) throw;
      throw IntegrationError(std::string(e.what()) + "; the dynamics last refused a trial state " + rhs_failure_);
    }
    rhs_failure_.clear();
    t = stop.t;
    x = ode_.state();
    if (stop.out_of_steps) {
      sample(t, x);
      out_.end = RunEnd::kIntegratorBudget;
      out_.end_message = fmt::format("stopped at t = {:.6g} s of tf = {:.6g} s: the budget of {} integrator steps is spent", t, o_.t_final,
                                     o_.step_budget);
      break;
    }
    if (!stop.event) {
      sample(t, x);
      next_sample += o_.sample_dt;
      if (o_.progress) o_.progress(t, static_cast<int>(out_.events.size()));
      continue;
    }
    // a check that fails here (error: throws; warn: noted)
    bool checked = false;
    for (int k = 0; k < margins_.size(); ++k) {
      if (stop.fired[static_cast<std::size_t>(nt_ + k)] != 0) {
        check_located(k, t, x);
        checked = true;
      }
    }
    // the transition whose guard fired, out of its blind time and a step ahead
    int k = -1;
    compute_forward_kinematics(m_, data_, x.head(n_));
    for (int i = 0; i < nt_ && k < 0; ++i) {
      const Transition& tr = s_.transitions[static_cast<std::size_t>(i)];
      if (stop.fired[static_cast<std::size_t>(i)] != 0 && tr.from == domain_ && t - t_enter_ >= tr.ignore_before && far_enough(tr)) k = i;
    }
    if (k < 0) {
      // a crossing that does not count (a foot scuffing, a check under
      // `warn`): restart here, so that CVODE does not find the same zero
      // again right away (nor fail on a guard that grazes zero), at the
      // step size it had reached
      if (!checked && ++ignored > kMaxIgnoredCrossings) {
        throw ArgumentError(fmt::format("simulate: the guards crossed zero {} times in domain '{}' without counting (by t = {:.9g}): a guard "
                                        "that stays at zero, or 'after'/'min_step' that never let it count",
                                        ignored - 1, domain().name, t));
      }
      ode_.reset(t, x, ode_.last_step());
      continue;
    }
    ignored = 0;
    const Transition& tr = s_.transitions[static_cast<std::size_t>(k)];
    if (t - t_enter_ < 1e-6) {
      throw ArgumentError(fmt::format("simulate: {} fires {:.3g} s after entering domain '{}' at t = {:.9g}: the reset "
                                      "leaves the state at or moving across the guard (a reset that maps off the guard)",
                                      guard_name(tr), t - t_enter_, domain().name, t));
    }
    sample(t, x);
    HybridEvent e;
    e.t = t;
    e.transition = k;
    e.from = domain_;
    e.to = tr.to;
    e.q = x.head(n_);
    e.qd_minus = x.tail(n_);
    compute_forward_kinematics(m_, data_, e.q);
    e.guard_height = guard_value(k, x);
    const ContactSet held = domain().contacts;
    const ContactSet closed = ContactSet::from_bits(held.bits() & ~tr.releasing.bits()) | tr.arriving;
    compute_impact(m_, data_, e.q, e.qd_minus, closed, {tr.restitution});
    e.qd_plus = data_.qd_plus;
    e.impulse = data_.contact_impulse;
    check_impact_event(e, closed, tr.releasing);
    if (tr.relabel) {
      apply_relabel(m_, e.q, e.qd_plus, e.q_after, e.qd_after);
    } else {
      e.q_after = e.q;
      e.qd_after = e.qd_plus;
    }
    out_.events.push_back(e);
    domain_ = tr.to;
    x << e.q_after, e.qd_after;
    enter(t, x);
    sample(t, x);
    if (o_.progress) o_.progress(t, static_cast<int>(out_.events.size()));
    const int events = static_cast<int>(out_.events.size());
    if (o_.max_events >= 0 && events >= o_.max_events) {
      out_.end = RunEnd::kSteps;
      out_.end_message = fmt::format("{} impact{} at t = {:.6g} s, as asked", events, events == 1 ? "" : "s", t);
      break;
    }
    if (events >= o_.event_budget) {
      out_.end = RunEnd::kEventBudget;
      out_.end_message = fmt::format("stopped at t = {:.6g} s of tf = {:.6g} s: the budget of {} impacts is spent", t, o_.t_final, o_.event_budget);
      break;
    }
  }
  if (out_.end == RunEnd::kTime) out_.end_message = fmt::format("reached tf = {:.6g} s", t);
  // warnings: the worst value, from the first time
  for (CheckViolation& w : out_.warnings) {
    if (w.t < w.t_worst && w.message.find("failing from") == std::string::npos) w.message += fmt::format(" (failing from t = {:.6g} s)", w.t);
  }
  out_.t_final = t;
  out_.rhs_evaluations = rhs_count_;
  out_.guard_evaluations = guard_count_;
  out_.integrator_steps = ode_.steps();
  return std::move(out_);
}

}  // namespace

HybridTrajectory simulate(const HybridSystem& system, int domain0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                          const SimulationOptions& options) {
  check_system(system, domain0, q0, qd0);
  check_options(options);
  check_checks(system);
  HybridRun run(system, options);
  return run.run(domain0, q0, qd0);
}

}  // namespace eom
