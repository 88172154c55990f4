// The compiled-system file: writing is a walk over plain data; reading checks
// every size, index and program against the model, so that a damaged or
// hostile file is an InputError and never an out-of-bounds read later.
#include "eom/simulation/compiled_system.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "eom/core/error.hpp"
#include "eom/io/text_file.hpp"
#include "eom/model/inertia_check.hpp"

namespace eom {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "eom compiled system";

// ---- writing ----

json num(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

template <typename Derived>
json vec(const Eigen::MatrixBase<Derived>& v) {
  json out = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(num(v(k)));
  return out;
}

// a matrix of any shape (an empty one keeps its rows or columns): row-major data
json mat(const Eigen::MatrixXd& m) {
  json data = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) data.push_back(num(m(r, c)));
  }
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", data}};
}

json program(const ExpressionProgram& p) {
  json code = json::array();
  for (const ExpressionProgram::Instruction& in : p.code()) {
    code.push_back({ExpressionProgram::op_name(in.op), in.a, in.b, num(in.value)});
  }
  return {{"inputs", p.num_inputs()}, {"code", code}, {"outputs", p.outputs()}};
}

json transforms(const std::vector<Transform<double>>& xs) {
  json out = json::array();
  for (const Transform<double>& x : xs) out.push_back({{"R", vec(x.R.reshaped<Eigen::RowMajor>())}, {"p", vec(x.p)}});
  return out;
}

template <typename T, typename F>
json each(const std::vector<T>& xs, F f) {
  json out = json::array();
  for (const T& x : xs) out.push_back(f(x));
  return out;
}

json model_json(const Model& m) {
  json j;
  j["name"] = m.name;
  j["nq"] = m.nq;
  j["nv"] = m.nv;
  j["nu"] = m.nu;
  j["nlink"] = m.nlink;
  j["link_name"] = m.link_name;
  j["link_parent"] = m.link_parent;
  j["joint_type"] = each(m.joint_type, [](JointType t) { return std::string(joint_type_name(t)); });
  j["joint_name"] = m.joint_name;
  j["joint_q_index"] = m.joint_q_index;
  j["joint_v_index"] = m.joint_v_index;
  j["body_link"] = m.body_link;
  j["joint_placement"] = transforms(m.joint_placement);
  j["joint_axis"] = each(m.joint_axis, [](const Vec3<double>& a) { return vec(a); });
  j["link_mass"] = each(m.link_mass, [](double x) { return num(x); });
  j["link_com"] = each(m.link_com, [](const Vec3<double>& a) { return vec(a); });
  j["link_inertia"] = each(m.link_inertia, [](const Mat3<double>& I) { return vec(I.reshaped<Eigen::RowMajor>()); });
  j["gravity"] = vec(m.gravity);
  j["frame_name"] = m.frame_name;
  j["frame_link"] = m.frame_link;
  j["frame_placement"] = transforms(m.frame_placement);
  j["contact_name"] = m.contact_name;
  j["contact_link"] = m.contact_link;
  j["contact_point"] = each(m.contact_point, [](const Vec3<double>& a) { return vec(a); });
  j["contact_type"] = each(m.contact_type, [](ContactType t) { return std::string(contact_type_name(t)); });
  j["relabel"] = m.relabel.empty() ? json() : json{{"A", mat(m.relabel.A)}, {"b", vec(m.relabel.b)}, {"A_v", mat(m.relabel.A_v)}};
  j["world_welded_mass"] = num(m.world_welded_mass);
  j["position_lower"] = vec(m.position_lower);
  j["position_upper"] = vec(m.position_upper);
  j["velocity_limit"] = vec(m.velocity_limit);
  j["effort_limit"] = vec(m.effort_limit);
  j["coordinate_name"] = m.coordinate_name;
  j["velocity_name"] = m.velocity_name;
  j["input_name"] = m.input_name;
  j["input_matrix"] = mat(m.input_matrix);
  return j;
}

json controller_json(const Controller& c) {
  return {{"kind", controller_kind_name(c.kind)},
          {"kp", vec(c.kp)},
          {"kd", vec(c.kd)},
          {"reference", vec(c.reference)},
          {"torque", program(c.torque)},
          {"virtual_constraints", program(c.virtual_constraints)},
          {"hzd_kp", num(c.hzd_kp)},
          {"hzd_kd", num(c.hzd_kd)},
          {"epsilon", num(c.epsilon)},
          {"bezier_alpha", mat(c.bezier_alpha)},
          {"theta_plus", num(c.theta_plus)},
          {"theta_minus", num(c.theta_minus)},
          {"torque_limit", vec(c.torque_limit)}};
}

const char* policy_name(CheckPolicy p) {
  return p == CheckPolicy::kError ? "error" : p == CheckPolicy::kWarn ? "warn" : "off";
}

json checks_json(const PhysicalChecks& c) {
  json policies;
  for (const std::string& name : PhysicalChecks::names()) policies[name] = policy_name(*c.policy(name));
  return {{"policies", policies},
          {"penetration_tolerance", num(c.penetration_tolerance)},
          {"fall_link", c.fall_link},
          {"fall_height", num(c.fall_height)},
          {"start_tolerance", num(c.start_tolerance)}};
}

json system_json(const HybridSystem& s) {
  json domains = json::array();
  for (const Domain& d : s.domains) {
    domains.push_back({{"name", d.name}, {"contacts", d.contacts.bits()}, {"controller", controller_json(d.controller)}});
  }
  json transitions = json::array();
  for (const Transition& t : s.transitions) {
    transitions.push_back({{"from", t.from},
                           {"to", t.to},
                           {"guard_contact", t.guard_contact},
                           {"guard", program(t.guard)},
                           {"guard_direction", t.guard_direction},
                           {"ignore_before", num(t.ignore_before)},
                           {"min_step", num(t.min_step)},
                           {"arriving", t.arriving.bits()},
                           {"releasing", t.releasing.bits()},
                           {"relabel", t.relabel},
                           {"restitution", num(t.restitution)}});
  }
  return {{"model", model_json(s.model)},
          {"ground", {{"point", vec(s.ground.point)}, {"normal", vec(s.ground.normal)}, {"friction", num(s.ground.friction)}}},
          {"domains", domains},
          {"transitions", transitions},
          {"stabilisation", {num(s.stabilisation.baumgarte_kp), num(s.stabilisation.baumgarte_kd)}},
          {"checks", checks_json(s.checks)},
          {"contact_friction", each(s.contact_friction, [](double x) { return num(x); })}};
}

json options_json(const SimulationOptions& o) {
  return {{"t_final", num(o.t_final)},
          {"max_events", o.max_events},
          {"sample_dt", num(o.sample_dt)},
          {"rtol", num(o.integrator.rtol)},
          {"atol", num(o.integrator.atol)},
          {"max_step", num(o.integrator.max_step)},
          {"max_steps", o.integrator.max_steps},
          {"method", o.integrator.method == IntegratorOptions::Method::kBdf ? "bdf" : "adams"},
          {"step_budget", o.step_budget},
          {"event_budget", o.event_budget},
          {"sample_budget", o.sample_budget}};
}

// ---- reading: every access names its field ----

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError({file_, 0}, "compiled system: " + (path.empty() ? "" : path + ": ") + what);
  }

  const json& field(const json& j, const std::string& path, const char* key) const {
    if (!j.is_object()) fail(path, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(path, std::string("lacks '") + key + "'");
    return *it;
  }

  double number(const json& j, const std::string& path) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      const std::string& s = j.get_ref<const std::string&>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    fail(path, "expected a number");
  }

  double finite(const json& j, const std::string& path) const {
    const double x = number(j, path);
    if (!std::isfinite(x)) fail(path, "expected a finite number");
    return x;
  }

  long integer(const json& j, const std::string& path, long lo, long hi) const {
    if (!j.is_number_integer()) fail(path, "expected an integer");
    const long x = j.get<long>();
    if (x < lo || x > hi) fail(path, fmt::format("{} is outside [{}, {}]", x, lo, hi));
    return x;
  }

  int index(const json& j, const std::string& path, int lo, int hi) const {
    return static_cast<int>(integer(j, path, lo, hi));
  }

  std::string text(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
  }

  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false");
    return j.get<bool>();
  }

  const json& array(const json& j, const std::string& path, long size = -1) const {
    if (!j.is_array()) fail(path, "expected an array");
    if (size >= 0 && static_cast<long>(j.size()) != size) {
      fail(path, fmt::format("has {} entries, expected {}", j.size(), size));
    }
    return j;
  }

  Eigen::VectorXd vector(const json& j, const std::string& path, long size = -1, bool require_finite = true) const {
    array(j, path, size);
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (std::size_t k = 0; k < j.size(); ++k) {
      const std::string at = path + "[" + std::to_string(k) + "]";
      v[static_cast<Eigen::Index>(k)] = require_finite ? finite(j[k], at) : number(j[k], at);
    }
    return v;
  }

  Vec3<double> vec3(const json& j, const std::string& path) const { return vector(j, path, 3); }

  Mat3<double> mat3(const json& j, const std::string& path) const {
    const Eigen::VectorXd v = vector(j, path, 9);
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
  }

  Eigen::MatrixXd matrix(const json& j, const std::string& path, long rows, long cols) const {
    const long r = integer(field(j, path, "rows"), path + ".rows", 0, 1 << 20);
    const long c = integer(field(j, path, "cols"), path + ".cols", 0, 1 << 20);
    if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols)) {
      fail(path, fmt::format("is {} x {}, expected {} x {}", r, c, rows, cols));
    }
    const Eigen::VectorXd v = vector(field(j, path, "data"), path + ".data", r * c);
    Eigen::MatrixXd m(r, c);
    for (long i = 0; i < r; ++i) {
      for (long k = 0; k < c; ++k) m(i, k) = v[i * c + k];
    }
    return m;
  }

  template <typename T, typename F>
  std::vector<T> list(const json& j, const std::string& path, long size, F f) const {
    array(j, path, size);
    std::vector<T> out;
    out.reserve(j.size());
    for (std::size_t k = 0; k < j.size(); ++k) out.push_back(f(j[k], path + "[" + std::to_string(k) + "]"));
    return out;
  }

  std::vector<std::string> names(const json& j, const std::string& path, long size) const {
    return list<std::string>(j, path, size, [this](const json& x, const std::string& at) { return text(x, at); });
  }

  std::vector<Transform<double>> placements(const json& j, const std::string& path, long size) const {
    return list<Transform<double>>(j, path, size, [this](const json& x, const std::string& at) {
      Transform<double> t;
      t.R = mat3(field(x, at, "R"), at + ".R");
      t.p = vec3(field(x, at, "p"), at + ".p");
      return t;
    });
  }

  ExpressionProgram program(const json& j, const std::string& path, int inputs, int outputs) const {
    const int n = index(field(j, path, "inputs"), path + ".inputs", 0, 1 << 20);
    const json& code = array(field(j, path, "code"), path + ".code");
    std::vector<ExpressionProgram::Instruction> instructions;
    instructions.reserve(code.size());
    for (std::size_t k = 0; k < code.size(); ++k) {
      const std::string at = path + ".code[" + std::to_string(k) + "]";
      const json& in = array(code[k], at, 4);
      ExpressionProgram::Instruction out{};
      if (!ExpressionProgram::op_from_name(text(in[0], at + "[0]"), out.op)) fail(at, "unknown instruction");
      out.a = index(in[1], at + "[1]", -1, std::numeric_limits<int>::max());
      out.b = index(in[2], at + "[2]", -1, std::numeric_limits<int>::max());
      out.value = number(in[3], at + "[3]");
      instructions.push_back(out);
    }
    const std::vector<int> slots = list<int>(field(j, path, "outputs"), path + ".outputs", -1,
                                             [this](const json& x, const std::string& at) {
                                               return index(x, at, 0, std::numeric_limits<int>::max());
                                             });
    ExpressionProgram p;
    try {
      p = ExpressionProgram::from_parts(n, std::move(instructions), slots);
    } catch (const std::invalid_argument& e) {
      fail(path, e.what());
    }
    if (p.empty()) return p;  // no program
    if (p.num_inputs() != inputs || p.num_outputs() != outputs) {
      fail(path, fmt::format("takes {} inputs to {} outputs, expected {} to {}", p.num_inputs(), p.num_outputs(),
                             inputs, outputs));
    }
    return p;
  }

 private:
  std::string file_;
};

Model read_model(const Reader& r, const json& j) {
  const std::string p = "model";
  Model m;
  m.name = r.text(r.field(j, p, "name"), p + ".name");
  constexpr int kMax = 1 << 16;  // links, coordinates, inputs: far beyond any robot
  m.nlink = r.index(r.field(j, p, "nlink"), p + ".nlink", 0, kMax);
  m.nq = r.index(r.field(j, p, "nq"), p + ".nq", 0, kMax);
  m.nv = r.index(r.field(j, p, "nv"), p + ".nv", 0, kMax);
  m.nu = r.index(r.field(j, p, "nu"), p + ".nu", 0, kMax);
  const long nl = m.nlink;
  m.link_name = r.names(r.field(j, p, "link_name"), p + ".link_name", nl);
  m.link_parent = r.list<int>(r.field(j, p, "link_parent"), p + ".link_parent", nl, [&](const json& x, const std::string& at) {
    return r.index(x, at, -1, m.nlink - 1);
  });
  for (int i = 0; i < m.nlink; ++i) {
    if (m.link_parent[i] >= i) r.fail(p + ".link_parent[" + std::to_string(i) + "]", "a parent comes before its child");
  }
  m.joint_type = r.list<JointType>(r.field(j, p, "joint_type"), p + ".joint_type", nl, [&](const json& x, const std::string& at) {
    const auto t = joint_type_from_name(r.text(x, at));
    if (!t) r.fail(at, "unknown joint type");
    return *t;
  });
  m.joint_name = r.names(r.field(j, p, "joint_name"), p + ".joint_name", nl);
  m.joint_q_index = r.list<int>(r.field(j, p, "joint_q_index"), p + ".joint_q_index", nl,
                                [&](const json& x, const std::string& at) { return r.index(x, at, -1, m.nq - 1); });
  m.joint_v_index = r.list<int>(r.field(j, p, "joint_v_index"), p + ".joint_v_index", nl,
                                [&](const json& x, const std::string& at) { return r.index(x, at, -1, m.nv - 1); });
  // every coordinate and velocity belongs to exactly one joint, in range
  std::vector<int> q_owner(static_cast<std::size_t>(m.nq), -1), v_owner(static_cast<std::size_t>(m.nv), -1);
  for (int i = 0; i < m.nlink; ++i) {
    const int nq = joint_nq(m.joint_type[i]), nv = joint_nv(m.joint_type[i]);
    const int q0 = m.joint_q_index[i], v0 = m.joint_v_index[i];
    const std::string at = p + ".joint_q_index[" + std::to_string(i) + "]";
    if ((nq == 0) != (q0 < 0) || (nv == 0) != (v0 < 0) || q0 + nq > m.nq || v0 + nv > m.nv) {
      r.fail(at, "does not fit the joint's type and the model's nq, nv");
    }
    for (int k = 0; k < nq; ++k) {
      if (q_owner[q0 + k] >= 0) r.fail(at, "two joints share a coordinate");
      q_owner[q0 + k] = i;
    }
    for (int k = 0; k < nv; ++k) {
      if (v_owner[v0 + k] >= 0) r.fail(at, "two joints share a velocity");
      v_owner[v0 + k] = i;
    }
  }
  for (int k = 0; k < m.nq; ++k) {
    if (q_owner[k] < 0) r.fail(p + ".nq", "coordinate " + std::to_string(k) + " belongs to no joint");
  }
  for (int k = 0; k < m.nv; ++k) {
    if (v_owner[k] < 0) r.fail(p + ".nv", "velocity " + std::to_string(k) + " belongs to no joint");
  }
  m.body_link = r.list<int>(r.field(j, p, "body_link"), p + ".body_link", -1,
                            [&](const json& x, const std::string& at) { return r.index(x, at, 0, m.nlink - 1); });
  m.joint_placement = r.placements(r.field(j, p, "joint_placement"), p + ".joint_placement", nl);
  m.joint_axis = r.list<Vec3<double>>(r.field(j, p, "joint_axis"), p + ".joint_axis", nl,
                                      [&](const json& x, const std::string& at) { return r.vec3(x, at); });
  m.link_mass = r.list<double>(r.field(j, p, "link_mass"), p + ".link_mass", nl, [&](const json& x, const std::string& at) {
    const double mass = r.finite(x, at);
    if (mass < 0) r.fail(at, "a negative mass");
    return mass;
  });
  m.link_com = r.list<Vec3<double>>(r.field(j, p, "link_com"), p + ".link_com", nl,
                                    [&](const json& x, const std::string& at) { return r.vec3(x, at); });
  m.link_inertia = r.list<Mat3<double>>(r.field(j, p, "link_inertia"), p + ".link_inertia", nl,
                                        [&](const json& x, const std::string& at) {
                                          const Mat3<double> I = r.mat3(x, at);
                                          // what build_model accepted: physical, or degenerate as published files are
                                          if (!inertia_problem(I).empty() && !inertia_is_degenerate_only(I)) {
                                            r.fail(at, inertia_problem(I));
                                          }
                                          return I;
                                        });
  for (int i = 0; i < m.nlink; ++i) {
    const JointType t = m.joint_type[static_cast<std::size_t>(i)];
    if ((t == JointType::kRevolute || t == JointType::kPrismatic) &&
        std::abs(m.joint_axis[static_cast<std::size_t>(i)].norm() - 1) > 1e-9) {
      r.fail(p + ".joint_axis[" + std::to_string(i) + "]", "a joint's axis must be a unit vector");
    }
  }
  m.gravity = r.vec3(r.field(j, p, "gravity"), p + ".gravity");
  m.frame_name = r.names(r.field(j, p, "frame_name"), p + ".frame_name", -1);
  const long nf = static_cast<long>(m.frame_name.size());
  m.frame_link = r.list<int>(r.field(j, p, "frame_link"), p + ".frame_link", nf,
                             [&](const json& x, const std::string& at) { return r.index(x, at, -1, m.nlink - 1); });
  m.frame_placement = r.placements(r.field(j, p, "frame_placement"), p + ".frame_placement", nf);
  m.contact_name = r.names(r.field(j, p, "contact_name"), p + ".contact_name", -1);
  m.ncontact = static_cast<int>(m.contact_name.size());
  if (m.ncontact > ContactSet::kMaxContacts) r.fail(p + ".contact_name", "more than 64 contacts");
  const long nc = m.ncontact;
  m.contact_link = r.list<int>(r.field(j, p, "contact_link"), p + ".contact_link", nc,
                               [&](const json& x, const std::string& at) { return r.index(x, at, 0, m.nlink - 1); });
  m.contact_point = r.list<Vec3<double>>(r.field(j, p, "contact_point"), p + ".contact_point", nc,
                                         [&](const json& x, const std::string& at) { return r.vec3(x, at); });
  m.contact_type = r.list<ContactType>(r.field(j, p, "contact_type"), p + ".contact_type", nc,
                                       [&](const json& x, const std::string& at) {
                                         const std::string name = r.text(x, at);
                                         for (ContactType t : {ContactType::kPoint, ContactType::kPlanarPoint}) {
                                           if (name == contact_type_name(t)) return t;
                                         }
                                         r.fail(at, "unknown contact type");
                                       });
  m.ncontact_row = 0;
  for (ContactType t : m.contact_type) {
    m.contact_row.push_back(m.ncontact_row);
    m.ncontact_row += contact_dim(t);
  }
  const json& relabel = r.field(j, p, "relabel");
  if (!relabel.is_null()) {
    m.relabel.A = r.matrix(r.field(relabel, p + ".relabel", "A"), p + ".relabel.A", m.nq, m.nq);
    m.relabel.b = r.vector(r.field(relabel, p + ".relabel", "b"), p + ".relabel.b", m.nq);
    m.relabel.A_v = r.matrix(r.field(relabel, p + ".relabel", "A_v"), p + ".relabel.A_v", m.nv, m.nv);
  }
  m.world_welded_mass = r.finite(r.field(j, p, "world_welded_mass"), p + ".world_welded_mass");
  m.position_lower = r.vector(r.field(j, p, "position_lower"), p + ".position_lower", m.nq, false);
  m.position_upper = r.vector(r.field(j, p, "position_upper"), p + ".position_upper", m.nq, false);
  m.velocity_limit = r.vector(r.field(j, p, "velocity_limit"), p + ".velocity_limit", m.nv, false);
  m.effort_limit = r.vector(r.field(j, p, "effort_limit"), p + ".effort_limit", m.nv, false);
  m.coordinate_name = r.names(r.field(j, p, "coordinate_name"), p + ".coordinate_name", m.nq);
  m.velocity_name = r.names(r.field(j, p, "velocity_name"), p + ".velocity_name", m.nv);
  m.input_name = r.names(r.field(j, p, "input_name"), p + ".input_name", m.nu);
  m.input_matrix = r.matrix(r.field(j, p, "input_matrix"), p + ".input_matrix", m.nv, m.nu);
  return m;
}

Controller read_controller(const Reader& r, const json& j, const std::string& p, const Model& m) {
  Controller c;
  const std::string kind = r.text(r.field(j, p, "kind"), p + ".kind");
  if (!controller_kind_from_name(kind, c.kind)) r.fail(p + ".kind", "unknown controller '" + kind + "'");
  const bool pd = c.kind == Controller::Kind::kPd;
  c.kp = r.vector(r.field(j, p, "kp"), p + ".kp", pd ? m.nu : -1);
  c.kd = r.vector(r.field(j, p, "kd"), p + ".kd", pd ? m.nu : -1);
  c.reference = r.vector(r.field(j, p, "reference"), p + ".reference", pd ? m.nu : -1);
  c.torque = r.program(r.field(j, p, "torque"), p + ".torque", 1 + m.nq + m.nv, m.nu);
  c.virtual_constraints = r.program(r.field(j, p, "virtual_constraints"), p + ".virtual_constraints", m.nq + m.nv,
                                    m.nu + m.nu * m.nv + m.nu + 1);
  if (c.kind == Controller::Kind::kTorque && c.torque.empty()) r.fail(p + ".torque", "a torque controller needs its program");
  if (c.kind == Controller::Kind::kHzd && c.virtual_constraints.empty()) {
    r.fail(p + ".virtual_constraints", "an HZD controller needs its program");
  }
  c.hzd_kp = r.finite(r.field(j, p, "hzd_kp"), p + ".hzd_kp");
  c.hzd_kd = r.finite(r.field(j, p, "hzd_kd"), p + ".hzd_kd");
  c.epsilon = r.finite(r.field(j, p, "epsilon"), p + ".epsilon");
  if (c.kind == Controller::Kind::kHzd && !(c.epsilon > 0)) r.fail(p + ".epsilon", "must be positive");
  c.bezier_alpha = r.matrix(r.field(j, p, "bezier_alpha"), p + ".bezier_alpha", -1, -1);
  c.theta_plus = r.finite(r.field(j, p, "theta_plus"), p + ".theta_plus");
  c.theta_minus = r.finite(r.field(j, p, "theta_minus"), p + ".theta_minus");
  const json& limit = r.field(j, p, "torque_limit");
  c.torque_limit = r.vector(limit, p + ".torque_limit", limit.is_array() && limit.empty() ? 0 : m.nu, false);
  return c;
}

ContactSet contact_set(const Reader& r, const json& j, const std::string& path, const Model& m) {
  if (!j.is_number_unsigned()) r.fail(path, "expected a set of contacts (an unsigned integer of bits)");
  const std::uint64_t bits = j.get<std::uint64_t>();
  if (m.ncontact < 64 && (bits >> m.ncontact) != 0) r.fail(path, "names a contact the model does not have");
  return ContactSet::from_bits(bits);
}

HybridSystem read_system(const Reader& r, const json& j) {
  HybridSystem s;
  s.model = read_model(r, r.field(j, "", "model"));
  const Model& m = s.model;
  const json& ground = r.field(j, "", "ground");
  s.ground.point = r.vec3(r.field(ground, "ground", "point"), "ground.point");
  s.ground.normal = r.vec3(r.field(ground, "ground", "normal"), "ground.normal");
  if (std::abs(s.ground.normal.norm() - 1) > 1e-9) r.fail("ground.normal", "is not a unit vector");
  s.ground.friction = r.finite(r.field(ground, "ground", "friction"), "ground.friction");
  if (s.ground.friction < 0) r.fail("ground.friction", "must not be negative");
  const json& domains = r.array(r.field(j, "", "domains"), "domains");
  if (domains.empty()) r.fail("domains", "a system needs a domain");
  for (std::size_t k = 0; k < domains.size(); ++k) {
    const std::string p = "domains[" + std::to_string(k) + "]";
    Domain d;
    d.name = r.text(r.field(domains[k], p, "name"), p + ".name");
    d.contacts = contact_set(r, r.field(domains[k], p, "contacts"), p + ".contacts", m);
    d.controller = read_controller(r, r.field(domains[k], p, "controller"), p + ".controller", m);
    s.domains.push_back(std::move(d));
  }
  const int nd = static_cast<int>(s.domains.size());
  const json& transitions = r.array(r.field(j, "", "transitions"), "transitions");
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const std::string p = "transitions[" + std::to_string(k) + "]";
    const json& x = transitions[k];
    Transition t;
    t.from = r.index(r.field(x, p, "from"), p + ".from", 0, nd - 1);
    t.to = r.index(r.field(x, p, "to"), p + ".to", 0, nd - 1);
    t.guard_contact = r.index(r.field(x, p, "guard_contact"), p + ".guard_contact", -1, m.ncontact - 1);
    t.guard = r.program(r.field(x, p, "guard"), p + ".guard", m.nq + m.nv, 1);
    if (t.guard_contact < 0 && t.guard.empty()) r.fail(p, "a transition needs a guard contact or a guard program");
    t.guard_direction = r.index(r.field(x, p, "guard_direction"), p + ".guard_direction", -1, 1);
    t.ignore_before = r.finite(r.field(x, p, "ignore_before"), p + ".ignore_before");
    t.min_step = r.number(r.field(x, p, "min_step"), p + ".min_step");
    if (std::isnan(t.min_step)) r.fail(p + ".min_step", "expected a number");
    t.arriving = contact_set(r, r.field(x, p, "arriving"), p + ".arriving", m);
    t.releasing = contact_set(r, r.field(x, p, "releasing"), p + ".releasing", m);
    t.relabel = r.boolean(r.field(x, p, "relabel"), p + ".relabel");
    if (t.relabel && m.relabel.empty()) r.fail(p + ".relabel", "the model has no relabel map");
    t.restitution = r.finite(r.field(x, p, "restitution"), p + ".restitution");
    s.transitions.push_back(std::move(t));
  }
  const json& stabilisation = r.array(r.field(j, "", "stabilisation"), "stabilisation", 2);
  s.stabilisation.baumgarte_kp = r.finite(stabilisation[0], "stabilisation[0]");
  s.stabilisation.baumgarte_kd = r.finite(stabilisation[1], "stabilisation[1]");
  const json& checks = r.field(j, "", "checks");
  const json& policies = r.field(checks, "checks", "policies");
  for (const std::string& name : PhysicalChecks::names()) {
    const std::string at = "checks.policies." + name;
    const auto policy = parse_check_policy(r.text(r.field(policies, "checks.policies", name.c_str()), at));
    if (!policy) r.fail(at, "expected error, warn or off");
    *s.checks.policy(name) = *policy;
  }
  s.checks.penetration_tolerance = r.finite(r.field(checks, "checks", "penetration_tolerance"), "checks.penetration_tolerance");
  s.checks.fall_link = r.index(r.field(checks, "checks", "fall_link"), "checks.fall_link", -1, m.nlink - 1);
  s.checks.fall_height = r.finite(r.field(checks, "checks", "fall_height"), "checks.fall_height");
  s.checks.start_tolerance = r.finite(r.field(checks, "checks", "start_tolerance"), "checks.start_tolerance");
  const json& friction = r.field(j, "", "contact_friction");
  s.contact_friction = r.list<double>(friction, "contact_friction", friction.is_array() && friction.empty() ? 0 : m.ncontact,
                                      [&](const json& x, const std::string& at) { return r.number(x, at); });
  return s;
}

SimulationOptions read_options(const Reader& r, const json& j) {
  SimulationOptions o;
  const std::string p = "options";
  o.t_final = r.finite(r.field(j, p, "t_final"), p + ".t_final");
  o.max_events = r.index(r.field(j, p, "max_events"), p + ".max_events", -1, std::numeric_limits<int>::max());
  o.sample_dt = r.finite(r.field(j, p, "sample_dt"), p + ".sample_dt");
  if (!(o.sample_dt > 0)) r.fail(p + ".sample_dt", "must be positive");
  o.integrator.rtol = r.finite(r.field(j, p, "rtol"), p + ".rtol");
  o.integrator.atol = r.finite(r.field(j, p, "atol"), p + ".atol");
  o.integrator.max_step = r.finite(r.field(j, p, "max_step"), p + ".max_step");
  o.integrator.max_steps = r.integer(r.field(j, p, "max_steps"), p + ".max_steps", 1, 1L << 40);
  const std::string method = r.text(r.field(j, p, "method"), p + ".method");
  if (method != "adams" && method != "bdf") r.fail(p + ".method", "expected adams or bdf");
  o.integrator.method = method == "bdf" ? IntegratorOptions::Method::kBdf : IntegratorOptions::Method::kAdams;
  o.step_budget = r.integer(r.field(j, p, "step_budget"), p + ".step_budget", 1, 1L << 40);
  o.event_budget = r.index(r.field(j, p, "event_budget"), p + ".event_budget", 1, std::numeric_limits<int>::max());
  o.sample_budget = r.integer(r.field(j, p, "sample_budget"), p + ".sample_budget", 1, 1L << 40);
  return o;
}

// 1-based line of a byte offset (for the JSON parser's errors)
int line_of(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t k = 0; k < byte && k < text.size(); ++k) line += text[k] == '\n';
  return line;
}

}  // namespace

std::string compiled_system_text(const CompiledSystem& c) {
  json j;
  j["format"] = kFormat;
  j["version"] = kCompiledSystemVersion;
  j["source"] = c.source;
  j["system"] = system_json(c.system);
  j["initial_domain"] = c.initial_domain;
  j["q0"] = vec(c.q0);
  j["qd0"] = vec(c.qd0);
  j["options"] = options_json(c.options);
  return j.dump(1) + "\n";
}

CompiledSystem parse_compiled_system(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError({file, line_of(text, e.byte > 0 ? e.byte - 1 : 0)}, "not a compiled system (not JSON)");
  } catch (const json::exception& e) {  // a number beyond a double (out_of_range.406), found by fuzz_compiled
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what.erase(0, at + 2);
    throw InputError({file, 0}, "not a compiled system: " + what);
  }
  const Reader r(file);
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat) {
    throw InputError({file, 0}, "not a compiled system (no \"format\": \"eom compiled system\"); write one with eom compile");
  }
  const long version = r.integer(r.field(j, "", "version"), "version", 1, std::numeric_limits<int>::max());
  if (version != kCompiledSystemVersion) {
    throw InputError({file, 0}, fmt::format("compiled system version {}; this eom reads version {} (compile it again)",
                                            version, kCompiledSystemVersion));
  }
  CompiledSystem c;
  c.source = r.text(r.field(j, "", "source"), "source");
  c.system = read_system(r, r.field(j, "", "system"));
  c.initial_domain = r.index(r.field(j, "", "initial_domain"), "initial_domain", 0,
                             static_cast<int>(c.system.domains.size()) - 1);
  const json& q0 = r.field(j, "", "q0");
  const json& qd0 = r.field(j, "", "qd0");
  const bool start = !(q0.is_array() && q0.empty());
  c.q0 = r.vector(q0, "q0", start ? c.system.model.nq : 0);
  c.qd0 = r.vector(qd0, "qd0", start ? c.system.model.nv : 0);
  c.options = read_options(r, r.field(j, "", "options"));
  return c;
}

CompiledSystem read_compiled_system(const std::string& path) {
  return parse_compiled_system(read_text_file(path, "compiled system"), path);
}

}  // namespace eom
