// eom inertia: inertia tensors of solids, between frames, of composite bodies.
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/core/error.hpp"
#include "eom/model/inertia_check.hpp"
#include "eom/spatial/inertia.hpp"
#include "output_file.hpp"
#include "symbolic_values.hpp"

namespace eom::cli {
namespace {

using S = TrigPoly;

struct InertiaOptions {
  std::string format = "text";
  std::string mass, size, radius, length, axis = "z";
  bool hollow = false;
  std::string inertia, rotation, rpy, axis_angle, transform, translation;
  bool inverse = false;
  std::vector<std::string> parts;
};

std::vector<std::vector<std::string>> cells(const Mat3<S>& m) {
  std::vector<std::vector<std::string>> rows(3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[r].push_back(format_value(m(r, c)));
  return rows;
}

nlohmann::json json_value(const S& v) {
  const GiNaC::ex e = GiNaC::evalf(v.to_ex());
  if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).to_double();
  return format_value(v);
}

nlohmann::json json_matrix(const Mat3<S>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({json_value(m(r, 0)), json_value(m(r, 1)), json_value(m(r, 2))});
  return rows;
}

// The numeric value of a matrix, if it has no symbols.
bool numeric(const Mat3<S>& m, Mat3<double>& out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const GiNaC::ex e = GiNaC::evalf(m(r, c).to_ex());
      if (!GiNaC::is_a<GiNaC::numeric>(e)) return false;
      out(r, c) = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    }
  return true;
}

void check_physical(const std::string& option, const Mat3<S>& I) {
  Mat3<double> v;
  if (!numeric(I, v)) return;  // symbolic: nothing to check
  if (v.isZero(0)) return;      // a point mass
  const std::string problem = inertia_problem(v);
  if (!problem.empty()) throw InputError({option, 0}, problem);
}

int axis_index(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  throw InputError({"--axis", 0}, "the axis is x, y or z, not '" + axis + "'");
}

S positive(const std::string& option, const std::string& text, SymbolTable& symbols) {
  const S v = parse_value(option, text, symbols);
  const GiNaC::ex e = GiNaC::evalf(v.to_ex());
  if (GiNaC::is_a<GiNaC::numeric>(e) && !(GiNaC::ex_to<GiNaC::numeric>(e).to_double() > 0)) {
    throw InputError({option, 0}, "must be positive, got " + text);
  }
  return v;
}

// R_AC and p_AC from whichever of --transform, --rotation, --rpy, --axis-angle was given.
void placement(const InertiaOptions& o, SymbolTable& symbols, Mat3<S>& R, Vec3<S>& p) {
  R = Mat3<S>::Identity();
  p = Vec3<S>::Zero();
  const int given = !o.transform.empty() + !o.rotation.empty() + !o.rpy.empty() + !o.axis_angle.empty();
  if (given > 1) throw InputError({"--transform", 0}, "give one of --transform, --rotation, --rpy, --axis-angle");
  if (!o.transform.empty()) {
    std::vector<std::string> rows;
    std::stringstream in(o.transform);
    std::string row;
    while (std::getline(in, row, ';')) rows.push_back(row);
    if (rows.size() != 4 && rows.size() != 3) {
      throw InputError({"--transform", 0}, "expected a 4x4 homogeneous transform, rows separated by ';'");
    }
    for (int r = 0; r < 3; ++r) {
      const std::vector<S> v = parse_values("--transform", rows[r], 4, symbols);
      for (int c = 0; c < 3; ++c) R(r, c) = v[c];
      p[r] = v[3];
    }
    if (rows.size() == 4) {
      const std::vector<S> last = parse_values("--transform", rows[3], 4, symbols);
      if (!(last[0].is_zero() && last[1].is_zero() && last[2].is_zero() && last[3] == S(1))) {
        throw InputError({"--transform", 0}, "the last row of a homogeneous transform must be 0 0 0 1");
      }
    }
  } else if (!o.rotation.empty()) {
    R = parse_matrix3("--rotation", o.rotation, symbols);
  } else if (!o.rpy.empty()) {
    const std::vector<S> v = parse_values("--rpy", o.rpy, 3, symbols);
    R = rpy_rotation<S>(v[0], v[1], v[2]);
  } else if (!o.axis_angle.empty()) {
    const std::vector<S> v = parse_values("--axis-angle", o.axis_angle, 4, symbols);
    Vec3<S> a(v[0], v[1], v[2]);
    const S n2 = a.dot(a);
    if (!n2.is_constant()) throw InputError({"--axis-angle", 0}, "the axis must not depend on an angle");
    if (n2.to_ex().is_zero()) throw InputError({"--axis-angle", 0}, "the axis is zero; give a direction, like 0 0 1");
    const GiNaC::ex norm = GiNaC::sqrt(n2.constant_part());
    a = a / S(norm);
    R = axis_angle_rotation<S>(a, v[3]);
  }
  if (!o.translation.empty()) {
    if (!o.transform.empty()) throw InputError({"--translation", 0}, "--transform already gives the translation");
    const std::vector<S> v = parse_values("--translation", o.translation, 3, symbols);
    p = Vec3<S>(v[0], v[1], v[2]);
  }
  Mat3<double> Rv;
  if (numeric(R, Rv)) {
    const double error = (Rv.transpose() * Rv - Mat3<double>::Identity()).cwiseAbs().maxCoeff();
    if (error > 1e-3 || Rv.determinant() < 0) {
      throw InputError({o.transform.empty() ? "--rotation" : "--transform", 0},
                       fmt::format("not a rotation: R^T R differs from the identity by {:.3g} (det R = {:.4g}); "
                                   "write exact entries such as sqrt(2)/2",
                                   error, Rv.determinant()));
    }
    if (error > 1e-9) {  // 0.7071 for sqrt(2)/2: accepted, but the user should know
      std::cerr << fmt::format("{}: warning: R^T R differs from the identity by {:.3g}: the result is off by as much; "
                               "write exact entries such as sqrt(2)/2 or use --rpy / --axis-angle\n",
                               o.transform.empty() ? "--rotation" : "--transform", error);
    }
  }
}

std::string titled_matrix(const std::string& title, const Mat3<S>& m) { return title + "\n" + format_matrix(cells(m)); }

// Results a double cannot hold are refused, naming the entry: an exact
// product of huge inputs (--mass 1e308 --size "1e308 1 1") is no inertia
void check_representable(const std::string& what, const Mat3<S>& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const GiNaC::ex e = GiNaC::evalf(m(r, c).to_ex());
      if (!GiNaC::is_a<GiNaC::numeric>(e) || std::isfinite(GiNaC::ex_to<GiNaC::numeric>(e).to_double())) continue;
      std::ostringstream magnitude;
      magnitude << GiNaC::ex_to<GiNaC::numeric>(e);
      std::string text = magnitude.str();
      if (const auto dot = text.find('.'); dot != std::string::npos && text.find_first_of("eE") != std::string::npos) {
        text = text.substr(0, std::min(dot + 5, text.find_first_of("eE"))) + text.substr(text.find_first_of("eE"));
      }
      throw InputError({"--mass", 0}, fmt::format("the {}'s entry ({}, {}) = {} kg m^2 overflows a double (the largest is 1.8e308): the "
                                                  "mass and the dimensions are too large together",
                                                  what, r + 1, c + 1, text));
    }
}

void print(const InertiaOptions& o, const std::string& text, const nlohmann::json& json) {
  write_output("", o.format == "json" ? json.dump(2) + "\n" : text);
}

void run_solid(const std::string& kind, const InertiaOptions& o) {
  SymbolTable symbols;
  const S m = positive("--mass", o.mass, symbols);
  Mat3<S> I;
  std::string what;
  if (kind == "box") {
    const std::vector<S> s = parse_values("--size", o.size, 3, symbols);
    for (int k = 0; k < 3; ++k) positive("--size", format_value(s[k]), symbols);
    I = box_inertia<S>(m, s[0], s[1], s[2]);
    what = "solid box " + o.size;
  } else if (kind == "cylinder") {
    I = cylinder_inertia<S>(m, positive("--radius", o.radius, symbols), positive("--length", o.length, symbols), axis_index(o.axis));
    what = "solid cylinder along " + o.axis;
  } else if (kind == "sphere") {
    I = sphere_inertia<S>(m, positive("--radius", o.radius, symbols), o.hollow);
    what = o.hollow ? "thin spherical shell" : "solid sphere";
  } else if (kind == "rod") {
    I = rod_inertia<S>(m, positive("--length", o.length, symbols), axis_index(o.axis));
    what = "thin rod along " + o.axis;
  } else {
    I = Mat3<S>::Zero();
    what = "point mass";
  }
  check_representable("inertia", I);
  nlohmann::json j;
  j["shape"] = kind;
  j["mass"] = json_value(m);
  j["inertia"] = json_matrix(I);
  print(o, titled_matrix("inertia of a " + what + " about its centre of mass, kg m^2:", I), j);
}

void run_transform(const InertiaOptions& o) {
  SymbolTable symbols;
  const S m = positive("--mass", o.mass, symbols);
  const Mat3<S> I_in = parse_matrix3("--inertia", o.inertia, symbols);
  check_physical("--inertia", I_in);
  Mat3<S> R;
  Vec3<S> p;
  placement(o, symbols, R, p);
  const Mat3<S> pa = parallel_axis_term<S>(m, p);
  check_representable("parallel-axis term", pa);
  check_representable("inertia", R * I_in * R.transpose() + pa);
  nlohmann::json j;
  j["mass"] = json_value(m);
  std::string text;
  if (!o.inverse) {
    // seed 002 1(a): rotate into A's axes, then move to A's origin
    const Mat3<S> rotated = R * I_in * R.transpose();
    const Mat3<S> I_A = rotated + pa;
    text += titled_matrix("inertia about the centre of mass, in frame C:", I_in);
    text += titled_matrix("rotated into A's axes, R I_C R^T:", rotated);
    text += "p^T p = " + format_value(p.dot(p)) + "\n";
    text += titled_matrix("parallel-axis term m (p^T p 1 - p p^T):", pa);
    text += titled_matrix("inertia about A's origin, in frame A:", I_A);
    j["rotated"] = json_matrix(rotated);
    j["parallel_axis"] = json_matrix(pa);
    j["inertia"] = json_matrix(I_A);
  } else {
    const Mat3<S> I_C = inertia_at_com<S>(m, I_in, R, p);
    text += titled_matrix("inertia about A's origin, in frame A:", I_in);
    text += titled_matrix("parallel-axis term removed, m (p^T p 1 - p p^T):", pa);
    text += titled_matrix("inertia about the centre of mass, in frame C:", I_C);
    check_physical("--inertia", I_C);
    j["parallel_axis"] = json_matrix(pa);
    j["inertia"] = json_matrix(I_C);
  }
  print(o, text, j);
}

void run_composite(const InertiaOptions& o) {
  SymbolTable symbols;
  std::vector<MassProperties<S>> parts;
  for (const std::string& part : o.parts) {
    std::vector<std::string> fields;
    std::stringstream in(part);
    std::string f;
    while (std::getline(in, f, '|')) fields.push_back(f);
    if (fields.size() != 3) {
      throw InputError({"--part", 0}, "'" + part + "' should be 'MASS | CX CY CZ | INERTIA' (inertia about the part's centre of mass)");
    }
    MassProperties<S> mp;
    mp.mass = positive("--part", fields[0], symbols);
    const std::vector<S> c = parse_values("--part", fields[1], 3, symbols);
    mp.com = Vec3<S>(c[0], c[1], c[2]);
    mp.inertia = parse_matrix3("--part", fields[2], symbols);
    check_physical("--part", mp.inertia);
    parts.push_back(mp);
  }
  if (parts.empty()) throw InputError({"--part", 0}, "give at least one --part");
  const MassProperties<S> total = composite(parts);
  check_representable("composite inertia", total.inertia);
  std::string text = "total mass: " + format_value(total.mass) + " kg\n";
  text += "centre of mass: " + format_value(total.com[0]) + " " + format_value(total.com[1]) + " " + format_value(total.com[2]) + "\n";
  text += titled_matrix("inertia about the centre of mass:", total.inertia);
  nlohmann::json j;
  j["mass"] = json_value(total.mass);
  j["com"] = {json_value(total.com[0]), json_value(total.com[1]), json_value(total.com[2])};
  j["inertia"] = json_matrix(total.inertia);
  print(o, text, j);
}

void run_check(const InertiaOptions& o) {
  SymbolTable symbols;
  const Mat3<S> I = parse_matrix3("--inertia", o.inertia, symbols);
  Mat3<double> v;
  if (!numeric(I, v)) throw InputError({"--inertia", 0}, "needs numbers to check");
  const std::string problem = inertia_problem(v);
  if (!problem.empty()) throw InputError({"--inertia", 0}, problem);
  print(o, "physical: symmetric, positive definite, triangle inequality holds\n", nlohmann::json{{"physical", true}});
}

}  // namespace

Run add_inertia(CLI::App& app) {
  auto o = std::make_shared<InertiaOptions>();
  CLI::App* sub = app.add_subcommand("inertia", "Inertia tensors: solids, frame changes, composite bodies, checks");
  sub->require_subcommand(1);
  sub->fallthrough();  // --format may come before or after the subcommand
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->footer("Values may be numbers or expressions with symbols (m1/6*h^2): unknown names stay symbols.");
  std::vector<std::pair<CLI::App*, std::string>> solids;
  const auto solid = [&](const std::string& name, const std::string& help) {
    CLI::App* s = sub->add_subcommand(name, help);
    s->add_option("--mass", o->mass, "kg")->required();
    solids.emplace_back(s, name);
    return s;
  };
  solid("box", "Solid box")->add_option("--size", o->size, "edges along x y z, m")->required();
  CLI::App* cylinder = solid("cylinder", "Solid cylinder");
  cylinder->add_option("--radius", o->radius, "m")->required();
  cylinder->add_option("--length", o->length, "m")->required();
  cylinder->add_option("--axis", o->axis, "x, y or z (default z)");
  CLI::App* sphere = solid("sphere", "Solid sphere (or --hollow shell)");
  sphere->add_option("--radius", o->radius, "m")->required();
  sphere->add_flag("--hollow", o->hollow, "thin spherical shell");
  CLI::App* rod = solid("rod", "Thin rod");
  rod->add_option("--length", o->length, "m")->required();
  rod->add_option("--axis", o->axis, "x, y or z (default z)");
  solid("point", "Point mass (zero tensor)");

  CLI::App* transform = sub->add_subcommand("transform", "Tensor at the centre of mass in {C} -> tensor about {A}'s origin in {A} (or back with --inverse)");
  transform->add_option("--mass", o->mass, "kg")->required();
  transform->add_option("--inertia", o->inertia, "\"Ixx Ixy Ixz; ...; ...\" (or 6 values ixx iyy izz ixy ixz iyz)")->required();
  transform->add_option("--transform", o->transform, "4x4 homogeneous transform A_T_C, rows separated by ';'");
  transform->add_option("--rotation", o->rotation, "3x3 rotation R_AC");
  transform->add_option("--rpy", o->rpy, "roll pitch yaw of C in A (URDF convention), rad or deg");
  transform->add_option("--axis-angle", o->axis_angle, "ax ay az angle");
  transform->add_option("--translation", o->translation, "C's origin (the centre of mass) in A, m");
  transform->add_flag("--inverse", o->inverse, "from the tensor about A's origin back to the centre of mass");

  CLI::App* comp = sub->add_subcommand("composite", "Several bodies in one frame -> total mass, centre of mass, inertia about it");
  comp->add_option("--part", o->parts, "\"MASS | CX CY CZ | INERTIA\" (repeat)")->required();
  CLI::App* check = sub->add_subcommand("check", "Is a tensor physical (symmetric, positive definite, triangle inequality)?");
  check->add_option("--inertia", o->inertia, "the tensor")->required();

  return [o, solids, transform, comp, check] {
    for (const auto& [s, name] : solids) {
      if (s->parsed()) run_solid(name, *o);
    }
    if (transform->parsed()) run_transform(*o);
    if (comp->parsed()) run_composite(*o);
    if (check->parsed()) run_check(*o);
  };
}

}  // namespace eom::cli
