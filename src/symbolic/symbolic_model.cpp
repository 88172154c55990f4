// The model route's first step: the numeric model's structure, exact
// numbers and kept symbols as TrigPolys (SymbolicModel).
#include "eom/symbolic/derive.hpp"

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/coriolis.hpp"
#include "eom/algorithm/energy.hpp"
#include "eom/algorithm/gravity.hpp"
#include "eom/algorithm/jacobian.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/algorithm/mass_matrix.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/symbolic/build_model.hpp"
#include "eom/model/data.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <functional>
#include <map>
#include <random>

#include <fmt/format.h>

#include "derive_support.hpp"

namespace eom {

using namespace detail;

Equations equations_of(const SymbolicModel& sm) {
  Equations eq;
  eq.name = sm.model.name;
  eq.q = sm.q;
  eq.qd = sm.qd;
  eq.parameters = sm.parameters;
  for (int i : sm.model.body_link) eq.bodies.push_back(sm.model.link_name[static_cast<std::size_t>(i)]);
  eq.inputs = sm.model.input_name;
  eq.decimal_numbers = sm.decimal_numbers;
  return eq;
}

SymbolicModel build_symbolic_model(const ModelSpec& spec, const KeepSymbolic& keep,
                                   const ParameterValues& overrides) {
  const Model numeric = build_model(spec, overrides);  // every check, with lines
  for (const LinkSpec& link : spec.links) {
    if (link.joint_type == JointType::kFree) {
      // quaternion coordinates (nq != nv) have no trigonometric closed form here
      throw InputError(link.joint_where, "link '" + link.name +
                                             "' has a free (floating-base) joint: closed-form equations "
                                             "need one coordinate per velocity; evaluate it numerically "
                                             "(eom eval), or model the base with prismatic and revolute joints");
    }
  }

  // parameters: kept ones stay symbols, the others become exact numbers
  SymbolicModel out;
  out.numeric = numeric;
  out.inexact = !spec.inexact.empty();
  if (out.inexact) out.inexact_at = spec.inexact.front();
  out.decimal_numbers = spec.decimal_numbers;
  std::vector<std::string> names;
  for (const ParameterSpec& p : spec.parameters) names.push_back(p.name);
  // a file without parameters (a URDF): its links' inertial parameters can
  // stay symbols, m, m c and the inertia about the link origin (the
  // regressor's pi): m_LINK, mx_LINK, ..., Izz_LINK
  const bool inertial_symbols = spec.parameters.empty() && (keep.all || !keep.names.empty());
  std::map<std::string, GiNaC::symbol> inertial;
  if (inertial_symbols) {
    for (const LinkSpec& l : spec.links) {
      if (!l.has_mass) continue;
      for (const char* k : kInertial) names.push_back(std::string(k) + "_" + l.name);
    }
  }
  for (const std::string& k : keep.names) {
    if (std::find(names.begin(), names.end(), k) == names.end()) {
      throw InputError({"--keep-symbolic", 0}, "unknown parameter '" + k + "'" + did_you_mean(k, names) +
                                                   " in " + spec.file);
    }
  }
  const std::vector<double> numbers = parameter_values(spec, overrides);
  GiNaC::lst values;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const ParameterSpec& p = spec.parameters[i];
    const auto o = overrides.find(p.name);
    const GiNaC::ex value = o != overrides.end() ? GiNaC::ex(TrigPoly::exact(o->second)) : p.value.subs(values);
    if (keep.all || keep.names.count(p.name) != 0) {
      out.parameters.push_back({p.name, p.symbol, numbers[i]});
    } else {
      values.append(p.symbol == value);
    }
  }

  // coordinates: revolute ones are the angles
  std::vector<GiNaC::symbol> angle_symbols;
  for (const std::string& c : numeric.coordinate_name) {
    out.q.push_back(spec.coordinate_symbols.at(c));
    out.qd.push_back(GiNaC::symbol(c + "dot"));
  }
  for (int i = 0; i < numeric.nlink; ++i) {
    if (numeric.joint_type[i] == JointType::kRevolute) {
      angle_symbols.push_back(out.q[static_cast<std::size_t>(numeric.joint_q_index[i])]);
    }
  }
  out.angles = std::make_shared<AngleSet>(angle_symbols);
  const AngleScope scope(*out.angles);

  // the same tree, with exact entries
  SymModel& m = out.model;
  m.name = numeric.name;
  m.nq = numeric.nq;
  m.nv = numeric.nv;
  m.nu = numeric.nu;
  m.nlink = numeric.nlink;
  m.link_name = numeric.link_name;
  m.link_parent = numeric.link_parent;
  m.joint_type = numeric.joint_type;
  m.joint_name = numeric.joint_name;
  m.joint_q_index = numeric.joint_q_index;
  m.joint_v_index = numeric.joint_v_index;
  m.velocity_name = numeric.velocity_name;
  m.body_link = numeric.body_link;
  m.coordinate_name = numeric.coordinate_name;
  m.input_name = numeric.input_name;
  m.gravity = vec3(spec.gravity, values);
  for (const std::string& name : numeric.link_name) {
    const LinkSpec& link = *std::find_if(spec.links.begin(), spec.links.end(),
                                         [&](const LinkSpec& l) { return l.name == name; });
    const Vec3<Sym> xyz = vec3(link.origin_xyz, values), rpy = vec3(link.origin_rpy, values);
    Mat3<Sym> R = rpy_rotation<Sym>(rpy[0], rpy[1], rpy[2]);
    if (link.origin_rotation) {
      for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = Sym((*link.origin_rotation)[k].subs(values));
    }
    m.joint_placement.push_back({R, xyz});
    // exact unit axis: a / |a|
    const GiNaC::ex ax = link.axis[0].subs(values), ay = link.axis[1].subs(values), az = link.axis[2].subs(values);
    GiNaC::ex norm = GiNaC::sqrt(ax * ax + ay * ay + az * az);
    // a unit axis in floating point (a description's) is unit: no sqrt of a
    // 34-digit integer in every formula
    if (const GiNaC::ex n2 = GiNaC::evalf(ax * ax + ay * ay + az * az);
        GiNaC::is_a<GiNaC::numeric>(n2) && std::abs(GiNaC::ex_to<GiNaC::numeric>(n2).to_double() - 1) < 1e-14) {
      norm = 1;
    }
    m.joint_axis.push_back(link.joint_type == JointType::kFixed
                               ? Vec3<Sym>(Sym(ax), Sym(ay), Sym(az))
                               : Vec3<Sym>(Sym(ax / norm), Sym(ay / norm), Sym(az / norm)));
    const int li = static_cast<int>(m.link_mass.size());
    if (link.has_mass && inertial_symbols && numeric.link_mass[static_cast<std::size_t>(li)] > 0) {
      // pi's ten as symbols where kept, numbers elsewhere; the spec's mass,
      // centre and inertia about it then follow from them exactly
      const double mass = numeric.link_mass[static_cast<std::size_t>(li)];
      const Vec3<double> c = numeric.link_com[static_cast<std::size_t>(li)];
      const Mat3<double> Io = numeric.link_inertia[static_cast<std::size_t>(li)] +
                              mass * (c.squaredNorm() * Mat3<double>::Identity() - c * c.transpose());
      const double value[10] = {mass, mass * c[0], mass * c[1], mass * c[2], Io(0, 0), Io(0, 1), Io(0, 2), Io(1, 1), Io(1, 2), Io(2, 2)};
      GiNaC::ex p[10];
      for (int k = 0; k < 10; ++k) {
        const std::string n = std::string(kInertial[k]) + "_" + name;
        if (keep.all || keep.names.count(n) != 0) {
          const GiNaC::symbol s(n);
          out.parameters.push_back({n, s, value[k]});
          p[k] = s;
        } else {
          p[k] = TrigPoly::exact(value[k]);
        }
      }
      const GiNaC::ex mm = p[0], h[3] = {p[1], p[2], p[3]};
      GiNaC::ex Iom[3][3] = {{p[4], p[5], p[6]}, {p[5], p[7], p[8]}, {p[6], p[8], p[9]}};
      const GiNaC::ex hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
      m.link_mass.push_back(Sym(mm));
      m.link_com.push_back(Vec3<Sym>(Sym(h[0] / mm), Sym(h[1] / mm), Sym(h[2] / mm)));
      Mat3<Sym> I;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) I(a, b) = Sym((Iom[a][b] - ((a == b ? hh : GiNaC::ex(0)) - h[a] * h[b]) / mm).expand());
      m.link_inertia.push_back(I);
    } else if (link.has_mass) {
      m.link_mass.push_back(Sym(link.mass.subs(values)));
      m.link_com.push_back(vec3(link.com, values));
      std::array<Sym, 6> v;
      for (int k = 0; k < 6; ++k) v[k] = Sym(link.inertia[k].subs(values));
      Mat3<Sym> I;
      I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      m.link_inertia.push_back(I);
    } else {
      m.link_mass.push_back(Sym(0));
      m.link_com.push_back(Vec3<Sym>::Zero());
      m.link_inertia.push_back(Mat3<Sym>::Zero());
    }
  }
  // contacts: the numeric model's, with the file's exact points
  for (int c = 0; c < numeric.ncontact; ++c) {
    const auto spec_contact = std::find_if(spec.contacts.begin(), spec.contacts.end(),
                                           [&](const ContactSpec& s) { return s.name == numeric.contact_name[c]; });
    m.contact_name.push_back(numeric.contact_name[c]);
    m.contact_link.push_back(numeric.contact_link[c]);
    m.contact_type.push_back(numeric.contact_type[c]);
    m.contact_row.push_back(numeric.contact_row[c]);
    m.contact_point.push_back(spec_contact != spec.contacts.end() ? vec3(spec_contact->point, values) : Vec3<Sym>::Zero());
  }
  m.ncontact = numeric.ncontact;
  m.ncontact_row = numeric.ncontact_row;
  m.input_matrix = MatX<Sym>::Zero(m.nv, m.nu);
  for (int j = 0; j < m.nu; ++j) {
    for (int k = 0; k < m.nq; ++k) {
      m.input_matrix(k, j) = Sym(spec.inputs[static_cast<std::size_t>(j)].value.diff(out.q[static_cast<std::size_t>(k)]).subs(values));
    }
  }
  return out;
}


}  // namespace eom
