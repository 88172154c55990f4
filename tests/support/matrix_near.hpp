// expect_matrix_near: compares two matrices and reports the worst entry.
#pragma once

#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace eom::test {

template <typename A, typename B>
::testing::AssertionResult matrix_near(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                       double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  Eigen::Index wr = 0, wc = 0;
  double worst = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double d = std::abs(double(a(r, c)) - double(b(r, c)));
      if (!(d <= worst)) {
        worst = d;
        wr = r;
        wc = c;
      }
    }
  }
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s << "worst entry (" << wr << "," << wc << "): " << a(wr, wc) << " vs " << b(wr, wc)
    << ", difference " << worst << " > tolerance " << tol << "\nfirst:\n"
    << a << "\nsecond:\n"
    << b;
  return ::testing::AssertionFailure() << s.str();
}

/// A matrix from rows: matrix({{1, 2}, {3, 4}}).
inline Eigen::MatrixXd matrix(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index r = 0;
  for (const auto& row : rows) {
    Eigen::Index c = 0;
    for (double x : row) out(r, c++) = x;
    ++r;
  }
  return out;
}

/// 1 + the largest |entry|: the scale relative tolerances multiply.
inline double scale(const Eigen::MatrixXd& m) { return 1.0 + m.cwiseAbs().maxCoeff(); }

}  // namespace eom::test

#define EXPECT_MATRIX_NEAR(a, b, tol) EXPECT_TRUE(::eom::test::matrix_near((a), (b), (tol)))
