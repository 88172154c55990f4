// The recursive form: a robot's equations of motion as a sequence of
// intermediate assignments (link rotations, velocities, accelerations, forces,
// composite inertias), in the spirit of Khalil's customized Newton-Euler.
// The same local-frame recursions that `eom codegen` unrolls run on a scalar
// that records each operation as an exact GiNaC expression: zeros and ones of
// the robot fold away, repeated subexpressions are named once, and results
// stay exact (and keep symbolic parameters). Its size grows linearly with the
// number of links, where the expanded closed forms grow exponentially.
#pragma once

#include <set>
#include <string>

#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/equations.hpp"

namespace eom {

/// The terms the recursive form can give: D, Cqd, G, B and tau (D qdd + C qd
/// + G by Newton-Euler); with `regressor`, Y and pi instead. The result's
/// `intermediates` hold the assignments in evaluation order, its terms are
/// expressions of them, and `operations` counts the work of evaluating all.
/// Sines and cosines of the coordinates are named S<k> and C<k> (k from 1
/// in q order), other intermediates t<n>.
Equations derive_recursive(const SymbolicModel& model, const std::set<std::string>& only = {}, bool regressor = false);

/// The arithmetic of evaluating `e` once: each n-term sum n - 1 additions,
/// each product of n factors n - 1 multiplications (numeric +-1 free,
/// divisions counted as multiplications, x^k as k - 1), each sin, cos or
/// sqrt one function.
OperationCount count_operations(const GiNaC::ex& e);

/// The operations of all of eq's intermediates and its terms' entries.
OperationCount count_operations(const Equations& eq);

}  // namespace eom
