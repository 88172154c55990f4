// Template bodies of rnea.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/rnea.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {
namespace detail {

// One Newton-Euler sweep. qdd == nullptr means zero acceleration; gravity
// false drops G. Writes the generalized forces into out (nv). With
// velocities_done, compute_velocities has run for this q, qd already.
template <typename Scalar>
void rnea_pass(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
               const VecRef<Scalar>& qd, const VecRef<Scalar>* qdd, bool gravity,
               VecX<Scalar>& out, bool velocities_done = false) {
  if (qdd != nullptr) check_size("compute_inverse_dynamics", "qdd", qdd->size(), "nv", model.nv);
  if (!velocities_done) compute_velocities(model, data, q, qd);
  // gravity enters as an upward acceleration of the world: a_0 = (-g, 0)
  Vec6<Scalar> a_world = Vec6<Scalar>::Zero();
  if (gravity) a_world.template head<3>() = -model.gravity;
  // forward pass: accelerations, then each link's net force I a + v x* I v
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    Vec6<Scalar>& a = data.link_a_W[i];
    a = parent >= 0 ? data.link_a_W[parent] : a_world;
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) {
      a += data.joint_dS_W.col(k) * qd[k];
      if (qdd != nullptr) a += data.joint_S_W.col(k) * (*qdd)[k];
    }
    const BodyInertia<Scalar>& I = data.link_I_W[i];
    const Vec6<Scalar>& v = data.link_v_W[i];
    data.link_f_W[i] = I.apply(a) + force_cross<Scalar>(v, I.apply(v));
  }
  // backward pass: project onto the joint axes, pass the force to the parent
  for (int i = model.nlink - 1; i >= 0; --i) {
    const int v0 = model.joint_v_index[i];
    const int n = joint_nv(model.joint_type[i]);
    for (int k = v0; k < v0 + n; ++k) out[k] = data.joint_S_W.col(k).dot(data.link_f_W[i]);
    const int parent = model.link_parent[i];
    if (parent >= 0) data.link_f_W[parent] += data.link_f_W[i];
  }
}

}  // namespace detail

template <typename Scalar>
const VecX<Scalar>& compute_inverse_dynamics(const ModelTpl<Scalar>& model,
                                             DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                             const VecRef<Scalar>& qd, const VecRef<Scalar>& qdd) {
  detail::rnea_pass<Scalar>(model, data, q, qd, &qdd, true, data.tau);
  return data.tau;
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_RNEA(S)                                                                  \
  template const VecX<S>& compute_inverse_dynamics(const ModelTpl<S>&, DataTpl<S>&,        \
                                                   const VecRef<S>&, const VecRef<S>&,     \
                                                   const VecRef<S>&);
