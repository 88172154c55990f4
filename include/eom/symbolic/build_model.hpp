// From what a file says (ModelSpec) to a Model with numbers.
#pragma once

#include <string>
#include <vector>

#include "eom/io/load.hpp"
#include "eom/io/model_description.hpp"
#include "eom/symbolic/model_spec.hpp"
#include "eom/model/model.hpp"

namespace eom {

/// Builds the numeric model: evaluates every expression with the file's
/// parameter values (replaced by `overrides` where given), sorts the links
/// parents first, numbers the coordinates, forms B, and checks the physics.
/// Throws InputError at the offending line: unknown or repeated names, a
/// missing parent, a cycle, a non-positive mass, an inertia that is not
/// symmetric positive definite or breaks the triangle inequality, a zero axis,
/// an input that is not affine in q, an unknown parameter in `overrides`.
/// Degenerate inertias of a spec with degenerate_inertia_is_warning become one
/// warning line each in `warnings` ("file:line: warning: ...").
Model build_model(const ModelSpec& spec, const ParameterValues& overrides = {},
                  std::vector<std::string>* warnings = nullptr);

/// Turns the joint that welds the model's root link to the world into a
/// free-flyer joint whose coordinates are `prefix`_x, _y, _z, _qx, _qy, _qz,
/// _qw (velocities _vx ... _wz). Throws InputError when the model has several
/// roots or its root moves already (a prismatic or revolute joint to world).
void add_floating_base(ModelSpec& spec, const std::string& prefix = "base");

/// A planar floating base: what a robot that moves in one plane of its root
/// link's frame needs to walk (RABBIT's torso: x, z and the pitch about y).
struct PlanarBase {
  /// The robot's plane of motion in its root link's frame: "xz" (up along z,
  /// pitching about y: a URDF robot's usual pose) or "xy" (up along y, turning
  /// about z: eom's planar model files).
  std::string plane = "xz";
  /// The three coordinates: along the robot's forward axis, along its up axis,
  /// and the rotation about the plane's normal, in the robot's sense.
  std::string forward = "base_x", up = "base_z", pitch = "base_pitch";
};

/// Replaces the weld of the root link to the world by two prismatic joints
/// (forward, up) and a revolute one (pitch), through two massless links named
/// after the sliders' coordinates. eom's planar models move in the world's
/// x-y plane with y up (docs/conventions.md), so an "xz" robot is turned
/// there by a fixed rotation (its x stays x, its z becomes the world's y, its
/// y the world's -z): its joints' angles keep their sense, and gravity turns
/// with it ((0, 0, -g) becomes (0, -g, 0)). Throws InputError when the model
/// has several roots, its root moves or is placed away from the world's
/// origin, or a name clashes.
void add_planar_base(ModelSpec& spec, const PlanarBase& base, const SourceLocation& where);

/// The value of each of the file's parameters (spec.parameters order), with
/// `overrides` applied.
std::vector<double> parameter_values(const ModelSpec& spec, const ParameterValues& overrides = {});

/// The file's expressions evaluated with its parameter values (replaced by
/// `overrides` where given): the numbers build_model(ModelDescription) needs.
/// Throws InputError at the line of an expression that has no finite value.
ModelDescription describe_model(const ModelSpec& spec, const ParameterValues& overrides = {});

/// How a URDF's numbers become exact ones (docs/conventions.md, "Exact
/// numbers from URDF").
struct ExactOptions {
  /// An rpy angle that is k pi/4 to the precision it is written with becomes
  /// k pi/4 exactly (see snap_angle); off, rotations are the floating-point ones.
  bool snap_angles = false;
  /// One "file:line: note: ..." per angle snapped.
  std::vector<std::string>* notes = nullptr;
};

/// A description in numbers as a spec of exact constants (URDF robots, for
/// the closed forms): every number the exact decimal it was written as
/// (exact_decimal), rotations from rpy exact where `exact` snaps them, and
/// the lines of those computed in floating point in spec.inexact.
ModelSpec spec_of(const ModelDescription& description, const ExactOptions& exact = {});

/// read_urdf as a spec (for the closed forms).
ModelSpec read_model_urdf(const std::string& path, std::vector<std::string>* warnings = nullptr,
                          const ExactOptions& exact = {});
ModelSpec read_model_urdf_string(const std::string& text, const std::string& file,
                                 std::vector<std::string>* warnings = nullptr, const ExactOptions& exact = {});

}  // namespace eom
