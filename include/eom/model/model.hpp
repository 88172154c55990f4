// The robot: a kinematic tree of rigid links. Immutable once built; every
// algorithm writes into a separate Data (see data.hpp).
#pragma once

#include <string>
#include <vector>

#include "eom/model/contact.hpp"
#include "eom/model/joint.hpp"
#include "eom/spatial/rotation.hpp"
#include "eom/spatial/types.hpp"

namespace eom {

/// A kinematic tree. Links are stored parents first (link_parent[i] < i), so a
/// forward loop visits every parent before its children. Each link hangs from
/// its parent by one joint; the joint frame coincides with the link frame.
///
/// Coordinates q are numbered in the order the user chose (model files'
/// `coordinates:`), which need not follow the tree: joint_q_index maps.
/// Where a joint is: its link, and its coordinates and velocities
/// (q.segment(q_index, nq), v.segment(v_index, nv)); nq = nv = 0 when fixed.
struct JointRef {
  int link = -1;
  int q_index = -1;
  int nq = 0;
  int v_index = -1;
  int nv = 0;
};

template <typename Scalar>
struct ModelTpl {
  std::string name;

  int nq = 0;     // number of generalized coordinates
  int nv = 0;     // number of generalized velocities (nq - nv = number of free joints)
  int nu = 0;     // number of inputs (columns of B)
  int nlink = 0;  // number of links, world excluded

  // topology (never symbolic: algorithms branch on these, never on a Scalar)
  std::vector<std::string> link_name;  // unique names                      (nlink)
  std::vector<int> link_parent;        // parent link, -1 for the world      (nlink)
  std::vector<JointType> joint_type;   // joint between link and its parent  (nlink)
  std::vector<std::string> joint_name; // its name (URDF joint names; model files: the coordinate or link name) (nlink)
  std::vector<int> joint_q_index;      // index of the joint's first q, -1 if fixed (nlink)
  std::vector<int> joint_v_index;      // index of the joint's first velocity, -1 if fixed (nlink)
  std::vector<int> body_link;          // links with mass, in file order     (nbody)

  // joints
  std::vector<Transform<Scalar>> joint_placement;  // X_PJ: joint frame in parent at q=0 (nlink)
  std::vector<Vec3<Scalar>> joint_axis;            // unit axis, in the joint frame      (nlink)

  // inertial parameters, in the link frame
  std::vector<Scalar> link_mass;          // kg, 0 for a massless link          (nlink)
  std::vector<Vec3<Scalar>> link_com;     // centre of mass, m                  (nlink)
  std::vector<Mat3<Scalar>> link_inertia; // rotational inertia about the CoM, kg m^2 (nlink)

  Vec3<Scalar> gravity = Vec3<Scalar>(Scalar(0), Scalar(0), Scalar(-9.81));  // m/s^2, world

  // named frames fixed to links: after lump_fixed_links, one per original
  // link, so kinematics queries still find links that were merged away
  std::vector<std::string> frame_name;              // (nframe)
  std::vector<int> frame_link;                      // link carrying it, -1 for the world (nframe)
  std::vector<Transform<Scalar>> frame_placement;   // X_LF: frame in that link      (nframe)

  // contact points (model files' `contacts:`, URDF `--contact`): points fixed
  // on links that a constraint can hold. Stacked contact quantities (Data's
  // contact_J, contact_force, ...) give contact c the rows contact_row[c] ..
  // contact_row[c] + contact_dim(contact_type[c]) - 1: world x, y (, z).
  int ncontact = 0;      // number of contacts
  int ncontact_row = 0;  // their rows, stacked
  std::vector<std::string> contact_name;  // unique names                   (ncontact)
  std::vector<int> contact_link;          // link carrying the point        (ncontact)
  std::vector<Vec3<Scalar>> contact_point; // the point in the link frame, m (ncontact)
  std::vector<ContactType> contact_type;  //                                (ncontact)
  std::vector<int> contact_row;           // first row of each contact      (ncontact)

  // how the coordinates change when the stance leg does (model files'
  // `relabel:`); empty when the model has none
  RelabelMap relabel;

  // mass welded to the world by fixed joints (a fixed base's pedestal), which
  // lump_fixed_links merged into the world: it never moves, so no algorithm
  // sees it, but the robot weighs it (total_mass counts it), kg
  double world_welded_mass = 0;

  // joint limits (from URDF or model files' `limits:`), +-infinity where there are none; not part of the dynamics
  VecX<double> position_lower, position_upper;  // rad or m                  (nq)
  VecX<double> velocity_limit, effort_limit;    // rad/s or m/s; N m or N    (nv)

  std::vector<std::string> coordinate_name;  // names of q, in order       (nq)
  std::vector<std::string> velocity_name;    // names of v, in order       (nv)
  std::vector<std::string> input_name;       // names of u, in order       (nu)
  MatX<Scalar> input_matrix;                 // B = (d q_act / d q)^T      (nv x nu)

  /// The joint called `name`. Throws ArgumentError, naming the nearest joint,
  /// when there is none.
  /// The same model in another scalar (Pinocchio's habit): every number
  /// through `convert` (Scalar -> NewScalar), everything else as it is. The
  /// one way from a numeric model to the traced (codegen) or recorded
  /// (recursive closed forms) one.
  template <typename NewScalar, typename Convert>
  ModelTpl<NewScalar> cast(Convert convert) const {
    ModelTpl<NewScalar> t;
    t.name = name;
    t.nq = nq, t.nv = nv, t.nu = nu, t.nlink = nlink;
    t.link_name = link_name;
    t.link_parent = link_parent;
    t.joint_type = joint_type;
    t.joint_name = joint_name;
    t.joint_q_index = joint_q_index;
    t.joint_v_index = joint_v_index;
    t.body_link = body_link;
    const auto matrix = [&](const auto& m) { return m.unaryExpr([&](const Scalar& x) { return NewScalar(convert(x)); }).eval(); };
    for (const Transform<Scalar>& x : joint_placement) t.joint_placement.push_back({matrix(x.R), matrix(x.p)});
    for (const Vec3<Scalar>& a : joint_axis) t.joint_axis.push_back(matrix(a));
    for (const Scalar& m : link_mass) t.link_mass.push_back(NewScalar(convert(m)));
    for (const Vec3<Scalar>& c : link_com) t.link_com.push_back(matrix(c));
    for (const Mat3<Scalar>& I : link_inertia) t.link_inertia.push_back(matrix(I));
    t.gravity = matrix(gravity);
    t.frame_name = frame_name;
    t.frame_link = frame_link;
    for (const Transform<Scalar>& x : frame_placement) t.frame_placement.push_back({matrix(x.R), matrix(x.p)});
    t.ncontact = ncontact, t.ncontact_row = ncontact_row;
    t.contact_name = contact_name;
    t.contact_link = contact_link;
    for (const Vec3<Scalar>& c : contact_point) t.contact_point.push_back(matrix(c));
    t.contact_type = contact_type;
    t.contact_row = contact_row;
    t.relabel = relabel;
    t.world_welded_mass = world_welded_mass;
    t.position_lower = position_lower, t.position_upper = position_upper;
    t.velocity_limit = velocity_limit, t.effort_limit = effort_limit;
    t.coordinate_name = coordinate_name;
    t.velocity_name = velocity_name;
    t.input_name = input_name;
    t.input_matrix = matrix(input_matrix);
    return t;
  }
  template <typename NewScalar>
  ModelTpl<NewScalar> cast() const {
    return cast<NewScalar>([](const Scalar& x) { return NewScalar(x); });
  }

  JointRef joint(const std::string& name) const;

  /// Index of the link called `name`, or -1.
  int link_index(const std::string& name) const;
  /// Index of the frame called `name`, or -1.
  int frame_index(const std::string& name) const;
  /// Index of the contact called `name`, or -1.
  int contact_index(const std::string& name) const;
  /// The contact whose rows include stacked row `row` (0 <= row < ncontact_row).
  int contact_of_row(int row) const {
    int c = 0;
    while (c + 1 < ncontact && contact_row[static_cast<std::size_t>(c + 1)] <= row) ++c;
    return c;
  }
  /// The contacts called `names`. Throws ArgumentError, naming the nearest
  /// contact, for a name that is none.
  ContactSet contacts(const std::vector<std::string>& names) const;
  /// Index of the coordinate called `name`, or -1.
  int coordinate_index(const std::string& name) const;
  /// Index of the velocity called `name`, or -1.
  int velocity_index(const std::string& name) const;
  /// The number of free-flyer joints (each adds one coordinate more than velocities).
  int free_joint_count() const;
  /// Total mass, kg: every link's, and what lumping welded to the world.
  Scalar total_mass() const;
};

using Model = ModelTpl<double>;

extern template struct ModelTpl<double>;

}  // namespace eom
