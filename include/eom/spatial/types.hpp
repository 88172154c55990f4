// Fixed-size Eigen aliases used throughout eom, templated on the scalar.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace eom {

template <typename S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S> using Mat3 = Eigen::Matrix<S, 3, 3>;
// Spatial vectors are stacked [linear; angular], as in Pinocchio.
template <typename S> using Vec6 = Eigen::Matrix<S, 6, 1>;
template <typename S> using Mat6 = Eigen::Matrix<S, 6, 6>;
template <typename S> using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S> using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S> using Mat6X = Eigen::Matrix<S, 6, Eigen::Dynamic>;
template <typename S> using Mat3X = Eigen::Matrix<S, 3, Eigen::Dynamic>;

}  // namespace eom
