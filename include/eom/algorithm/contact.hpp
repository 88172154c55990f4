// Kinematics of the model's contact points: positions, velocities, the
// constraint Jacobian J and its bias dJ/dt qd, in one pass.
#pragma once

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
void check_contacts(const char* function, const Model& model, const Data& data, ContactSet set);
}  // namespace detail

}  // namespace eom
