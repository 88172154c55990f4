#include "eom/algorithm/detail/jacobian_impl.hpp"

namespace eom {
template const Mat6X<double>& compute_point_jacobian(const Model&, Data&, const VecRef<double>&,
                                                     int, const Vec3<double>&);
template const Mat6X<double>& compute_com_jacobian(const Model&, Data&, const VecRef<double>&,
                                                   int);
template const Mat6X<double>& compute_link_jacobian(const Model&, Data&, const VecRef<double>&,
                                                    int);
}  // namespace eom
