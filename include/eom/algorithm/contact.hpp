// Kinematics of the model's contact points: positions, velocities, the
// constraint Jacobian J and its bias dJ/dt qd, in one pass.
#pragma once

#include <string>

#include "eom/core/check.hpp"
#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Every contact of the model at (q, qd): data.contact_p_W and contact_v_W
/// (3 x ncontact), and for the stacked constraint rows (model.contact_row;
/// world x, y, z for a point, x, y for a planar point) data.contact_J
/// (ncontact_row x nv) and data.contact_Jdqd (ncontact_row), so that the rows'
/// acceleration is J qdd + dJ/dt qd. Runs compute_velocities.
template <typename Scalar>
void compute_contact_kinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                const VecRef<Scalar>& qd);

/// Contact c's point in the world from data's link poses (after
/// compute_forward_kinematics or compute_contact_kinematics; not after
/// compute_mass_matrix, which computes the world-frame kinematics too).
template <typename Scalar>
Vec3<Scalar> contact_point_W(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int c) {
  const int link = model.contact_link[static_cast<std::size_t>(c)];
  return data.link_p_WL[static_cast<std::size_t>(link)] + data.link_R_WL[static_cast<std::size_t>(link)] * model.contact_point[static_cast<std::size_t>(c)];
}

/// Copies the contacts' current positions (data.contact_p_W, after
/// compute_contact_kinematics) into data.contact_anchor_W: the points that
/// Baumgarte stabilisation holds them at.
template <typename Scalar>
void anchor_contacts(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data);

extern template void compute_contact_kinematics(const Model&, Data&, const VecRef<double>&, const VecRef<double>&);
extern template void anchor_contacts(const Model&, Data&);

namespace detail {
/// Throws ArgumentError when data was made before contacts were added to
/// model, or `set` names a contact the model does not have.
template <typename Scalar>
void check_contacts(const char* function, const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, ContactSet set) {
  if (data.contact_J.rows() != model.ncontact_row) {
    throw ArgumentError(std::string(function) + ": data has " + std::to_string(data.contact_J.rows()) +
                        " contact rows, the model " + std::to_string(model.ncontact_row) +
                        ": make Data again after adding contacts");
  }
  if (model.ncontact < ContactSet::kMaxContacts && (set.bits() >> model.ncontact) != 0) {
    throw ArgumentError(std::string(function) + ": the contact set names a contact beyond model.ncontact = " +
                        std::to_string(model.ncontact));
  }
}
}  // namespace detail

}  // namespace eom
