// The energy route: the seed's LagrangianDynamics as a library call. From
// T(q, qd), U(q) and the actuated quantities q_act(q):
//   D = d^2 T / d qd^2,  C_kj = 1/2 sum_i (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qd_i,
//   G = dU/dq,  B = (d q_act / d q)^T.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "eom/symbolic/model_spec.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/equations.hpp"

namespace eom {

/// What an energy file says (docs/model-format.md, "Energy files").
struct EnergySpec {
  std::string file;
  std::string name;
  std::vector<ParameterSpec> parameters;
  std::vector<GiNaC::symbol> q;   // coordinates, in order
  std::vector<GiNaC::symbol> qd;  // velocities, q_i + "dot"
  GiNaC::ex T;                    // kinetic energy, definitions and dt() expanded
  GiNaC::ex U;                    // potential energy
  SourceLocation T_where, U_where;
  std::vector<InputSpec> inputs;  // actuated quantities, expressions of q
};

/// The closed forms T, U, D, C, Cqd, G, B from the energies.
Equations lagrange_equations(const EnergySpec& spec, const KeepSymbolic& keep = {},
                             const ParameterValues& overrides = {});

}  // namespace eom
