// Tests eigenvalues.hpp: known spectra, a random symmetric matrix rebuilt
// from its eigenvalues' invariants, and non-square input refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <random>

#include "eom/algorithm/eigenvalues.hpp"
#include "eom/core/check.hpp"
#include "support/matrix_near.hpp"

namespace eom {
namespace {

TEST(Eigenvalues, SymmetricAscending) {
  Eigen::MatrixXd A(3, 3);
  A << 2, 1, 0, 1, 2, 0, 0, 0, -4;
  EXPECT_MATRIX_NEAR(symmetric_eigenvalues(A), Eigen::Vector3d(-4, 1, 3), 1e-14);
}

TEST(Eigenvalues, ARotationHasAComplexPair) {
  const double c = std::cos(0.3), s = std::sin(0.3);
  Eigen::MatrixXd R(2, 2);
  R << c, -s, s, c;
  const Eigen::VectorXcd l = eigenvalues(R);
  ASSERT_EQ(l.size(), 2);
  EXPECT_NEAR(std::abs(l[0]), 1.0, 1e-14);
  EXPECT_NEAR(std::abs(std::arg(l[0])), 0.3, 1e-14);
  EXPECT_NEAR(std::abs(l[0] - std::conj(l[1])), 0.0, 1e-14);
}

TEST(Eigenvalues, TraceAndDeterminantOfRandomMatrices) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 7; ++n) {
    Eigen::MatrixXd A(n, n);
    for (Eigen::Index k = 0; k < A.size(); ++k) A.data()[k] = normal(rng);
    const Eigen::VectorXcd l = eigenvalues(A);
    EXPECT_NEAR(std::abs(l.sum() - A.trace()), 0.0, 1e-12 * n);
    EXPECT_NEAR(std::abs(l.prod() - A.determinant()), 0.0, 1e-11 * (1 + std::abs(A.determinant())));
    const Eigen::MatrixXd S = A + A.transpose();
    const Eigen::VectorXd m = symmetric_eigenvalues(S);
    EXPECT_TRUE(std::is_sorted(m.data(), m.data() + m.size()));
    EXPECT_NEAR(m.sum(), S.trace(), 1e-12 * n);
    EXPECT_NEAR(m.squaredNorm(), S.squaredNorm(), 1e-11 * S.squaredNorm());
  }
  EXPECT_EQ(eigenvalues(Eigen::MatrixXd()).size(), 0);
}

TEST(Eigenvalues, NonSquareIsAnArgumentError) {
  EXPECT_THROW(symmetric_eigenvalues(Eigen::MatrixXd::Zero(2, 3)), ArgumentError);
  EXPECT_THROW(eigenvalues(Eigen::MatrixXd::Zero(3, 2)), ArgumentError);
}

}  // namespace
}  // namespace eom
