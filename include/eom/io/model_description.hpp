// A model as numbers, before it is a tree: what a URDF says, or what a model
// file says once its parameters have values. Needs no computer algebra, so
// the numeric library (eom::dynamics) reads URDF and builds models with it.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "eom/core/error.hpp"
#include "eom/model/add_contact.hpp"
#include "eom/model/joint.hpp"
#include "eom/model/model.hpp"
#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// Parameter values that replace a model file's (`--set m_leg=6`), by name.
using ParameterValues = std::map<std::string, double>;

/// One link and the joint that attaches it to its parent, in numbers.
struct LinkDescription {
  std::string name;
  SourceLocation where;
  std::string parent;  // "world" for the root
  SourceLocation parent_where;

  JointType joint_type = JointType::kFixed;
  std::string joint_name;  // URDF joint name; for model files the coordinate or link name
  SourceLocation joint_where;
  std::string coordinate;                  // name of the joint's q; "" if fixed
  Vec3<double> axis = Vec3<double>::UnitZ();  // in the joint frame (normalised by build_model)
  Transform<double> placement;             // joint frame in the parent's frame
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity(), effort_limit = std::numeric_limits<double>::infinity();

  bool has_mass = false;  // a link without mass is a massless frame
  double mass = 0;
  SourceLocation mass_where;
  Vec3<double> com = Vec3<double>::Zero();       // in the link frame
  Mat3<double> inertia = Mat3<double>::Zero();   // about the CoM, in the link frame
  bool izz_only = false;  // only izz given (planar models): build_model sets ixx = iyy = izz
  SourceLocation inertia_where;

  // What a URDF writes, for exact closed forms (spec_of snaps right angles):
  // the joint origin's rpy words, and the inertial origin's with the tensor
  // as given in that frame. Empty words: none written (0 0 0).
  std::vector<std::string> rpy_words;
  SourceLocation rpy_where;
  std::vector<std::string> inertial_rpy_words;
  SourceLocation inertial_rpy_where;
  Mat3<double> inertia_as_written = Mat3<double>::Zero();
};

/// One input: the coefficients of the coordinates in an affine expression
/// (q1 - q3 + pi has q1: 1, q3: -1).
struct InputDescription {
  std::string name;
  std::vector<std::pair<std::string, double>> coefficients;
  SourceLocation where;
};

/// A contact point (model files' `contacts:`, --contact): a point of a link.
struct ContactDescription {
  std::string name;
  SourceLocation where;
  std::string link;  // a link, or a frame of one
  Vec3<double> point = Vec3<double>::Zero();  // in the link frame
  ContactType type = ContactType::kPoint;
};

/// One line of `relabel:`: a coordinate's new value, affine in the old ones.
struct RelabelDescription {
  RelabelEntry entry;
  SourceLocation where;
};

/// A whole model, in numbers.
struct ModelDescription {
  std::string file;
  std::string name;
  Vec3<double> gravity = Vec3<double>(0, 0, -9.81);
  SourceLocation gravity_where;
  std::vector<std::string> coordinates;  // order of q; empty means tree order
  SourceLocation coordinates_where;
  std::vector<InputDescription> inputs;
  std::vector<LinkDescription> links;  // in file order
  std::vector<ContactDescription> contacts;
  std::vector<RelabelDescription> relabel;  // empty: no relabel map
  // published URDFs carry placeholder tensors (rank one, point masses): accept
  // those with a warning instead of an error (strict reading turns this off)
  bool degenerate_inertia_is_warning = false;
};

/// Builds the model: sorts the links parents first, numbers the coordinates,
/// forms B, and checks the physics. Throws InputError at the offending line:
/// unknown or repeated names, a missing parent, a cycle, a non-positive mass,
/// an inertia that is not physical, a zero axis, values that overflow.
/// Degenerate inertias of a description with degenerate_inertia_is_warning
/// become one warning line each in `warnings` ("file:line: warning: ...").
Model build_model(const ModelDescription& description, std::vector<std::string>* warnings = nullptr);

/// Turns the joint that welds the root link to the world into a free-flyer
/// joint whose coordinates are `prefix`_x, _y, _z, _qx, _qy, _qz, _qw
/// (velocities _vx ... _wz). Throws InputError when the model has several
/// roots or its root moves already.
void add_floating_base(ModelDescription& description, const std::string& prefix = "base");

}  // namespace eom
