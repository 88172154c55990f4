// What physics forbids in a hybrid run, checked while it runs: a ground that
// pulls (lift-off), a held foot outside its friction cone (slip), a point
// that is not held going through the floor, an impact that pulls or slips,
// a fall, a joint past its limits, a domain that starts with a held contact
// off the ground or moving. MuJoCo's contacts only push; FROST constrains
// every node's normal force to be positive and inside the cone. Here each
// check has a policy: stop the run (error, the default), note it (warn), or
// not look (off).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace eom {

enum class CheckPolicy { kError, kWarn, kOff };

/// The policy called `name` ("error", "warn", "off"), or none.
std::optional<CheckPolicy> parse_check_policy(std::string_view name);

/// The checks, each with its policy and what it allows (docs/hybrid-format.md#checks).
struct PhysicalChecks {
  CheckPolicy lift_off = CheckPolicy::kError;     // held contacts' normal force >= 0
  CheckPolicy slip = CheckPolicy::kError;         // held contacts' force inside the friction cone
  /// Points not held stay above the ground between impacts, to within
  /// `penetration_tolerance` (m). A kneeless walker's swing foot passes
  /// under the ground at mid-stance: its file states how far it may.
  CheckPolicy penetration = CheckPolicy::kError;
  double penetration_tolerance = 1e-4;
  CheckPolicy impact = CheckPolicy::kError;       // impulses push, inside the cone; released points leave
  /// A fall: `fall_link` (-1: the base, the link the floating coordinates
  /// move; none on a fixed base) below `fall_height` above the ground.
  CheckPolicy fall = CheckPolicy::kError;
  int fall_link = -1;
  double fall_height = 0;
  CheckPolicy joint_limits = CheckPolicy::kError; // the model's position, velocity and effort limits
  /// Held contacts at the ground and at rest where a domain starts, to
  /// within `start_tolerance` (m, m/s).
  CheckPolicy start = CheckPolicy::kError;
  double start_tolerance = 1e-6;

  /// The checks' names, as files, JSON and CheckViolation::check write them.
  static const std::vector<std::string>& names();
  /// The policy of the check called `name` (nullptr: no such check).
  CheckPolicy* policy(std::string_view name);
  const CheckPolicy* policy(std::string_view name) const;
  /// Every policy set to `p` (the tolerances kept).
  void set_all(CheckPolicy p) {
    for (const std::string& n : names()) *policy(n) = p;
  }
};

/// One check that failed, on one thing (a contact, a link, a coordinate, an input).
struct CheckViolation {
  std::string check;    // lift_off, slip, penetration, impact, fall, joint_limits, start
  std::string subject;  // the contact, link, coordinate or input
  double t = 0;         // s, when it first failed
  double worst = 0;     // the worst margin seen (negative; N, m, rad, ... as the check's)
  double t_worst = 0;   // s, where
  std::string message;  // one line: which check, what, when, by how much
};

/// A run stopped by a check whose policy is `error`.
class PhysicsError : public std::runtime_error {
 public:
  explicit PhysicsError(CheckViolation v) : std::runtime_error(v.message), violation_(std::move(v)) {}
  const CheckViolation& violation() const { return violation_; }

 private:
  CheckViolation violation_;
};

}  // namespace eom
