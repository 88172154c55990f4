// What a model file says, before any number is fixed: every quantity is a
// GiNaC expression that may name the file's parameters, and every item keeps
// the line it came from so that later checks can point at it.
#pragma once

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "eom/core/error.hpp"
#include "eom/io/model_description.hpp"  // ParameterValues
#include "eom/model/joint.hpp"

namespace eom {

using Expr3 = std::array<GiNaC::ex, 3>;

/// A named numeric parameter (`m_leg: 5`), usable in the file's expressions.
struct ParameterSpec {
  std::string name;
  GiNaC::symbol symbol;  // stands for the parameter in every expression
  GiNaC::ex value;       // may refer to earlier parameters
  SourceLocation where;
};

/// One link and the joint that attaches it to its parent.
struct LinkSpec {
  std::string name;
  SourceLocation where;
  std::string parent;  // "world" for the root
  SourceLocation parent_where;

  JointType joint_type = JointType::kFixed;
  std::string joint_name;  // URDF joint name; "" in model files (the coordinate or link name is used)
  SourceLocation joint_where;
  std::string coordinate;                       // name of the joint's q; "" if fixed
  Expr3 axis = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(1)};  // in the joint frame
  Expr3 origin_xyz = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)};  // joint frame in parent
  Expr3 origin_rpy = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)};  // URDF roll-pitch-yaw
  std::optional<std::array<GiNaC::ex, 9>> origin_rotation;  // row-major; replaces rpy when set
  // joint limits (URDF <limit>); infinite where none is given
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity(), effort_limit = std::numeric_limits<double>::infinity();

  bool has_mass = false;  // a link without `mass` is a massless frame
  GiNaC::ex mass = 0;
  SourceLocation mass_where;
  Expr3 com = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)};  // in the link frame
  // ixx iyy izz ixy ixz iyz, about the CoM, in the link frame
  std::array<GiNaC::ex, 6> inertia = {0, 0, 0, 0, 0, 0};
  bool izz_only = false;  // only izz given: a planar model's link (ixx = iyy = izz is then assumed)
  SourceLocation inertia_where;
};

/// One input: an expression of the coordinates that the input acts on.
struct InputSpec {
  std::string name;     // as written, e.g. "q1" or "th1 - th3 + pi"
  GiNaC::ex value;      // in the coordinate symbols
  SourceLocation where;
};

/// A contact point: `{name: foot1, link: leg1, point: [0, l_leg, 0], type: planar_point}`.
struct ContactSpec {
  std::string name;
  SourceLocation where;
  std::string link;
  Expr3 point = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)};  // in the link frame
  ContactType type = ContactType::kPoint;
};

/// One line of `relabel:` (`q1: q2`): the coordinate's new value as an
/// expression of the old coordinates, affine.
struct RelabelSpec {
  std::string coordinate;
  GiNaC::ex value;
  SourceLocation where;
};

/// A whole model file.
struct ModelSpec {
  std::string file;
  std::string name;
  std::vector<ParameterSpec> parameters;
  // parameters that closed forms keep as symbols unless told otherwise (`symbolic:`)
  bool symbolic_all = false;
  std::vector<std::string> symbolic;
  Expr3 gravity = {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(GiNaC::numeric(-981, 100))};
  SourceLocation gravity_where;
  std::vector<std::string> coordinates;  // order of q; empty means tree order
  SourceLocation coordinates_where;
  std::map<std::string, GiNaC::symbol> coordinate_symbols;  // for `inputs` expressions
  std::vector<InputSpec> inputs;
  std::vector<LinkSpec> links;  // in file order
  std::vector<ContactSpec> contacts;
  std::vector<RelabelSpec> relabel;
  // published URDFs carry placeholder tensors (rank one, point masses): accept
  // those with a warning instead of an error (--strict turns this off)
  bool degenerate_inertia_is_warning = false;
  // where numbers were computed in floating point (a URDF rotation that is no
  // right angle): closed forms drop the round-off this leaves
  std::vector<SourceLocation> inexact;
  // its numbers are decimals (a URDF's): closed forms print them as decimals
  bool decimal_numbers = false;
};


}  // namespace eom
