// Numeric values of closed forms, for symbolic = numeric checks.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <ginac/ginac.h>

#include "eom/symbolic/equations.hpp"

namespace eom::test {

/// An Eigen vector as the std::vector that Equations::point takes.
inline std::vector<double> std_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

/// The value of e with the substitutions applied; fails the test if a symbol remains.
double value_of(const GiNaC::ex& e, const GiNaC::lst& at);

/// Every entry of a term at the point.
Eigen::MatrixXd value_of(const ExMatrix& m, const GiNaC::lst& at);

}  // namespace eom::test
