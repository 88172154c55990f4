// A legged robot as a hybrid system (Drake's vocabulary): domains of
// continuous motion with some contacts held, guards (a swing foot reaching
// the ground) and resets (the impact map, then the relabelling of the legs).
// Plain data; simulate() runs it with CVODE and its event location.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "eom/algorithm/constrained_dynamics.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/model/model.hpp"
#include "eom/simulation/controller.hpp"
#include "eom/simulation/ode_integrator.hpp"
#include "eom/simulation/physical_checks.hpp"

namespace eom {

/// The ground: a plane through `point` with unit normal `normal` (up).
struct Ground {
  Vec3<double> point = Vec3<double>::Zero();
  Vec3<double> normal = Vec3<double>::UnitZ();
  /// Level ground at `height` along the model's up (against gravity).
  static Ground level(const Model& model, double height = 0);
  /// Ground through the origin descending along world x by `angle` (rad):
  /// the normal is up turned towards +x.
  static Ground sloped(const Model& model, double angle);
  /// Height of p above the plane.
  double height_of(const Vec3<double>& p) const { return normal.dot(p - point); }
  /// The unit direction along the plane towards world +x (forward, for walkers).
  Vec3<double> forward() const;
  /// Coulomb's friction coefficient of every contact on it (MuJoCo's default
  /// 1); infinite: the slip checks are off.
  double friction = 1;
};

/// Continuous motion with `contacts` held on the ground.
struct Domain {
  std::string name;
  ContactSet contacts;
  Controller controller;
};

/// From domain `from` to domain `to` when contact `guard_contact` comes down
/// to the ground (its height crosses zero falling), or when an expression
/// guard crosses zero. Kneeless walkers scuff:
/// their swing foot passes through the ground at mid-stance, so a crossing
/// counts only `ignore_before` s or more into the domain and with the
/// striking point at least `min_step` ahead (along the ground, towards +x)
/// of the first contact it releases. The reset: the impact with `arriving`
/// closing (the held contacts not `releasing` stay), then the relabel map.
struct Transition {
  int from = 0, to = 0;
  int guard_contact = -1;
  /// Instead of a contact: the guard g(q, qd) (a program with inputs (q, qd)
  /// and one output) crossing zero in `guard_direction` (-1 falling, +1
  /// rising, 0 either).
  ExpressionProgram guard;
  int guard_direction = -1;
  double ignore_before = 0;
  double min_step = -std::numeric_limits<double>::infinity();  // m
  ContactSet arriving, releasing;
  bool relabel = false;
  double restitution = 0;
};

struct HybridSystem {
  Model model;
  Ground ground;
  std::vector<Domain> domains;
  std::vector<Transition> transitions;
  ConstraintOptions stabilisation{100, 20};  // Baumgarte on the held contacts
  /// What physics forbids, checked in simulate() and find_periodic_gait().
  PhysicalChecks checks;
  /// Per contact, its friction coefficient where it differs from the
  /// ground's (NaN: the ground's); empty: the ground's for all.
  std::vector<double> contact_friction;
  /// Contact c's friction coefficient.
  double friction(int c) const {
    const auto k = static_cast<std::size_t>(c);
    return k < contact_friction.size() && !std::isnan(contact_friction[k]) ? contact_friction[k] : ground.friction;
  }
};

/// An impact: when, from where to where, the state before and after.
struct HybridEvent {
  double t = 0;
  int transition = -1, from = -1, to = -1;
  Eigen::VectorXd q, qd_minus, qd_plus;  // q before the relabelling; qd+ after the impact, before it
  Eigen::VectorXd q_after, qd_after;     // the state the next domain starts from
  Eigen::VectorXd impulse;               // stacked contact rows (Data::contact_impulse)
  double guard_height = 0;               // the striking point's height at the event
};

/// What ended a run: what was asked (the time, the number of impacts), or a budget.
enum class RunEnd { kTime, kSteps, kIntegratorBudget, kEventBudget };

/// "tf", "steps", "integrator step budget", "event budget".
const char* run_end_name(RunEnd end);

struct HybridTrajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, u;
  std::vector<Eigen::VectorXd> y;  // HZD outputs (virtual constraints) where the domain has them, else empty
  std::vector<int> domain;
  /// Per sample: the held contacts' forces on the robot (lambda, N: the
  /// stacked contact rows, 0 on contacts not held) and every contact's
  /// height above the ground (m).
  std::vector<Eigen::VectorXd> contact_force, contact_height;
  std::vector<HybridEvent> events;
  /// Checks that failed under policy `warn` (policy `error` throws PhysicsError).
  std::vector<CheckViolation> warnings;
  RunEnd end = RunEnd::kTime;
  std::string end_message;  // one line: what ended the run, when
  long integrator_steps = 0;
  double t_final = 0;
  long rhs_evaluations = 0;    // right-hand sides CVODE asked for (the cost of a run)
  long guard_evaluations = 0;  // evaluations of the guards (root finding)
};

struct SimulationOptions {
  double t_final = 10;        // s
  int max_events = -1;        // stop after this many impacts (-1: no limit)
  double sample_dt = 0.01;    // s between samples (events are always sampled)
  IntegratorOptions integrator;
  /// Budgets: every run ends. CVODE steps over the whole run, impacts, and
  /// samples (t_final / sample_dt beyond it is refused before the run).
  long step_budget = 1000000;
  int event_budget = 100000;
  long sample_budget = 1000000;
  /// Called after every sample and impact with (t, impacts so far): progress reports.
  std::function<void(double, int)> progress;
};

/// Runs the hybrid system from (q0, qd0) in domain `domain0` until t_final
/// or max_events, or until a budget is spent (trajectory.end says which).
/// Throws ArgumentError for a system that does not fit its model (nq != nv,
/// indices out of range) or options that are not finite, positive and
/// within the budgets, IntegrationError when CVODE fails, PhysicsError when
/// a check whose policy is `error` fails (system.checks).
HybridTrajectory simulate(const HybridSystem& system, int domain0, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                          const SimulationOptions& options = {});

/// How far an event's striking contact is ahead of the first contact its
/// transition releases, along the ground (m; 0 when it releases none).
double step_length(const HybridSystem& system, const HybridEvent& event);

/// The point that strikes in a transition: its guard contact, else the first arriving one (-1: none).
int striking_contact(const Model& model, const Transition& transition);

/// The first contact in `set`, or -1.
int first_contact(const Model& model, ContactSet set);


}  // namespace eom
