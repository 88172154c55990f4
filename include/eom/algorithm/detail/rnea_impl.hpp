// Template bodies of rnea.hpp; included only by src/algorithm/*.cpp.
#pragma once

#include "eom/algorithm/check.hpp"
#include "eom/algorithm/rnea.hpp"
#include "eom/spatial/spatial.hpp"

namespace eom {
namespace detail {

// One Newton-Euler sweep. qdd == nullptr means zero acceleration; gravity
// false drops G. Writes the generalized forces into out (nv).
template <typename Scalar>
void rnea_pass(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
               const VecRef<Scalar>& qd, const VecRef<Scalar>* qdd, bool gravity,
               VecX<Scalar>& out) {
  if (qdd != nullptr) check_size("compute_inverse_dynamics", "qdd", qdd->size(), "nv", model.nv);
  compute_velocities(model, data, q, qd);
  // gravity enters as an upward acceleration of the world: a_0 = (-g, 0)
  Vec6<Scalar> a_world = Vec6<Scalar>::Zero();
  if (gravity) a_world.template head<3>() = -model.gravity;
  // forward pass: accelerations, then each link's net force I a + v x* I v
  for (int i = 0; i < model.nlink; ++i) {
    const int parent = model.link_parent[i];
    Vec6<Scalar>& a = data.link_a_W[i];
    a = parent >= 0 ? data.link_a_W[parent] : a_world;
    const int k = model.joint_q_index[i];
    if (k >= 0) {
      a += data.joint_dS_W[i] * qd[k];
      if (qdd != nullptr) a += data.joint_S_W[i] * (*qdd)[k];
    }
    const Mat6<Scalar>& I = data.link_I_W[i];
    const Vec6<Scalar>& v = data.link_v_W[i];
    data.link_f_W[i] = I * a + force_cross<Scalar>(v, I * v);
  }
  // backward pass: project onto the joint axis, pass the force to the parent
  for (int i = model.nlink - 1; i >= 0; --i) {
    const int k = model.joint_q_index[i];
    if (k >= 0) out[k] = data.joint_S_W[i].dot(data.link_f_W[i]);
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
