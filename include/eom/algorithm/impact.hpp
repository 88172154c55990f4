// Rigid impacts: the velocity jump when contacts close, and the hybrid reset
// (impact, then relabelling of the legs).
#pragma once

#include <string>
#include <vector>

#include "eom/algorithm/contact.hpp"

namespace eom {

struct ImpactOptions {
  /// Restitution e in [0, 1]: the closing contacts' velocities become -e
  /// times their value before (Poisson's hypothesis: the impulse is 1 + e times
  /// the plastic one). 0 is the perfectly inelastic impact of walking models;
  /// the kinetic energy lost is (1 - e^2) times the plastic impact's.
  double restitution = 0;
};

/// The impact map: with the contacts in `closed` (those that arrive and those
/// that stay) held after the impact, solves
///   [D -J^T; J 0] [qd+; Lambda] = [D qd-; -e J qd-]
/// through the factor of D and the contact-space inverse inertia (no
/// allocation). Contacts not in `closed` (released ones) move freely.
///
/// \param[in] qd_minus velocity just before the impact (dim model.nv)
/// \return data.qd_plus (nv); data.contact_impulse holds Lambda (N s) on the
/// closed rows, 0 elsewhere; data.contact_v_plus = J qd+ for every contact row;
/// data.contact_v_W keeps the velocities before. Throws ArgumentError as
/// compute_constrained_dynamics does, or for e outside [0, 1].
template <typename Scalar>
const VecX<Scalar>& compute_impact(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const VecRef<Scalar>& q,
                                   const VecRef<Scalar>& qd_minus, ContactSet closed, const ImpactOptions& options = {});

/// Applies model.relabel (identity when the model has none):
/// q_out = A q + b, qd_out = A_v qd. No allocation.
void apply_relabel(const Model& model, const VecRef<double>& q, const VecRef<double>& qd, VecX<double>& q_out,
                   VecX<double>& qd_out);

/// The hybrid reset: compute_impact, then apply_relabel to (q, qd+).
/// \return data.reset_qd; data.reset_q holds the relabelled configuration.
const VecX<double>& compute_reset(const Model& model, Data& data, const VecRef<double>& q,
                                  const VecRef<double>& qd_minus, ContactSet closed, const ImpactOptions& options = {});

/// The ground's unit normal: against gravity (world z when there is none).
Vec3<double> ground_normal(const Model& model);

/// A contact's stacked rows (of contact_impulse, contact_v_plus, ...) split
/// along the ground normal n: the normal part n.x and the size of the rest.
struct NormalSplit {
  double normal = 0;
  double tangential = 0;
};
NormalSplit split_normal(const Model& model, int contact, const VecX<double>& rows, const Vec3<double>& n);

/// After compute_impact: the assumptions of a rigid, sticking impact that
/// fail, one line each ("" when they hold): a negative normal impulse (the
/// ground would pull), an impulse outside the friction cone |t| <= mu n
/// (mu < 0: not checked), a released contact that moves into the ground.
std::vector<std::string> check_impact(const Model& model, const Data& data, ContactSet closed, ContactSet released,
                                      double mu);

extern template const VecX<double>& compute_impact(const Model&, Data&, const VecRef<double>&, const VecRef<double>&,
                                                   ContactSet, const ImpactOptions&);

}  // namespace eom
