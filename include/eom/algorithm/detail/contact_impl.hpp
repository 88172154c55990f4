// Template bodies of contact.hpp; included only by src/algorithm/*.cpp and
// the symbolic layer's instantiations.
#pragma once

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"

namespace eom {

template <typename Scalar>
void compute_contact_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                const VecRef<Scalar>& qd) {
  if (data.contact_J.rows() != model.ncontact_row) {
    throw ArgumentError("compute_contact_kinematics: data has " + std::to_string(data.contact_J.rows()) +
                        " contact rows, the model " + std::to_string(model.ncontact_row) +
                        ": make Data again after adding contacts");
  }
  compute_velocities(model, data, q, qd);
  data.contact_J.setZero();
  for (int c = 0; c < model.ncontact; ++c) {
    const int link = model.contact_link[c];
    const Vec3<Scalar> p = contact_point_W(model, data, c);
    const Vec6<Scalar>& v = data.link_v_W[link];
    const Vec3<Scalar> w = v.template tail<3>();
    const Vec3<Scalar> pd = v.template head<3>() + w.cross(p);
    // spatial acceleration of the link at qdd = 0: sum of dS_k qd_k above it
    Vec6<Scalar> a = Vec6<Scalar>::Zero();
    const int row = model.contact_row[c];
    const int dim = contact_dim(model.contact_type[c]);
    for (int i = link; i >= 0; i = model.link_parent[i]) {
      const int v0 = model.joint_v_index[i];
      for (int k = v0; k < v0 + joint_nv(model.joint_type[i]); ++k) {
        a += data.joint_dS_W.col(k) * qd[k];
        // column k: joint k's twist, moved from the world origin to the point
        const Vec3<Scalar> Jk =
            data.joint_S_W.col(k).template head<3>() + data.joint_S_W.col(k).template tail<3>().cross(p);
        for (int r = 0; r < dim; ++r) data.contact_J(row + r, k) = Jk[r];
      }
    }
    // classical acceleration of the point: a_O + alpha x p + w x pd
    const Vec3<Scalar> bias = a.template head<3>() + a.template tail<3>().cross(p) + w.cross(pd);
    for (int r = 0; r < dim; ++r) data.contact_Jdqd[row + r] = bias[r];
    data.contact_p_W.col(c) = p;
    data.contact_v_W.col(c) = pd;
  }
}

template <typename Scalar>
void anchor_contacts(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  for (int c = 0; c < model.ncontact; ++c) data.contact_anchor_W.col(c) = data.contact_p_W.col(c);
}

}  // namespace eom

// Explicit instantiation for a scalar S (double here; the symbolic layer adds its own).
#define EOM_INSTANTIATE_CONTACT(S)                                                                        \
  template void compute_contact_kinematics(const ModelTpl<S>&, DataTpl<S>&, const VecRef<S>&,             \
                                           const VecRef<S>&);                                             \
  template void anchor_contacts(const ModelTpl<S>&, DataTpl<S>&);
