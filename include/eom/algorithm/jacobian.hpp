// Jacobians of points on links: linear velocity and angular velocity.
#pragma once

#include "eom/algorithm/kinematics.hpp"

namespace eom {

/// Jacobian of a point fixed on a link: rows 0-2 map qd to the point's
/// velocity in W (m/s), rows 3-5 to the link's angular velocity in W (rad/s).
///
/// \param[in] q     generalized coordinates (dim model.nq)
/// \param[in] link  index of the link
/// \param[in] p_L   the point, in the link frame (m)
/// \return data.J (6 x model.nv)
template <typename Scalar>
const Mat6X<Scalar>& compute_point_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                            const VecRef<Scalar>& q, int link,
                                            const Vec3<Scalar>& p_L);

/// Jacobian of a link's centre of mass (see compute_point_jacobian).
template <typename Scalar>
const Mat6X<Scalar>& compute_com_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                          const VecRef<Scalar>& q, int link);

/// Jacobian of a link frame's origin (see compute_point_jacobian).
template <typename Scalar>
const Mat6X<Scalar>& compute_link_jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                           const VecRef<Scalar>& q, int link);

extern template const Mat6X<double>& compute_point_jacobian(const Model&, Data&,
                                                            const VecRef<double>&, int,
                                                            const Vec3<double>&);
extern template const Mat6X<double>& compute_com_jacobian(const Model&, Data&,
                                                          const VecRef<double>&, int);
extern template const Mat6X<double>& compute_link_jacobian(const Model&, Data&,
                                                           const VecRef<double>&, int);

}  // namespace eom
