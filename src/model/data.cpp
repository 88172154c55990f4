#include "eom/model/data.hpp"

#include "eom/symbolic/trig_poly.hpp"

namespace eom {

template <typename Scalar>
DataTpl<Scalar>::DataTpl(const ModelTpl<Scalar>& model)
    : link_R_WL(model.nlink, Mat3<Scalar>::Identity()),
      link_p_WL(model.nlink, Vec3<Scalar>::Zero()),
      link_com_W(model.nlink, Vec3<Scalar>::Zero()),
      joint_S_W(model.nlink, Vec6<Scalar>::Zero()),
      link_I_W(model.nlink, Mat6<Scalar>::Zero()),
      P(Mat3X<Scalar>::Zero(3, static_cast<Eigen::Index>(model.body_link.size()))),
      link_v_W(model.nlink, Vec6<Scalar>::Zero()),
      link_com_vel_W(model.nlink, Vec3<Scalar>::Zero()),
      joint_dS_W(model.nlink, Vec6<Scalar>::Zero()),
      Pdot(Mat3X<Scalar>::Zero(3, static_cast<Eigen::Index>(model.body_link.size()))),
      composite_I_W(model.nlink, Mat6<Scalar>::Zero()),
      composite_B_W(model.nlink, Mat6<Scalar>::Zero()),
      link_a_W(model.nlink, Vec6<Scalar>::Zero()),
      link_f_W(model.nlink, Vec6<Scalar>::Zero()),
      subtree_mass(model.nlink, Scalar(0)),
      subtree_mass_com(model.nlink, Vec3<Scalar>::Zero()),
      D(MatX<Scalar>::Zero(model.nv, model.nv)),
      C(MatX<Scalar>::Zero(model.nv, model.nv)),
      Cqd(VecX<Scalar>::Zero(model.nv)),
      G(VecX<Scalar>::Zero(model.nv)),
      tau(VecX<Scalar>::Zero(model.nv)),
      qdd(VecX<Scalar>::Zero(model.nv)),
      J(Mat6X<Scalar>::Zero(6, model.nv)),
      rhs(VecX<Scalar>::Zero(model.nv)),
      D_cholesky(model.nv) {}

template struct DataTpl<double>;
template struct DataTpl<TrigPoly>;

}  // namespace eom
