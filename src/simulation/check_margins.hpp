// The physical checks as margins: one smooth function of the state per check
// and thing checked, positive while the check holds, crossing zero falling
// where it fails. simulate() hands them to CVODE's root finding beside the
// guards, so a violation between two samples is located, not missed.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "eom/simulation/hybrid_system.hpp"

namespace eom::detail {

class CheckMargins {
 public:
  enum class Kind { kLiftOff, kSlip, kPenetration, kFall, kLower, kUpper, kVelocity, kEffort };
  struct Item {
    Kind kind;
    int index;  // contact, coordinate, velocity or input; the link for kFall
    CheckPolicy policy;
  };

  explicit CheckMargins(const HybridSystem& system);

  int size() const { return static_cast<int>(items_.size()); }
  const Item& item(int k) const { return items_[static_cast<std::size_t>(k)]; }
  /// Whether evaluate() reads contact forces (lift-off or slip of a held contact in `domain`).
  bool needs_forces(int domain) const;
  /// Whether evaluate() reads the inputs (effort limits).
  bool needs_inputs() const { return needs_inputs_; }

  /// Every margin at (q, qd, u) in `domain`: `data` after forward kinematics
  /// (world link poses), `force` the stacked contact rows' forces (lambda)
  /// when needs_forces. Items that do not apply in the domain, or are off: 1.
  void evaluate(int domain, const Data& data, const Eigen::VectorXd& force, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::VectorXd& u, Eigen::Ref<Eigen::VectorXd> g) const;

  /// The violation of item k, its margin `value` (< 0) at t, in one line.
  CheckViolation violation(int k, double value, double t, const Data& data, const Eigen::VectorXd& force) const;

  /// The link the fall check watches (-1: none).
  int fall_link() const { return fall_link_; }

 private:
  const HybridSystem& system_;
  std::vector<Item> items_;
  int fall_link_ = -1;
  bool needs_inputs_ = false;
};

/// The base: the link the floating coordinates move (a free joint's, or the
/// last of a chain of prismatic joints from the world, a planar walker's
/// hip), or -1 on a fixed base.
int base_link(const Model& model);

/// A contact's force rows split along the ground's normal: (normal, |tangential|).
NormalSplit contact_split(const HybridSystem& system, int contact, const Eigen::VectorXd& rows);

/// The unit of coordinate i: "rad" or "m".
const char* coordinate_unit(const Model& model, int i);

}  // namespace eom::detail
