// Five-point central differences of f(q, qd) along q's tangent directions
// (integrate()) and along qd, the reference the analytic partials are tested
// against; and the error measure they are compared by.
#pragma once

#include <algorithm>

#include "eom/eom.hpp"

namespace eom::test {

struct TangentDifferences {
  Eigen::MatrixXd dq, dv;  // rows: f's entries; columns: q's tangents, qd
};

/// h = 1e-4: truncation ~h^4, and rounding noise 1e-4 of the 3-point rule's at h = 1e-6.
template <typename F>
TangentDifferences tangent_differences(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, F&& f) {
  const double h = 1e-4;
  const auto stencil = [&](const Eigen::VectorXd& a2, const Eigen::VectorXd& a1, const Eigen::VectorXd& b1,
                           const Eigen::VectorXd& b2) -> Eigen::VectorXd { return (8 * (a1 - b1) - (a2 - b2)) / (12 * h); };
  const Eigen::Index rows = f(q, qd).size();
  TangentDifferences out{Eigen::MatrixXd(rows, model.nv), Eigen::MatrixXd(rows, model.nv)};
  for (int k = 0; k < model.nv; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(model.nv);
    e[k] = h;
    out.dq.col(k) = stencil(f(integrate(model, q, 2 * e), qd), f(integrate(model, q, e), qd), f(integrate(model, q, -e), qd),
                            f(integrate(model, q, -2 * e), qd));
    out.dv.col(k) = stencil(f(q, qd + 2 * e), f(q, qd + e), f(q, qd - e), f(q, qd - 2 * e));
  }
  return out;
}

/// The largest entry of a - b over the largest of b (or over 1, when b is small).
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace eom::test
