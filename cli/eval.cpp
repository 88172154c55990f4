// eom eval: every numeric term of the equations of motion at one state.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/files/energy_file.hpp"
#include <Eigen/Cholesky>
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct EvalOptions {
  std::string model;
  std::string q, qd, qdd, u;
  bool derivatives = false;
  std::string format = "text";
  int precision = -1;  // -1: 4 decimals in text, full precision in JSON
  std::vector<std::string> set;
  std::vector<std::string> contacts;
  ModelOptions model_options;
};

// JSON numbers, rounded to `precision` decimals when one is asked for.
double rounded(double x, int precision) {
  if (precision < 0) return x;
  const double scale = std::pow(10.0, precision);
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

// A JSON number: the shortest form that reads back as the same double, with
// ".0" on whole numbers (as nlohmann writes them).
void write_json_number(std::string& out, double x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x == 0.0 ? 0.0 : x).ptr;
  out.append(text, end);
  if (std::find_if(text, end, [](char c) { return c == '.' || c == 'e'; }) == end) out += ".0";
}

// A vector on one line, a matrix a row per line: written as it goes, since a
// 2,000-dof D is 4 million numbers.
// Round-off: an entry below 1e-13 of its matrix's largest is printed as the
// zero it is (4.4e-16 is not a result).
double cleaned(double x, double largest) { return std::abs(x) <= 1e-13 * largest ? 0.0 : x; }

void write_json_vector(std::ostream& os, const Eigen::VectorXd& v, int precision) {
  const double largest = v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0;
  std::string line = "[";
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    if (k > 0) line += ", ";
    write_json_number(line, rounded(cleaned(v[k], largest), precision));
  }
  os << line << "]";
}

void write_json_matrix(std::ostream& os, const Eigen::MatrixXd& m, int precision) {
  const double largest = m.size() > 0 ? m.cwiseAbs().maxCoeff() : 0.0;
  os << "[";
  std::string line;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    line = r > 0 ? ",\n    [" : "\n    [";
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (c > 0) line += ", ";
      write_json_number(line, rounded(cleaned(m(r, c), largest), precision));
    }
    os << line << "]";
  }
  os << (m.rows() > 0 ? "\n  ]" : "]");
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

// Everything `eval` prints, from either kind of file.
struct EvalResult {
  std::string header;  // first line of the text output
  std::string model;
  std::vector<std::string> coordinates, velocities, bodies, inputs;
  bool has_bodies = false;  // model files have P and Pdot; energy files do not
  Eigen::VectorXd q, qd;
  Eigen::MatrixXd P, Pdot, D, C, B;
  double T = 0, U = 0;
  Eigen::VectorXd Cqd, G, tau, qdd;
  // with --contact: the held contacts' rows, their Jacobian and bias, and the
  // constrained dynamics at u (zero unless given)
  std::vector<std::string> contacts, contact_rows;
  Eigen::MatrixXd contact_J;
  Eigen::VectorXd contact_Jdqd, constrained_qdd, contact_force;
  // with --derivatives: partials along integrate()'s tangent directions (docs/conventions.md)
  Eigen::MatrixXd dG_dq, dCqd_dq, dCqd_dv, dtau_dq, dtau_dv, dqdd_dq, dqdd_dv, dqdd_du;
  // with --contact too: the constrained dynamics' (lambda's rows: contact_rows)
  Eigen::MatrixXd constrained_dqdd_dq, constrained_dqdd_dv, constrained_dqdd_du, dlambda_dq, dlambda_dv, dlambda_du;
};

// the partials --derivatives computed, with what each is
std::vector<std::tuple<const char*, const Eigen::MatrixXd*, const char*>> derivative_list(const EvalResult& r) {
  std::vector<std::tuple<const char*, const Eigen::MatrixXd*, const char*>> out;
  const auto add = [&](const char* key, const Eigen::MatrixXd& m, const char* what) {
    if (m.size() > 0) out.emplace_back(key, &m, what);
  };
  add("dG_dq", r.dG_dq, "d G / d q; columns: q's tangent directions, in velocity order");
  add("dCqd_dq", r.dCqd_dq, "d (C qd) / d q; columns: q's tangent directions");
  add("dCqd_dv", r.dCqd_dv, "d (C qd) / d qd; columns: velocities");
  add("dtau_dq", r.dtau_dq, "d tau / d q at qdd; columns: q's tangent directions (d tau / d qdd is D)");
  add("dtau_dv", r.dtau_dv, "d tau / d qd at qdd; columns: velocities");
  add("dqdd_dq", r.dqdd_dq, "d qdd / d q of the forward dynamics at u; columns: q's tangent directions");
  add("dqdd_dv", r.dqdd_dv, "d qdd / d qd at u; columns: velocities");
  add("dqdd_du", r.dqdd_du, "d qdd / d u = D^-1 B; columns: inputs");
  add("constrained_dqdd_dq", r.constrained_dqdd_dq, "d qdd / d q of the constrained dynamics at u; columns: q's tangent directions");
  add("constrained_dqdd_dv", r.constrained_dqdd_dv, "d qdd / d qd of the constrained dynamics; columns: velocities");
  add("constrained_dqdd_du", r.constrained_dqdd_du, "d qdd / d u of the constrained dynamics; columns: inputs");
  add("dlambda_dq", r.dlambda_dq, "d lambda / d q; rows: contact_rows, columns: q's tangent directions");
  add("dlambda_dv", r.dlambda_dv, "d lambda / d qd; rows: contact_rows, columns: velocities");
  add("dlambda_du", r.dlambda_du, "d lambda / d u; rows: contact_rows, columns: inputs");
  return out;
}

void print_result(const EvalOptions& o, const EvalResult& r) {
  if (o.format == "json") {
    const int p = o.precision;
    // keys in byte order, as a JSON library would sort them
    std::map<std::string, std::function<void(std::ostream&)>> fields;
    const auto text = [&](const char* key, const nlohmann::json& value) {
      fields[key] = [value](std::ostream& os) { os << value.dump(); };
    };
    const auto vector = [&](const char* key, const Eigen::VectorXd& v) {
      fields[key] = [&v, p](std::ostream& os) { write_json_vector(os, v, p); };
    };
    const auto matrix = [&](const char* key, const Eigen::MatrixXd& m) {
      fields[key] = [&m, p](std::ostream& os) { write_json_matrix(os, m, p); };
    };
    text("model", r.model);
    text("coordinates", r.coordinates);
    text("velocities", r.velocities);
    if (r.has_bodies) text("bodies", r.bodies);
    text("inputs", r.inputs);
    vector("q", r.q);
    vector("qd", r.qd);
    if (r.has_bodies) {
      matrix("P", r.P);
      matrix("Pdot", r.Pdot);
    }
    text("T", rounded(r.T, p));
    text("U", rounded(r.U, p));
    matrix("D", r.D);
    matrix("C", r.C);
    vector("Cqd", r.Cqd);
    vector("G", r.G);
    matrix("B", r.B);
    if (r.tau.size() > 0) vector("tau", r.tau);
    if (r.qdd.size() > 0) vector("qdd", r.qdd);
    for (const auto& [key, m, what] : derivative_list(r)) matrix(key, *m);
    if (!r.contacts.empty()) {
      text("contacts", r.contacts);
      text("contact_rows", r.contact_rows);
      matrix("contact_J", r.contact_J);
      vector("contact_Jdqd", r.contact_Jdqd);
      vector("constrained_qdd", r.constrained_qdd);
      vector("contact_force", r.contact_force);
    }
    std::ostream& os = std::cout;
    os << "{";
    bool first = true;
    for (const auto& [key, write] : fields) {
      os << (first ? "\n  \"" : ",\n  \"") << key << "\": ";
      write(os);
      first = false;
    }
    os << "\n}\n";
    return;
  }
  const int p = o.precision < 0 ? 4 : o.precision;
  // written a block and a row at a time: a 2,000-dof D is 50 MB of text
  std::ostream& out = std::cout;
  out << r.header << "\n\n";
  if (r.has_bodies) {
    const std::string columns = "columns " + joined(r.bodies);
    write_labelled(out, "P", "centre of mass of each body, m; " + columns, r.P, p);
    write_labelled(out, "Pdot", "velocity of each centre of mass, m/s; " + columns, r.Pdot, p);
  }
  out << fmt::format("T = {} J (kinetic energy)\n", format_number(r.T, p));
  out << fmt::format("U = {} J (potential energy)\n\n", format_number(r.U, p));
  write_labelled(out, "D", "mass matrix", r.D, p);
  write_labelled(out, "C", "Coriolis matrix, Christoffel symbols", r.C, p);
  write_labelled(out, "Cqd", "C(q, qd) qd", r.Cqd, p);
  write_labelled(out, "G", "gravity vector", r.G, p);
  write_labelled(out, "B", "input matrix; columns " + joined(r.inputs), r.B, p);
  if (r.tau.size() > 0) write_labelled(out, "tau", "inverse dynamics D qdd + C qd + G", r.tau, p);
  if (r.qdd.size() > 0) write_labelled(out, "qdd", "forward dynamics D^-1 (B u - C qd - G)", r.qdd, p);
  for (const auto& [key, m, what] : derivative_list(r)) write_labelled(out, key, what, *m, p);
  if (!r.contacts.empty()) {
    const std::string rows = "rows " + joined(r.contact_rows);
    write_labelled(out, "contact_J", "Jacobian of the held contacts; " + rows, r.contact_J, p);
    write_labelled(out, "contact_Jdqd", "dJ/dt qd; " + rows, r.contact_Jdqd, p);
    write_labelled(out, "constrained_qdd", "forward dynamics with " + joined(r.contacts) + " held (D qdd + C qd + G = B u + J^T lambda, J qdd + dJ/dt qd = 0)", r.constrained_qdd, p);
    write_labelled(out, "contact_force", "lambda, N; " + rows, r.contact_force, p);
  }
}

std::vector<std::string> suffixed(const std::vector<std::string>& names, const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(n + suffix);
  return out;
}

// An energy file: the closed forms of the energy route, evaluated.
EvalResult eval_energy(const EvalOptions& o, const ParameterValues& overrides) {
  if (o.derivatives) throw InputError({"--derivatives", 0}, "needs a model file: an energy file has no tree to differentiate along");
  const Equations eq = lagrange_equations(read_energy_yaml(o.model), {}, overrides);
  EvalResult r;
  r.model = eq.name;
  for (const auto& s : eq.q) r.coordinates.push_back(s.get_name());
  r.velocities = suffixed(r.coordinates, "dot");
  r.inputs = eq.inputs;
  r.header = fmt::format("energy file {}: coordinates q = ({}), inputs u = ({})", o.model, joined(r.coordinates), joined(r.inputs));
  r.q = parse_vector("--q", o.q, r.coordinates);
  r.qd = o.qd.empty() ? Eigen::VectorXd::Zero(r.q.size()) : parse_vector("--qd", o.qd, r.velocities);
  const GiNaC::lst at = eq.point({r.q.data(), r.q.data() + r.q.size()}, {r.qd.data(), r.qd.data() + r.qd.size()});
  const auto value = [&](const std::string& term) {
    const ExMatrix& m = eq.terms.at(term);
    Eigen::MatrixXd out(m.rows, m.cols);
    for (int i = 0; i < m.rows; ++i)
      for (int c = 0; c < m.cols; ++c) out(i, c) = expression_value(m(i, c).subs(at));
    return out;
  };
  r.D = value("D");
  r.C = value("C");
  r.B = value("B");
  r.Cqd = value("Cqd");
  r.G = value("G");
  r.T = value("T")(0, 0);
  r.U = value("U")(0, 0);
  if (!o.qdd.empty()) r.tau = r.D * parse_vector("--qdd", o.qdd, suffixed(r.coordinates, "ddot")) + r.Cqd + r.G;
  if (!o.u.empty()) r.qdd = r.D.llt().solve(r.B * parse_vector("--u", o.u, r.inputs) - r.Cqd - r.G);
  return r;
}

// A model file: the numeric algorithms.
EvalResult eval_model(EvalOptions& o, const ParameterValues& overrides) {
  const std::vector<std::string> contacts = contact_names("--contact", o.contacts, o.model_options);
  const Model model = load_model_for_cli(o.model, o.model_options, overrides);
  EvalResult r;
  r.model = model.name;
  r.coordinates = model.coordinate_name;
  r.velocities = model.velocity_name;
  r.inputs = model.input_name;
  r.has_bodies = true;
  for (int i : model.body_link) r.bodies.push_back(model.link_name[i]);
  r.header = fmt::format("model {}: coordinates q = ({}), bodies {}, inputs u = ({})", model.name.empty() ? o.model : model.name,
                         joined(r.coordinates), joined(r.bodies), joined(r.inputs));
  r.q = parse_vector("--q", o.q, r.coordinates, coordinates_hint(model, o.model_options, false));
  // free joints: the quaternion must be a rotation; a non-unit one is scaled, and said so
  const double off = normalize_configuration(model, r.q);
  if (off > 1e-6) {  // beyond the 7 digits a quaternion is usually written with
    std::cerr << fmt::format("--q: warning: a base quaternion's norm differed from 1 by {:.3g}; normalised\n", off);
  }
  r.qd = o.qd.empty() ? Eigen::VectorXd::Zero(model.nv)
                      : parse_vector("--qd", o.qd, r.velocities, coordinates_hint(model, o.model_options, true));
  std::vector<std::string> accelerations;
  for (const std::string& v : r.velocities) {
    const bool dot = v.size() > 3 && v.compare(v.size() - 3, 3, "dot") == 0;
    accelerations.push_back(dot ? v.substr(0, v.size() - 3) + "ddot" : v + "dot");
  }
  // compute everything before printing anything
  Data data(model);
  compute_velocities(model, data, r.q, r.qd);
  r.P = data.P;
  r.Pdot = data.Pdot;
  r.T = compute_kinetic_energy(model, data, r.q, r.qd);
  r.U = compute_potential_energy(model, data, r.q);
  r.D = compute_mass_matrix(model, data, r.q);
  r.C = compute_coriolis_matrix(model, data, r.q, r.qd);
  r.Cqd = compute_coriolis_vector(model, data, r.q, r.qd);
  r.G = compute_gravity(model, data, r.q);
  r.B = model.input_matrix;
  if (!o.qdd.empty()) {
    r.tau = compute_inverse_dynamics(model, data, r.q, r.qd, parse_vector("--qdd", o.qdd, accelerations));
  }
  const Eigen::VectorXd u = o.u.empty() ? Eigen::VectorXd::Zero(model.nu) : parse_vector("--u", o.u, r.inputs, inputs_hint(model));
  if (!o.u.empty()) r.qdd = compute_forward_dynamics(model, data, r.q, r.qd, u);
  if (o.derivatives) {
    compute_gravity_derivatives(model, data, r.q);
    r.dG_dq = data.dtau_dq;
    compute_coriolis_vector_derivatives(model, data, r.q, r.qd);
    r.dCqd_dq = data.dtau_dq;
    r.dCqd_dv = data.dtau_dv;
    if (!o.qdd.empty()) {
      compute_inverse_dynamics_derivatives(model, data, r.q, r.qd, parse_vector("--qdd", o.qdd, accelerations));
      r.dtau_dq = data.dtau_dq;
      r.dtau_dv = data.dtau_dv;
    }
    if (!o.u.empty()) {
      try {
        compute_forward_dynamics_derivatives(model, data, r.q, r.qd, model.input_matrix * u);
      } catch (const ArgumentError& e) {
        throw InputError({o.model, 0}, e.what());
      }
      r.dqdd_dq = data.dqdd_dq;
      r.dqdd_dv = data.dqdd_dv;
      r.dqdd_du = data.dqdd_dtau * model.input_matrix;
    }
  }
  if (!contacts.empty()) {
    const ContactSet held = contact_set(model, "--contact", contacts);
    try {
      if (o.derivatives) {
        compute_constrained_dynamics_derivatives(model, data, r.q, r.qd, model.input_matrix * u, held);
      } else {
        compute_constrained_dynamics(model, data, r.q, r.qd, u, held);
      }
    } catch (const ArgumentError& e) {
      throw InputError({"--contact", 0}, e.what());
    }
    r.contacts = contacts;
    std::vector<int> rows;
    for (int c = 0; c < model.ncontact; ++c) {
      if (!held.contains(c)) continue;
      for (int k = 0; k < contact_dim(model.contact_type[c]); ++k) {
        rows.push_back(model.contact_row[c] + k);
        r.contact_rows.push_back(model.contact_name[c] + "_" + "xyz"[k]);
      }
    }
    const auto m = static_cast<Eigen::Index>(rows.size());
    r.contact_J.resize(m, model.nv);
    r.contact_Jdqd.resize(m);
    r.contact_force.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      r.contact_J.row(k) = data.contact_J.row(rows[static_cast<std::size_t>(k)]);
      r.contact_Jdqd[k] = data.contact_Jdqd[rows[static_cast<std::size_t>(k)]];
      r.contact_force[k] = data.contact_force[rows[static_cast<std::size_t>(k)]];
    }
    r.constrained_qdd = data.qdd;
    if (o.derivatives) {
      r.constrained_dqdd_dq = data.dqdd_dq;
      r.constrained_dqdd_dv = data.dqdd_dv;
      r.constrained_dqdd_du = data.dqdd_dtau * model.input_matrix;
      r.dlambda_dq.resize(m, model.nv);
      r.dlambda_dv.resize(m, model.nv);
      const Eigen::MatrixXd dlambda_dtau = data.dlambda_dtau * model.input_matrix;
      r.dlambda_du.resize(m, model.nu);
      for (Eigen::Index k = 0; k < m; ++k) {
        const auto row = rows[static_cast<std::size_t>(k)];
        r.dlambda_dq.row(k) = data.dlambda_dq.row(row);
        r.dlambda_dv.row(k) = data.dlambda_dv.row(row);
        r.dlambda_du.row(k) = dlambda_dtau.row(row);
      }
    }
  }
  return r;
}

// Nothing non-finite is printed: an overflow is an error naming the quantity.
void check_finite(const EvalResult& r) {
  for (const auto& [name, value] : std::initializer_list<std::pair<const char*, const Eigen::MatrixXd*>>{
           {"P", &r.P}, {"Pdot", &r.Pdot}, {"D", &r.D}, {"C", &r.C}, {"B", &r.B}}) {
    require_finite(*value, name);
  }
  for (const auto& [name, value] : std::initializer_list<std::pair<const char*, const Eigen::VectorXd*>>{
           {"C qd", &r.Cqd}, {"G", &r.G}, {"tau", &r.tau}, {"qdd", &r.qdd}, {"constrained qdd", &r.constrained_qdd},
           {"contact forces", &r.contact_force}}) {
    require_finite(*value, name);
  }
  require_finite(Eigen::Vector2d(r.T, r.U), "the energy T, U");
  for (const auto& [key, m, what] : derivative_list(r)) require_finite(*m, key);
}

void run_eval(EvalOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  const EvalResult r = is_energy_file(o.model) ? eval_energy(o, overrides) : eval_model(o, overrides);
  check_finite(r);
  print_result(o, r);
}

}  // namespace

Run add_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Evaluate P, Pdot, T, U, D, C, C qd, G, B (and inverse or forward dynamics) at a state");
  sub->add_option("MODEL", options->model, "Model file (.yaml, .urdf) or energy file")->required();
  sub->add_option("--q", options->q,
                  "Coordinates, in the model's order; expressions allowed: \"0.5 sqrt(3)/2 150deg\"")
      ->required();
  sub->add_option("--qd", options->qd, "Velocities (default: zero)");
  sub->add_option("--qdd", options->qdd, "Accelerations: also print tau, the inverse dynamics");
  sub->add_option("--u", options->u, "Inputs: also print qdd, the forward dynamics");
  sub->add_flag("--derivatives", options->derivatives,
                "Also the analytic partials: dG_dq, dCqd_dq, dCqd_dv; with --qdd dtau_dq, dtau_dv; with --u dqdd_dq, "
                "dqdd_dv, dqdd_du (q columns along integrate's tangent directions: nv of them)");
  sub->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--precision", options->precision,
                  "Decimals (text default 4; JSON default full precision)")
      ->check(CLI::Range(0, 17));
  sub->add_option("--set", options->set, "Override parameters for this run: m_leg=6,l_leg=0.9");
  sub->add_option("--contact", options->contacts,
                  "Contacts held: also print their Jacobian, dJ/dt qd, the constrained qdd and the contact forces "
                  "(at --u, else u = 0); foot1, or NAME=LINK[@x,y,z]");
  add_contacts_file_option(sub, options->model_options);
  add_model_options(sub, options->model_options);
  sub->footer(
      "Values are separated by spaces or commas and may be expressions: numbers, pi, "
      "sqrt(3)/2, 150deg.\nExit status 2 on bad input, with one line on stderr saying what and "
      "where.");
  return [options, sub] {
    if (sub->parsed()) run_eval(*options);
  };
}

}  // namespace eom::cli
