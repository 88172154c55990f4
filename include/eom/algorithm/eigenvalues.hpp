// Eigenvalues of dense matrices, compiled once in eom::dynamics. Eigen's
// eigen-solvers are 5-8 s of compile time in every translation unit that
// instantiates them (docs/development.md); callers use these instead.
#pragma once

#include <complex>

#include "eom/spatial/types.hpp"

namespace eom {

/// The eigenvalues of a symmetric matrix, ascending (its lower triangle is
/// read). Throws ArgumentError when A is not square.
VecX<double> symmetric_eigenvalues(const MatX<double>& A);

/// The eigenvalues of a square matrix, in Eigen's order (EigenSolver's, not
/// sorted). Throws ArgumentError when A is not square.
VecX<std::complex<double>> eigenvalues(const MatX<double>& A);

}  // namespace eom
