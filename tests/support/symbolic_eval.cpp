#include "support/symbolic_eval.hpp"

#include <gtest/gtest.h>

namespace eom::test {

double value_of(const GiNaC::ex& e, const GiNaC::lst& at) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(at));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) {
    ADD_FAILURE() << "no numeric value: " << v;
    return 0;
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Eigen::MatrixXd value_of(const ExMatrix& m, const GiNaC::lst& at) {
  Eigen::MatrixXd out(m.rows, m.cols);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) out(r, c) = value_of(m(r, c), at);
  return out;
}

}  // namespace eom::test
