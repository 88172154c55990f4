#include "eom/algorithm/detail/impact_impl.hpp"

#include <cmath>
#include <fmt/format.h>

namespace eom {
EOM_INSTANTIATE_IMPACT(double)

void apply_relabel(const Model& model, const VecRef<double>& q, const VecRef<double>& qd, VecX<double>& q_out,
                   VecX<double>& qd_out) {
  detail::check_size("apply_relabel", "q", q.size(), "nq", model.nq);
  detail::check_size("apply_relabel", "qd", qd.size(), "nv", model.nv);
  if (model.relabel.empty()) {
    q_out = q;
    qd_out = qd;
    return;
  }
  q_out.noalias() = model.relabel.A * q;
  q_out += model.relabel.b;
  qd_out.noalias() = model.relabel.A_v * qd;
}

const VecX<double>& compute_reset(const Model& model, Data& data, const VecRef<double>& q,
                                  const VecRef<double>& qd_minus, ContactSet closed, const ImpactOptions& options) {
  compute_impact(model, data, q, qd_minus, closed, options);
  apply_relabel(model, q, data.qd_plus, data.reset_q, data.reset_qd);
  return data.reset_qd;
}

Vec3<double> ground_normal(const Model& model) {
  const double g = model.gravity.norm();
  return g > 0 ? Vec3<double>(-model.gravity / g) : Vec3<double>::UnitZ();
}

NormalSplit split_normal(const Model& model, int contact, const VecX<double>& rows, const Vec3<double>& n) {
  Vec3<double> x = Vec3<double>::Zero();
  const int dim = contact_dim(model.contact_type[contact]);
  for (int r = 0; r < dim; ++r) x[r] = rows[model.contact_row[contact] + r];
  // the normal within the contact's rows (a planar point sees n's x, y part)
  Vec3<double> m = n;
  if (dim == 2) m.z() = 0;
  const double along = m.dot(x);
  return {along, (x - along * m).norm()};
}

std::vector<std::string> check_impact(const Model& model, const Data& data, ContactSet closed, ContactSet released,
                                      double mu) {
  std::vector<std::string> problems;
  const Vec3<double> n = ground_normal(model);
  // round-off scale: the impulses' size
  double scale = 0;
  for (int c = 0; c < model.ncontact; ++c) {
    if (closed.contains(c)) scale = std::max(scale, std::abs(split_normal(model, c, data.contact_impulse, n).normal));
  }
  const double tol = 1e-9 * std::max(scale, 1e-300);
  for (int c = 0; c < model.ncontact; ++c) {
    const std::string& name = model.contact_name[c];
    if (closed.contains(c)) {
      const NormalSplit s = split_normal(model, c, data.contact_impulse, n);
      if (s.normal < -tol) {
        problems.push_back(fmt::format("contact '{}': the normal impulse is negative ({:.6g} N s): the ground would "
                                       "have to pull the point, so it leaves the ground instead",
                                       name, s.normal));
      } else if (mu >= 0 && s.tangential > mu * s.normal + tol) {
        problems.push_back(fmt::format("contact '{}': the impulse leaves the friction cone (tangential/normal = {:.4g} "
                                       "> mu = {:.4g}): the point would slip",
                                       name, s.normal > 0 ? s.tangential / s.normal : INFINITY, mu));
      }
    }
    if (released.contains(c)) {
      const NormalSplit v = split_normal(model, c, data.contact_v_plus, n);
      if (v.normal < -1e-9 * std::max(1.0, data.qd_plus.cwiseAbs().maxCoeff())) {
        problems.push_back(fmt::format("contact '{}': released, but it moves into the ground after the impact "
                                       "(normal velocity {:.6g} m/s): it would stay on the ground",
                                       name, v.normal));
      }
    }
  }
  return problems;
}

}  // namespace eom
