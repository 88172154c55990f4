// Template bodies of energy.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/energy.hpp"

namespace eom {

template <typename Scalar>
const Scalar& compute_kinetic_energy(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                     const VecRef<Scalar>& q, const VecRef<Scalar>& qd) {
  compute_velocities(model, data, q, qd);
  Scalar T = Scalar(0);
  for (int i = 0; i < model.nlink; ++i) {
    const Vec6<Scalar>& v = data.link_v_W[i];
    T += v.dot(data.link_I_W[i].apply(v));
  }
  data.T = T / Scalar(2);
  return data.T;
}

template <typename Scalar>
const Scalar& compute_potential_energy(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                       const VecRef<Scalar>& q) {
  compute_forward_kinematics(model, data, q);
  Scalar U = Scalar(0);
  for (int i = 0; i < model.nlink; ++i) {
    U -= model.link_mass[i] * model.gravity.dot(data.link_com_W[i]);
  }
  data.U = U;
  return data.U;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_ENERGY(S)                                                                   \
  template const S& compute_kinetic_energy(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&, \
                                           const VecRef<S>&);                               \
  template const S& compute_potential_energy(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&);
