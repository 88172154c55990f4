#include "eom/simulation/step_metrics.hpp"

#include <algorithm>
#include <limits>

#include "check_margins.hpp"
#include "eom/algorithm/energy.hpp"

namespace eom {
namespace {

// the contact forces and clearances of the samples in [begin, end): the
// first and last sample of a step (its ends, at impacts) do not count for
// the clearance, where the swing foot is at the ground by definition
void contact_extremes(const HybridSystem& s, const HybridTrajectory& traj, std::size_t begin, std::size_t end, StepMetrics& m) {
  const Model& model = s.model;
  if (traj.contact_force.size() != traj.t.size() || traj.contact_height.size() != traj.t.size()) return;  // made by hand
  double fmin = INFINITY, ratio = -INFINITY, clearance = INFINITY;
  for (std::size_t k = begin; k < end; ++k) {
    const ContactSet held = s.domains[static_cast<std::size_t>(traj.domain[k])].contacts;
    for (int c = 0; c < model.ncontact; ++c) {
      if (held.contains(c)) {
        const NormalSplit f = detail::contact_split(s, c, traj.contact_force[k]);
        fmin = std::min(fmin, f.normal);
        ratio = std::max(ratio, f.normal > 0 ? f.tangential / f.normal : INFINITY);
      } else if (k > begin && k + 1 < end) {
        clearance = std::min(clearance, traj.contact_height[k][c]);
      }
    }
  }
  if (std::isfinite(fmin)) m.min_normal_force = fmin;
  if (ratio > -INFINITY) m.max_friction_ratio = ratio;
  if (std::isfinite(clearance)) m.min_clearance = clearance;
}

}  // namespace

std::vector<StepMetrics> step_metrics(const HybridSystem& s, const HybridTrajectory& traj, bool partial) {
  const Model& model = s.model;
  Data data(model);
  std::vector<StepMetrics> out;
  const double weight = model.total_mass() * model.gravity.norm();
  double t_start = 0;
  std::size_t k = 0;  // sample index
  const auto power = [&](std::size_t i) { return std::max(0.0, traj.u[i].dot(model.input_matrix.transpose() * traj.qd[i])); };
  for (std::size_t step = 0; step <= traj.events.size(); ++step) {
    const bool last = step == traj.events.size();
    if (last && (!partial || k + 1 >= traj.t.size())) break;  // nothing after the last impact
    const double t_end = last ? traj.t.back() : traj.events[step].t;
    StepMetrics m;
    m.duration = t_end - t_start;
    if (!last) m.length = step_length(s, traj.events[step]);
    m.speed = m.duration > 0 ? m.length / m.duration : 0;
    // the step's samples: from the one after the previous impact to the one just before this one
    const std::size_t first = k;
    std::size_t end = traj.t.size();
    if (!last) {
      while (k < traj.t.size() && traj.t[k] < t_end) ++k;
      end = std::min(k + 1, traj.t.size());  // the sample at the impact, before it
      k = end;                                // the next step starts after it
    }
    // actuator work (positive part) and peak torque over the step's samples
    double work = 0;
    for (std::size_t i = first; i < end; ++i) {
      if (traj.u[i].size() > 0) m.peak_torque = std::max(m.peak_torque, traj.u[i].cwiseAbs().maxCoeff());
      if (i + 1 < end) work += 0.5 * (traj.t[i + 1] - traj.t[i]) * (power(i) + power(i + 1));
    }
    contact_extremes(s, traj, first, end, m);
    m.cost_of_transport = weight > 0 && m.length > 0 ? work / (weight * m.length) : 0;
    if (!last) {
      const HybridEvent& e = traj.events[step];
      m.energy_lost = compute_kinetic_energy(model, data, e.q, e.qd_minus) - compute_kinetic_energy(model, data, e.q, e.qd_plus);
    }
    out.push_back(m);
    t_start = t_end;
  }
  return out;
}

}  // namespace eom
