#include "eom/algorithm/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

#include "eom/core/check.hpp"

namespace eom {

namespace {
void require_square(const MatX<double>& A, const char* what) {
  if (A.rows() != A.cols())
    throw ArgumentError(std::string(what) + ": the matrix is " + std::to_string(A.rows()) + " x " +
                        std::to_string(A.cols()) + ", not square");
}
}  // namespace

VecX<double> symmetric_eigenvalues(const MatX<double>& A) {
  require_square(A, "symmetric_eigenvalues");
  if (A.size() == 0) return VecX<double>();
  return Eigen::SelfAdjointEigenSolver<MatX<double>>(A, Eigen::EigenvaluesOnly).eigenvalues();
}

VecX<std::complex<double>> eigenvalues(const MatX<double>& A) {
  require_square(A, "eigenvalues");
  if (A.size() == 0) return VecX<std::complex<double>>();
  return Eigen::EigenSolver<MatX<double>>(A, false).eigenvalues();
}

}  // namespace eom
