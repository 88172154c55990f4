#include "check_margins.hpp"

#include <cmath>

#include <fmt/format.h>

namespace eom::detail {

int base_link(const Model& model) {
  // a free joint's link, else the end of the prismatic chain hanging from the world
  int base = -1;
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_type[i] == JointType::kFree) return i;
  }
  int parent = -1;
  for (bool extended = true; extended;) {
    extended = false;
    for (int i = 0; i < model.nlink; ++i) {
      if (model.link_parent[i] == parent && model.joint_type[i] == JointType::kPrismatic) {
        base = parent = i;
        extended = true;
        break;
      }
    }
  }
  return base;
}

NormalSplit contact_split(const HybridSystem& system, int contact, const Eigen::VectorXd& rows) {
  return split_normal(system.model, contact, rows, system.ground.normal);
}

const char* coordinate_unit(const Model& model, int i) {
  for (int l = 0; l < model.nlink; ++l) {
    if (model.joint_q_index[l] >= 0 && i >= model.joint_q_index[l] && i < model.joint_q_index[l] + joint_nq(model.joint_type[l])) {
      return model.joint_type[l] == JointType::kPrismatic ? "m" : (model.joint_type[l] == JointType::kFree && i < model.joint_q_index[l] + 3 ? "m" : "rad");
    }
  }
  return "";
}

CheckMargins::CheckMargins(const HybridSystem& s) : system_(s) {
  const Model& m = s.model;
  const PhysicalChecks& c = s.checks;
  for (int k = 0; k < m.ncontact; ++k) {
    if (c.lift_off != CheckPolicy::kOff) items_.push_back({Kind::kLiftOff, k, c.lift_off});
    if (c.slip != CheckPolicy::kOff && std::isfinite(s.friction(k))) items_.push_back({Kind::kSlip, k, c.slip});
    if (c.penetration != CheckPolicy::kOff) items_.push_back({Kind::kPenetration, k, c.penetration});
  }
  fall_link_ = c.fall_link >= 0 ? c.fall_link : base_link(m);
  if (c.fall != CheckPolicy::kOff && fall_link_ >= 0) items_.push_back({Kind::kFall, fall_link_, c.fall});
  if (c.joint_limits != CheckPolicy::kOff) {
    for (int i = 0; i < m.nq && i < m.position_lower.size(); ++i) {
      if (std::isfinite(m.position_lower[i])) items_.push_back({Kind::kLower, i, c.joint_limits});
      if (std::isfinite(m.position_upper[i])) items_.push_back({Kind::kUpper, i, c.joint_limits});
    }
    for (int i = 0; i < m.nv && i < m.velocity_limit.size(); ++i) {
      if (std::isfinite(m.velocity_limit[i])) items_.push_back({Kind::kVelocity, i, c.joint_limits});
    }
    // efforts act through the inputs: an input on one velocity is limited by that joint's effort
    for (int j = 0; j < m.nu; ++j) {
      for (int i = 0; i < m.nv && i < m.effort_limit.size(); ++i) {
        if (std::isfinite(m.effort_limit[i]) && m.input_matrix(i, j) != 0 && m.input_matrix.col(j).cwiseAbs().sum() == std::abs(m.input_matrix(i, j))) {
          items_.push_back({Kind::kEffort, j, c.joint_limits});
          needs_inputs_ = true;
        }
      }
    }
  }
}

bool CheckMargins::needs_forces(int domain) const {
  const ContactSet held = system_.domains[static_cast<std::size_t>(domain)].contacts;
  for (const Item& it : items_) {
    if ((it.kind == Kind::kLiftOff || it.kind == Kind::kSlip) && held.contains(it.index)) return true;
  }
  return false;
}

namespace {
// the effort limit of input j: that of the one velocity it drives
double effort_limit(const Model& m, int j) {
  for (int i = 0; i < m.nv; ++i) {
    if (m.input_matrix(i, j) != 0) return m.effort_limit[i] / std::abs(m.input_matrix(i, j));
  }
  return INFINITY;
}
}  // namespace

void CheckMargins::evaluate(int domain, const Data& data, const Eigen::VectorXd& force, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::VectorXd& u, Eigen::Ref<Eigen::VectorXd> g) const {
  const Model& m = system_.model;
  const ContactSet held = system_.domains[static_cast<std::size_t>(domain)].contacts;
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Item& it = items_[k];
    double v = 1;
    switch (it.kind) {
      case Kind::kLiftOff:
        if (held.contains(it.index)) v = contact_split(system_, it.index, force).normal;
        break;
      case Kind::kSlip:
        if (held.contains(it.index)) {
          const NormalSplit s = contact_split(system_, it.index, force);
          v = system_.friction(it.index) * s.normal - s.tangential;
        }
        break;
      case Kind::kPenetration:
        if (!held.contains(it.index)) v = system_.ground.height_of(contact_point_W(m, data, it.index)) + system_.checks.penetration_tolerance;
        break;
      case Kind::kFall:
        v = system_.ground.height_of(data.link_p_WL[it.index]) - system_.checks.fall_height;
        break;
      case Kind::kLower: v = q[it.index] - m.position_lower[it.index]; break;
      case Kind::kUpper: v = m.position_upper[it.index] - q[it.index]; break;
      case Kind::kVelocity: v = m.velocity_limit[it.index] - std::abs(qd[it.index]); break;
      case Kind::kEffort: v = effort_limit(m, it.index) - std::abs(u[it.index]); break;
    }
    g[static_cast<Eigen::Index>(k)] = v;
  }
}

CheckViolation CheckMargins::violation(int k, double value, double t, const Data& data, const Eigen::VectorXd& force) const {
  const Model& m = system_.model;
  const Item& it = items_[static_cast<std::size_t>(k)];
  CheckViolation v;
  v.t = v.t_worst = t;
  v.worst = value;
  const auto contact = [&] { return m.contact_name[static_cast<std::size_t>(it.index)]; };
  switch (it.kind) {
    case Kind::kLiftOff:
      v.check = "lift_off";
      v.subject = contact();
      v.message = fmt::format("{}: the normal force would be {:.4g} N at t = {:.6g} s (the ground cannot pull: the contact lifts off)",
                              v.subject, value, t);
      break;
    case Kind::kSlip: {
      v.check = "slip";
      v.subject = contact();
      const NormalSplit s = contact_split(system_, it.index, force);
      v.message = fmt::format("{}: the contact force leaves the friction cone at t = {:.6g} s: |tangential| / normal = {} > mu = {:.4g} "
                              "(the contact would slip)",
                              v.subject, t, s.normal > 0 ? fmt::format("{:.4g}", s.tangential / s.normal) : std::string("inf"),
                              system_.friction(it.index));
      break;
    }
    case Kind::kPenetration:
      v.check = "penetration";
      v.subject = contact();
      v.message = fmt::format("{}: {:.4g} m below the ground at t = {:.6g} s, not held (points not held may go {:.3g} m below it: "
                              "checks: penetration: tolerance)",
                              v.subject, -(value - system_.checks.penetration_tolerance), t, system_.checks.penetration_tolerance);
      break;
    case Kind::kFall: {
      v.check = "fall";
      v.subject = m.link_name[static_cast<std::size_t>(it.index)];
      const double h = system_.ground.height_of(data.link_p_WL[it.index]);
      v.message = fmt::format("fell at t = {:.6g} s: link '{}' is {:.4g} m above the ground, below the fall height {:.4g} m (checks: fall)",
                              t, v.subject, h, system_.checks.fall_height);
      break;
    }
    case Kind::kLower:
    case Kind::kUpper: {
      v.check = "joint_limits";
      v.subject = m.coordinate_name[static_cast<std::size_t>(it.index)];
      const bool lower = it.kind == Kind::kLower;
      const double limit = lower ? m.position_lower[it.index] : m.position_upper[it.index];
      v.message = fmt::format("{}: {:.6g} {} at t = {:.6g} s is beyond its {} limit {:.6g}", v.subject, limit + (lower ? value : -value),
                              coordinate_unit(m, it.index), t, lower ? "lower" : "upper", limit);
      break;
    }
    case Kind::kVelocity:
      v.check = "joint_limits";
      v.subject = m.velocity_name[static_cast<std::size_t>(it.index)];
      v.message = fmt::format("{}: |{}| = {:.6g} at t = {:.6g} s is beyond its velocity limit {:.6g}", v.subject, v.subject,
                              m.velocity_limit[it.index] - value, t, m.velocity_limit[it.index]);
      break;
    case Kind::kEffort:
      v.check = "joint_limits";
      v.subject = m.input_name[static_cast<std::size_t>(it.index)];
      v.message = fmt::format("input {}: |u| = {:.6g} at t = {:.6g} s is beyond its effort limit {:.6g}", v.subject,
                              effort_limit(m, it.index) - value, t, effort_limit(m, it.index));
      break;
  }
  return v;
}

}  // namespace eom::detail
