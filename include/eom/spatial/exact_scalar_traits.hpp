// What Eigen needs to know about an exact (non-floating) scalar: eom's
// symbolic TrigPoly and codegen's Traced. No rounding, so no epsilon.
#pragma once

#include <Eigen/Core>

namespace eom {

template <typename T, int add_cost, int mul_cost>
struct ExactScalarTraits : Eigen::GenericNumTraits<T> {
  using Real = T;
  using NonInteger = T;
  using Nested = T;
  using Literal = T;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = add_cost,
    MulCost = mul_cost
  };
  static inline Real epsilon() { return Real(0); }
  static inline Real dummy_precision() { return Real(0); }
  static inline int digits10() { return 0; }
};

}  // namespace eom
