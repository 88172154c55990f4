#include "eom/model/inertia_check.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

namespace eom {

std::string inertia_problem(const Mat3<double>& I) {
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  const double tol = 1e-12 * scale;
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > tol) {
    return "the inertia tensor is not symmetric";
  }
  const Eigen::SelfAdjointEigenSolver<Mat3<double>> solver(I, Eigen::EigenvaluesOnly);
  const Vec3<double> m = solver.eigenvalues();  // ascending
  if (!(m[0] > tol)) {
    return fmt::format(
        "the inertia tensor is not positive definite (principal moments {:.6g}, {:.6g}, {:.6g} "
        "kg m^2)",
        m[0], m[1], m[2]);
  }
  if (m[0] + m[1] < m[2] - tol) {
    return fmt::format(
        "the inertia tensor breaks the triangle inequality: principal moments {:.6g} + {:.6g} < "
        "{:.6g} kg m^2, which no mass distribution has",
        m[0], m[1], m[2]);
  }
  return "";
}

bool inertia_is_degenerate_only(const Mat3<double>& I) {
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) return false;
  const Eigen::SelfAdjointEigenSolver<Mat3<double>> solver(I, Eigen::EigenvaluesOnly);
  // round-off on a (near-)zero tensor leaves eigenvalues like -1e-20: zero for any real link
  return solver.eigenvalues()[0] >= -std::max(1e-12 * scale, 1e-15);
}

}  // namespace eom
