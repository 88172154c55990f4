#include "eom/algorithm/detail/derivatives_impl.hpp"

#include "eom/algorithm/forward_dynamics.hpp"
#include "eom/algorithm/mass_matrix.hpp"

namespace eom {

EOM_INSTANTIATE_DERIVATIVES(double)

void compute_forward_dynamics_derivatives(const Model& model, Data& data, const VecRef<double>& q, const VecRef<double>& qd,
                                          const VecRef<double>& tau) {
  compute_forward_dynamics_tau(model, data, q, qd, tau);
  compute_inverse_dynamics_derivatives(model, data, q, qd, VecRef<double>(data.qdd));
  // D qdd + C qd + G = tau: d qdd = -D^-1 (d tau_ID), d qdd / d tau = D^-1
  compute_mass_matrix(model, data, q);
  factor_mass_matrix(model, data);
  for (int k = 0; k < model.nv; ++k) {
    data.scratch_v = -data.dtau_dq.col(k);
    solve_mass_matrix(model, data, data.scratch_v);
    data.dqdd_dq.col(k) = data.scratch_v;
    data.scratch_v = -data.dtau_dv.col(k);
    solve_mass_matrix(model, data, data.scratch_v);
    data.dqdd_dv.col(k) = data.scratch_v;
    data.scratch_v.setZero();
    data.scratch_v[k] = 1;
    solve_mass_matrix(model, data, data.scratch_v);
    data.dqdd_dtau.col(k) = data.scratch_v;
  }
}

}  // namespace eom
