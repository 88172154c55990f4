#include "eom/optimization/gait_summary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/impact.hpp"

namespace eom {

GaitSummary summarize_gait(const GaitProgram& program, const GaitSolution& s) {
  const HybridSystem& sys = program.problem().system;
  const Model& m = sys.model;
  Data data(m);
  GaitSummary out;
  double work = 0;  // J, |mechanical work| of the actuators
  for (int p = 0; p < program.num_phases(); ++p) {
    const GaitPhase& ph = program.problem().phases[static_cast<std::size_t>(p)];
    const PhaseTrajectory& t = s.phases[static_cast<std::size_t>(p)];
    out.duration += t.duration;
    out.peak_torque = std::max(out.peak_torque, t.u.size() ? t.u.cwiseAbs().maxCoeff() : 0.0);
    const ContactSet held = sys.domains[static_cast<std::size_t>(ph.domain)].contacts;
    for (Eigen::Index k = 0; k < t.q.cols(); ++k) {
      for (int c = 0; c < m.ncontact; ++c) {
        if (!held.contains(c)) continue;
        const NormalSplit f = split_normal(m, c, t.contact_force.col(k), sys.ground.normal);
        out.peak_normal = std::max(out.peak_normal, f.normal);
        out.min_normal = std::min(out.min_normal, f.normal);
        out.friction_ratio = f.normal > 0 ? std::max(out.friction_ratio, f.tangential / f.normal) : INFINITY;
        out.friction_limit = std::min(out.friction_limit, sys.friction(c));
      }
    }
    if (m.nu > 0) {
      const auto power = [&](Eigen::Index k) {
        return (t.u.col(k).array() * (m.input_matrix.transpose() * t.qd.col(k)).array()).abs().sum();
      };
      for (Eigen::Index k = 1; k < t.q.cols(); ++k) work += 0.5 * (t.t[k] - t.t[k - 1]) * (power(k) + power(k - 1));
    }
    const Transition& tr = sys.transitions[static_cast<std::size_t>(ph.transition)];
    const int ahead = striking_contact(m, tr), behind = first_contact(m, tr.releasing);
    if (ahead >= 0 && behind >= 0) {
      const Eigen::Index last = t.q.cols() - 1;
      compute_contact_kinematics(m, data, t.q.col(last), t.qd.col(last));
      out.step += sys.ground.forward().dot(data.contact_p_W.col(ahead) - data.contact_p_W.col(behind));
    }
  }
  out.speed = out.duration > 0 ? out.step / out.duration : 0;
  const double weight = m.total_mass() * m.gravity.norm();
  out.cost_of_transport = out.step > 0 && weight > 0 ? work / (weight * out.step) : NAN;
  if (out.min_normal < 0) {
    out.unphysical = fmt::format("a held contact's normal force reaches {:.4g} N: the ground would pull", out.min_normal);
  } else if (out.friction_ratio > out.friction_limit) {
    out.unphysical = fmt::format("a held contact's friction ratio reaches {:.4g}, beyond mu = {:.4g}: the foot would slip", out.friction_ratio,
                                 out.friction_limit);
  }
  return out;
}

}  // namespace eom
