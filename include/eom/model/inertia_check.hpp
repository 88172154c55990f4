// Physical validity of a rotational inertia tensor.
#pragma once

#include <string>

#include "eom/spatial/types.hpp"

namespace eom {

/// "" if I (about the centre of mass, kg m^2) is physical: symmetric, positive
/// definite, and its principal moments satisfy the triangle inequality
/// A + B >= C. Otherwise one sentence saying what is wrong, with the numbers.
std::string inertia_problem(const Mat3<double>& I);

/// True if I is symmetric and positive semi-definite, so the problem found by
/// inertia_problem is only a degenerate tensor (rank-deficient, a point mass,
/// or off the triangle inequality), as published robot files often contain.
bool inertia_is_degenerate_only(const Mat3<double>& I);

}  // namespace eom
