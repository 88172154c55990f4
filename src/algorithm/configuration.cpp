#include "eom/algorithm/configuration.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "eom/core/check.hpp"
#include "eom/spatial/rotation.hpp"

namespace eom {
namespace {

// The coefficients of SE(3)'s left Jacobian V(w) = 1 + a [w]x + b [w]x^2 and of
// its inverse 1 - [w]x / 2 + c [w]x^2, with series near zero.
struct SeriesCoefficients {
  double a, b, c;
};
SeriesCoefficients coefficients(double theta) {
  const double t2 = theta * theta;
  if (theta < 1e-4) return {0.5 - t2 / 24, 1.0 / 6 - t2 / 120, 1.0 / 12 + t2 / 720};
  const double s = std::sin(theta), co = std::cos(theta);
  return {(1 - co) / t2, (theta - s) / (t2 * theta), (1 - theta * s / (2 * (1 - co))) / t2};
}

Eigen::Quaterniond quaternion_of(const VecRef<double>& q, int i) {
  return Eigen::Quaterniond(q[i + 6], q[i + 3], q[i + 4], q[i + 5]).normalized();
}

}  // namespace

VecX<double> neutral_configuration(const Model& model) {
  VecX<double> q = VecX<double>::Zero(model.nq);
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_type[i] == JointType::kFree) q[model.joint_q_index[i] + 6] = 1.0;
  }
  return q;
}

double normalize_configuration(const Model& model, VecX<double>& q) {
  detail::check_size("normalize_configuration", "q", q.size(), "nq", model.nq);
  double worst = 0;
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_type[i] != JointType::kFree) continue;
    auto quat = q.segment<4>(model.joint_q_index[i] + 3);
    const double norm = quat.norm();
    if (!(norm > 1e-12) || !std::isfinite(norm)) {
      const int k = model.joint_q_index[i] + 3;
      throw ArgumentError("the quaternion (" + model.coordinate_name[k] + " ... " + model.coordinate_name[k + 3] +
                          ") of free joint '" + model.link_name[i] + "' is " +
                          (std::isfinite(norm) ? "zero" : "not finite") + "; it must be a rotation, e.g. 0 0 0 1");
    }
    worst = std::max(worst, std::abs(norm - 1));
    quat /= norm;
  }
  return worst;
}

void integrate(const Model& model, const VecRef<double>& q, const VecRef<double>& v, double dt,
               VecX<double>& out) {
  detail::check_size("integrate", "q", q.size(), "nq", model.nq);
  detail::check_size("integrate", "v", v.size(), "nv", model.nv);
  out.resize(model.nq);
  for (int i = 0; i < model.nlink; ++i) {
    const int qi = model.joint_q_index[i], vi = model.joint_v_index[i];
    switch (model.joint_type[i]) {
      case JointType::kFixed: break;
      case JointType::kRevolute:
      case JointType::kPrismatic: out[qi] = q[qi] + v[vi] * dt; break;
      case JointType::kFree: {
        // X exp(dt v): rotate by exp(w dt), move by R V(w dt) (v dt)
        const Vec3<double> w = v.segment<3>(vi + 3) * dt, lin = v.segment<3>(vi) * dt;
        const double theta = w.norm();
        const SeriesCoefficients k = coefficients(theta);
        const Mat3<double> wx = skew<double>(w);
        const Vec3<double> step = lin + k.a * (wx * lin) + k.b * (wx * (wx * lin));
        const Eigen::Quaterniond r = quaternion_of(q, qi);
        const double half = theta / 2;
        const double sinc_half = theta < 1e-4 ? 0.5 - theta * theta / 48 : std::sin(half) / theta;
        const Eigen::Quaterniond delta(std::cos(half), sinc_half * w.x(), sinc_half * w.y(), sinc_half * w.z());
        out.segment<3>(qi) = q.segment<3>(qi) + r * step;
        out.segment<4>(qi + 3) = (r * delta).normalized().coeffs();
        break;
      }
    }
  }
}

VecX<double> integrate(const Model& model, const VecRef<double>& q, const VecRef<double>& v, double dt) {
  VecX<double> out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

void difference(const Model& model, const VecRef<double>& q0, const VecRef<double>& q1,
                VecX<double>& out) {
  detail::check_size("difference", "q0", q0.size(), "nq", model.nq);
  detail::check_size("difference", "q1", q1.size(), "nq", model.nq);
  out.resize(model.nv);
  for (int i = 0; i < model.nlink; ++i) {
    const int qi = model.joint_q_index[i], vi = model.joint_v_index[i];
    switch (model.joint_type[i]) {
      case JointType::kFixed: break;
      case JointType::kRevolute:
      case JointType::kPrismatic: out[vi] = q1[qi] - q0[qi]; break;
      case JointType::kFree: {
        // log(X0^-1 X1): w from the relative rotation, v = V(w)^-1 R0^T (p1 - p0)
        const Eigen::Quaterniond r0 = quaternion_of(q0, qi);
        Eigen::Quaterniond rel = r0.conjugate() * quaternion_of(q1, qi);
        if (rel.w() < 0) rel.coeffs() = -rel.coeffs();
        const double s = rel.vec().norm();
        const double theta = 2 * std::atan2(s, rel.w());
        const Vec3<double> w = s < 1e-12 ? Vec3<double>(2 * rel.vec() / rel.w()) : Vec3<double>(theta / s * rel.vec());
        const Vec3<double> p = r0.conjugate() * Vec3<double>(q1.segment<3>(qi) - q0.segment<3>(qi));
        const Mat3<double> wx = skew<double>(w);
        const SeriesCoefficients k = coefficients(w.norm());
        out.segment<3>(vi) = p - 0.5 * (wx * p) + k.c * (wx * (wx * p));
        out.segment<3>(vi + 3) = w;
        break;
      }
    }
  }
}

VecX<double> difference(const Model& model, const VecRef<double>& q0, const VecRef<double>& q1) {
  VecX<double> out(model.nv);
  difference(model, q0, q1, out);
  return out;
}

}  // namespace eom
