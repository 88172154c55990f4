// ModelSpec -> ModelDescription: the file's expressions evaluated with its
// parameter values; then model_description.cpp builds the tree.
#include "eom/symbolic/build_model.hpp"

#include <cstdlib>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "eom/symbolic/exact_numbers.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/io/text_file.hpp"
#include "eom/io/urdf.hpp"
#include "eom/io/detail/floating_base.hpp"

namespace eom {
namespace {


// Evaluates the file's expressions once the parameters have numbers.
class Evaluator {
 public:
  Evaluator(const ModelSpec& spec, const ParameterValues& overrides) {
    std::vector<std::string> names;
    for (const ParameterSpec& p : spec.parameters) names.push_back(p.name);
    for (const auto& [name, value] : overrides) {
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw InputError({"--set", 0}, "unknown parameter '" + name + "'" +
                                           did_you_mean(name, names) + " in " + spec.file);
      }
      if (!std::isfinite(value)) {
        throw InputError({"--set", 0}, "parameter '" + name + "' must be finite");
      }
    }
    for (const ParameterSpec& p : spec.parameters) {
      const auto o = overrides.find(p.name);
      const double v = o != overrides.end() ? o->second : value(p.value, p.where, p.name);
      values_.append(p.symbol == GiNaC::numeric(v));
    }
  }

  double value(const GiNaC::ex& e, const SourceLocation& where, const std::string& what) const {
    try {
      return expression_value_at(e, values_);
    } catch (const ExpressionError& error) {
      throw InputError(where, what + ": " + error.what());
    }
  }

  Vec3<double> vector(const Expr3& e, const SourceLocation& where, const std::string& what) const {
    return {value(e[0], where, what), value(e[1], where, what), value(e[2], where, what)};
  }

  const GiNaC::lst& substitutions() const { return values_; }
  double parameter(std::size_t i) const {
    return GiNaC::ex_to<GiNaC::numeric>(values_.op(i).rhs()).to_double();
  }

 private:
  GiNaC::lst values_;  // parameter symbol == number, in file order
};

}  // namespace

ModelDescription describe_model(const ModelSpec& spec, const ParameterValues& overrides) {
  const Evaluator eval(spec, overrides);
  ModelDescription d;
  d.file = spec.file;
  d.name = spec.name;
  d.gravity = eval.vector(spec.gravity, spec.gravity_where, "gravity");
  d.gravity_where = spec.gravity_where;
  d.coordinates = spec.coordinates;
  d.coordinates_where = spec.coordinates_where;
  d.degenerate_inertia_is_warning = spec.degenerate_inertia_is_warning;
  for (const LinkSpec& link : spec.links) {
    const std::string what = "link '" + link.name + "'";
    LinkDescription l;
    l.name = link.name;
    l.where = link.where;
    l.parent = link.parent;
    l.parent_where = link.parent_where;
    l.joint_type = link.joint_type;
    l.joint_name = link.joint_name;
    l.joint_where = link.joint_where;
    l.coordinate = link.coordinate;
    const Vec3<double> xyz = eval.vector(link.origin_xyz, link.joint_where, what + " origin xyz");
    const Vec3<double> rpy = eval.vector(link.origin_rpy, link.joint_where, what + " origin rpy");
    l.placement = {rpy_rotation(rpy[0], rpy[1], rpy[2]), xyz};
    if (link.origin_rotation) {
      for (int k = 0; k < 9; ++k) l.placement.R(k / 3, k % 3) = eval.value((*link.origin_rotation)[k], link.joint_where, what + " origin");
    }
    l.axis = eval.vector(link.axis, link.joint_where, what + " joint axis");
    l.lower = link.lower;
    l.upper = link.upper;
    l.velocity_limit = link.velocity_limit;
    l.effort_limit = link.effort_limit;
    l.has_mass = link.has_mass;
    l.izz_only = link.izz_only;
    l.mass_where = link.mass_where;
    l.inertia_where = link.inertia_where;
    if (link.has_mass) {
      l.mass = eval.value(link.mass, link.mass_where, what + " mass");
      l.com = eval.vector(link.com, link.mass_where, what + " com");
      double v[6];
      for (int k = 0; k < 6; ++k) v[k] = eval.value(link.inertia[k], link.inertia_where, what + " inertia");
      l.inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    }
    d.links.push_back(l);
  }
  // each input differentiated only by the coordinates it contains (one walk of
  // its expression), so describing the inputs is linear in their number
  const auto coordinates_in = [&](const GiNaC::ex& e) {
    std::map<std::string, GiNaC::symbol> found;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
      const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(*it);
      const auto named = spec.coordinate_symbols.find(s.get_name());
      if (named != spec.coordinate_symbols.end() && named->second == s) found.emplace(s.get_name(), s);
    }
    return found;
  };
  // an affine expression of the coordinates: its coefficients, or nothing
  using Coefficients = std::vector<std::pair<std::string, double>>;
  const auto affine = [&](const GiNaC::ex& e, const SourceLocation& where, const std::string& what,
                          Coefficients& out) {
    for (const auto& [name, qk] : coordinates_in(e)) {
      const GiNaC::ex derivative = e.diff(qk);
      if (!coordinates_in(derivative).empty()) return false;
      out.emplace_back(name, eval.value(derivative, where, what));
    }
    return true;
  };
  for (const InputSpec& input : spec.inputs) {
    InputDescription in{input.name, {}, input.where};
    if (!affine(input.value, input.where, "actuated coordinate '" + input.name + "'", in.coefficients)) {
      throw InputError(input.where, "actuated coordinate '" + input.name +
                                        "' is not affine in the coordinates, so B would "
                                        "depend on q; eom needs a constant B");
    }
    d.inputs.push_back(in);
  }
  for (const ContactSpec& c : spec.contacts) {
    d.contacts.push_back({c.name, c.where, c.link, eval.vector(c.point, c.where, "contact '" + c.name + "' point"), c.type});
  }
  for (const RelabelSpec& r : spec.relabel) {
    RelabelDescription out;
    out.entry.coordinate = r.coordinate;
    out.where = r.where;
    const std::string what = "relabel of '" + r.coordinate + "'";
    if (!affine(r.value, r.where, what, out.entry.coefficients)) {
      throw InputError(r.where, what + " is not affine in the coordinates (write it like 'q1: q2' or 'q3: q3 + pi')");
    }
    GiNaC::lst zero;
    for (const auto& [name, symbol] : spec.coordinate_symbols) zero.append(symbol == 0);
    out.entry.offset = eval.value(r.value.subs(zero), r.where, what);
    d.relabel.push_back(out);
  }
  return d;
}

Model build_model(const ModelSpec& spec, const ParameterValues& overrides, std::vector<std::string>* warnings) {
  return build_model(describe_model(spec, overrides), warnings);
}

namespace {

// R = Rz(yaw) Ry(pitch) Rx(roll), URDF's convention, exactly (row-major)
std::array<GiNaC::ex, 9> rpy_matrix(const Expr3& rpy) {
  const GiNaC::ex cr = GiNaC::cos(rpy[0]), sr = GiNaC::sin(rpy[0]), cp = GiNaC::cos(rpy[1]), sp = GiNaC::sin(rpy[1]),
                  cy = GiNaC::cos(rpy[2]), sy = GiNaC::sin(rpy[2]);
  return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
          -sp,     cp * sr,                cp * cr};
}

// The rpy a URDF writes, each angle snapped to k pi/4 where it is that to its
// precision; nothing unless all three are (then the rotation stays the
// floating-point one). One note per angle that changes.
std::optional<Expr3> exact_rpy(const std::vector<std::string>& words, const SourceLocation& where,
                               const ExactOptions& options) {
  if (words.empty()) return Expr3{0, 0, 0};
  if (words.size() != 3) return std::nullopt;
  Expr3 out;
  std::vector<std::string> notes;
  for (std::size_t k = 0; k < 3; ++k) {
    const double written = std::strtod(words[k].c_str(), nullptr);
    const std::optional<GiNaC::ex> snapped = options.snap_angles ? snap_angle(words[k]) : std::nullopt;
    if (snapped) {
      out[k] = *snapped;
      if (!(snapped->is_zero() && written == 0)) {
        const double difference = written - GiNaC::ex_to<GiNaC::numeric>(snapped->evalf()).to_double();
        notes.push_back(fmt::format("{}: note: rpy {} taken as {} exactly ({:.2g} from the value written; --no-snap keeps it)",
                                    where.str(), words[k], angle_name(*snapped), difference));
      }
    } else if (written == 0) {
      out[k] = 0;
    } else {
      return std::nullopt;
    }
  }
  if (options.notes != nullptr) options.notes->insert(options.notes->end(), notes.begin(), notes.end());
  return out;
}

}  // namespace

ModelSpec spec_of(const ModelDescription& d, const ExactOptions& options) {
  // exporters write round-off as values (an axis 0 -1 6.12323e-17, a
  // position of 1e-17 m, inertias of 1e-20 kg m^2): below kNegligible in SI
  // units such a value is 0 to the precision of any robot's data
  constexpr double kNegligible = 1e-15;
  std::vector<double> dropped;  // of the element being converted
  const auto num = [&](double x) {
    if (options.snap_angles && x != 0 && std::abs(x) < kNegligible) {
      dropped.push_back(x);
      return GiNaC::ex(0);
    }
    return GiNaC::ex(exact_decimal(x));
  };
  const auto note_dropped = [&](const SourceLocation& where, const std::string& what) {
    if (dropped.empty() || options.notes == nullptr) {
      dropped.clear();
      return;
    }
    std::string values;
    for (std::size_t k = 0; k < dropped.size() && k < 3; ++k) values += fmt::format("{}{:g}", k ? ", " : "", dropped[k]);
    if (dropped.size() > 3) values += ", ...";
    options.notes->push_back(fmt::format("{}: note: {} {} of {} below {:g} taken as 0 ({}; --no-snap keeps them)", where.str(),
                                         dropped.size(), dropped.size() == 1 ? "value" : "values", what, kNegligible, values));
    dropped.clear();
  };
  const auto vec = [&](const Vec3<double>& v) { return Expr3{num(v[0]), num(v[1]), num(v[2])}; };
  ModelSpec spec;
  spec.file = d.file;
  spec.name = d.name;
  spec.decimal_numbers = true;
  spec.gravity = vec(d.gravity);
  spec.gravity_where = d.gravity_where;
  spec.coordinates = d.coordinates;
  spec.coordinates_where = d.coordinates_where;
  spec.degenerate_inertia_is_warning = d.degenerate_inertia_is_warning;
  for (const LinkDescription& l : d.links) {
    LinkSpec s;
    s.name = l.name;
    s.where = l.where;
    s.parent = l.parent;
    s.parent_where = l.parent_where;
    s.joint_type = l.joint_type;
    s.joint_name = l.joint_name;
    s.joint_where = l.joint_where;
    s.coordinate = l.coordinate;
    s.axis = vec(l.axis);
    s.origin_xyz = vec(l.placement.p);
    const std::optional<Expr3> rpy = l.rpy_where.line > 0 ? exact_rpy(l.rpy_words, l.rpy_where, options) : std::nullopt;
    if (rpy) {
      s.origin_rpy = *rpy;
    } else if (!l.placement.R.isIdentity(0)) {
      std::array<GiNaC::ex, 9> r;
      bool exact = true;
      for (int k = 0; k < 9; ++k) {
        const double x = l.placement.R(k / 3, k % 3);
        r[k] = num(x);
        exact = exact && (x == 0 || x == 1 || x == -1);
      }
      s.origin_rotation = r;
      if (!exact) spec.inexact.push_back(l.rpy_where.line > 0 ? l.rpy_where : l.joint_where);
    }
    s.lower = l.lower;
    s.upper = l.upper;
    s.velocity_limit = l.velocity_limit;
    s.effort_limit = l.effort_limit;
    s.has_mass = l.has_mass;
    s.mass_where = l.mass_where;
    s.inertia_where = l.inertia_where;
    if (l.has_mass) {
      s.mass = num(l.mass);
      s.com = vec(l.com);
      const Mat3<double>& I = l.inertia;
      s.inertia = {num(I(0, 0)), num(I(1, 1)), num(I(2, 2)), num(I(0, 1)), num(I(0, 2)), num(I(1, 2))};
      if (!l.inertial_rpy_words.empty()) {
        // the tensor as written, turned into the link frame exactly where the rpy snaps
        if (const std::optional<Expr3> irpy = exact_rpy(l.inertial_rpy_words, l.inertial_rpy_where, options)) {
          const std::array<GiNaC::ex, 9> R = rpy_matrix(*irpy);
          const Mat3<double>& T = l.inertia_as_written;
          const auto entry = [&](int a, int b) {
            GiNaC::ex sum = 0;
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) sum += R[3 * a + i] * num(T(i, j)) * R[3 * b + j];
            return sum.expand();
          };
          s.inertia = {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
        } else {
          spec.inexact.push_back(l.inertial_rpy_where);
        }
      }
    }
    note_dropped(l.joint_where.line > 0 ? l.joint_where : l.where, "link '" + l.name + "' and its joint");
    spec.links.push_back(s);
  }
  for (const LinkSpec& l : spec.links) {
    if (l.coordinate.empty() || l.joint_type == JointType::kFree) continue;
    spec.coordinate_symbols.emplace(l.coordinate, GiNaC::symbol(l.coordinate));
  }
  for (const InputDescription& in : d.inputs) {
    GiNaC::ex value = 0;
    for (const auto& [name, coefficient] : in.coefficients) {
      const auto symbol = spec.coordinate_symbols.find(name);
      if (symbol == spec.coordinate_symbols.end()) throw InputError(in.where, "input '" + in.name + "' acts on '" + name + "', which is no coordinate");
      value += num(coefficient) * symbol->second;
    }
    spec.inputs.push_back({in.name, value, in.where});
  }
  for (const ContactDescription& c : d.contacts) spec.contacts.push_back({c.name, c.where, c.link, vec(c.point), c.type});
  for (const RelabelDescription& r : d.relabel) {
    GiNaC::ex value = num(r.entry.offset);
    for (const auto& [name, coefficient] : r.entry.coefficients) {
      const auto symbol = spec.coordinate_symbols.find(name);
      if (symbol == spec.coordinate_symbols.end()) throw InputError(r.where, "relabel: '" + name + "' is no coordinate");
      value += num(coefficient) * symbol->second;
    }
    spec.relabel.push_back({r.entry.coordinate, value, r.where});
  }
  return spec;
}

void add_floating_base(ModelSpec& spec, const std::string& prefix) { detail::add_floating_base(spec, prefix); }

void add_planar_base(ModelSpec& spec, const PlanarBase& base, const SourceLocation& where) {
  if (base.plane != "xz" && base.plane != "xy") {
    throw InputError(where, "a planar base moves in the robot's plane 'xz' (up along z) or 'xy' (up along y), not '" + base.plane + "'");
  }
  std::vector<LinkSpec*> roots;
  for (LinkSpec& link : spec.links) {
    if (link.parent == "world") roots.push_back(&link);
  }
  if (roots.size() != 1) {
    std::string names;
    for (const LinkSpec* r : roots) names += (names.empty() ? "" : ", ") + r->name;
    throw InputError(where, "a planar base needs exactly one link attached to the world; this model has " + std::to_string(roots.size()) +
                                (names.empty() ? "" : " (" + names + ")"));
  }
  LinkSpec& root = *roots.front();
  if (root.joint_type != JointType::kFixed) {
    throw InputError(root.joint_where.line > 0 ? root.joint_where : where, "link '" + root.name + "' hangs from the world by a " +
                                                                               std::string(joint_type_name(root.joint_type)) +
                                                                               " joint; a planar base replaces a fixed one");
  }
  const auto zero = [](const Expr3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); };
  if (!zero(root.origin_xyz) || !zero(root.origin_rpy) || root.origin_rotation) {
    throw InputError(root.joint_where.line > 0 ? root.joint_where : where,
                     "link '" + root.name + "' is welded to the world away from its origin; a planar base starts at the world's origin");
  }
  const std::vector<std::string> names = {base.forward, base.up, base.pitch};
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw InputError(where, "a planar base's coordinates need names");
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) throw InputError(where, "the planar base names coordinate '" + names[i] + "' twice");
    }
    for (const LinkSpec& link : spec.links) {
      if (link.coordinate == names[i] || link.name == names[i]) {
        throw InputError(where, "the planar base's '" + names[i] + "' clashes with the model's " +
                                    (link.name == names[i] ? "link" : "coordinate") + " of that name");
      }
    }
  }
  const bool xz = base.plane == "xz";
  const auto slider = [&](const std::string& name, const std::string& parent, Expr3 axis) {
    LinkSpec l;
    l.name = name;
    l.where = l.parent_where = l.joint_where = where;
    l.parent = parent;
    l.joint_type = JointType::kPrismatic;
    l.coordinate = name;
    l.axis = axis;
    return l;
  };
  // world x, then world y (the up direction of eom's planar models)
  LinkSpec forward = slider(base.forward, "world", {1, 0, 0});
  LinkSpec up = slider(base.up, base.forward, {0, 1, 0});
  root.parent = base.up;
  root.parent_where = root.joint_where = where;
  root.joint_type = JointType::kRevolute;
  root.coordinate = base.pitch;
  if (xz) {
    // the robot's (x, y, z) is the world's (x, -z, y): R = R_x(-90 deg), row by row
    root.origin_rotation = std::array<GiNaC::ex, 9>{1, 0, 0, 0, 0, 1, 0, -1, 0};
    root.axis = {0, 1, 0};  // the robot's y: the world's -z, pitch in the robot's sense
    const Expr3 g = spec.gravity;
    spec.gravity = {g[0], g[2], -g[1]};
  } else {
    root.axis = {0, 0, 1};
  }
  spec.links.insert(spec.links.begin(), {forward, up});
  for (const std::string& name : names) spec.coordinate_symbols.emplace(name, GiNaC::symbol(name));
  if (!spec.coordinates.empty()) spec.coordinates.insert(spec.coordinates.begin(), names.begin(), names.end());
}

std::vector<double> parameter_values(const ModelSpec& spec, const ParameterValues& overrides) {
  const Evaluator eval(spec, overrides);
  std::vector<double> out;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) out.push_back(eval.parameter(i));
  return out;
}

ModelSpec read_model_urdf(const std::string& path, std::vector<std::string>* warnings, const ExactOptions& exact) {
  return spec_of(read_urdf(path, warnings), exact);
}

ModelSpec read_model_urdf_string(const std::string& text, const std::string& file, std::vector<std::string>* warnings,
                                 const ExactOptions& exact) {
  return spec_of(read_urdf_string(text, file, warnings), exact);
}

}  // namespace eom
