// Change of coordinates: new coordinates as functions of the old, qt = h(q),
// and the equations of motion in them. With J = dq/dqt:
//   Dt = J^T D J,  Ct = J^T C J + J^T D Jdot,  Gt = J^T G,  Bt = J^T B
// (for an affine map qt = T q + d, J = T^-1 and Jdot = 0; seed 000 1.2 (e), (f)).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <ginac/ginac.h>

#include "eom/symbolic/expression.hpp"
#include "eom/model/model.hpp"
#include "eom/symbolic/equations.hpp"

namespace eom {

struct CoordinateMap {
  std::vector<GiNaC::symbol> old_q, old_qd;  // q, qd
  std::vector<GiNaC::symbol> new_q, new_qd;  // qt, qtdot
  std::vector<GiNaC::ex> h;                  // qt = h(q)
  GiNaC::matrix T;                           // dh/dq (constant when affine)
  bool affine = false;
  GiNaC::matrix T_inverse;                   // affine only
  std::vector<GiNaC::ex> d;                  // affine only: qt = T q + d
  std::vector<GiNaC::ex> inverse;            // affine only: q = T^-1 (qt - d)
};

/// Parses "x, y, th1 = q1 + q3 - pi, th2 = pi - q2 - q3, th3 = q3": one entry
/// per new coordinate, `name = expression of the old coordinates`, or a bare
/// old name to keep it. Parameters may appear. Throws InputError (`--to`) for
/// a wrong count, a repeated or clashing name, a bad expression, or a map
/// whose Jacobian is singular everywhere (affine) — a map that is invertible
/// nowhere.
CoordinateMap parse_coordinate_map(const std::string& text, const std::vector<GiNaC::symbol>& old_q,
                                   const SymbolTable& parameters);

/// The closed forms in the new coordinates (affine maps): D, C, Cqd, G, B, T, U
/// of `eq` rewritten with q = T^-1 (qt - d), qd = T^-1 qtdot, and simplified.
Equations transform_equations(const Equations& eq, const CoordinateMap& map);

/// Everything at one state, for any smooth map.
struct TransformedState {
  Eigen::VectorXd qt, qtd;    // the state in the new coordinates
  Eigen::MatrixXd T, J;       // dqt/dq and its inverse dq/dqt
  Eigen::MatrixXd D, C, B;    // in the new coordinates
  Eigen::VectorXd Cqd, G;
  double T_energy = 0;        // kinetic energy, the same in both sets
};

/// Throws InputError (`--q`) if the map's Jacobian is singular at q.
TransformedState transform_at_state(const Model& model, const CoordinateMap& map, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd);

/// The old state (q, qd) of a new one (qt, qtdot): exact for affine maps,
/// Newton's method from `guess` otherwise. Throws InputError (`--q`) if it
/// does not converge or the map is singular on the way.
void old_state(const CoordinateMap& map, const Eigen::VectorXd& qt, const Eigen::VectorXd& qtd,
               const Eigen::VectorXd& guess, Eigen::VectorXd& q, Eigen::VectorXd& qd);

/// An energy file (see docs/model-format.md) of the transformed system, so
/// that `eom lagrange` and `eom eval` work in the new coordinates.
std::string write_energy_file(const Equations& transformed, const std::vector<std::string>& actuated,
                              const std::string& source);

}  // namespace eom
