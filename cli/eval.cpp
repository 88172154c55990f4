// eom eval: every numeric term of the equations of motion at one state.
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/eom.hpp"
#include "eom/io/expression.hpp"
#include "eom/symbolic/lagrange.hpp"
#include <Eigen/Cholesky>
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct EvalOptions {
  std::string model;
  std::string q, qd, qdd, u;
  std::string format = "text";
  int precision = -1;  // -1: 4 decimals in text, full precision in JSON
  std::vector<std::string> set;
};

// JSON numbers, rounded to `precision` decimals when one is asked for.
double rounded(double x, int precision) {
  if (precision < 0) return x;
  const double scale = std::pow(10.0, precision);
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

nlohmann::json json_matrix(const Eigen::MatrixXd& m, int precision) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(rounded(m(r, c), precision));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json json_vector(const Eigen::VectorXd& v, int precision) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(rounded(v[k], precision));
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

// An energy file: the closed forms of the energy route, evaluated.
void run_eval_energy(const EvalOptions& o, const ParameterValues& overrides) {
  const EnergySpec spec = read_energy_yaml(o.model);
  const Equations eq = lagrange_equations(spec, {}, overrides);
  std::vector<std::string> names, velocity_names;
  for (const auto& s : eq.q) names.push_back(s.get_name());
  for (const auto& s : eq.qd) velocity_names.push_back(s.get_name());
  const Eigen::VectorXd q = parse_vector("--q", o.q, names);
  const Eigen::VectorXd qd = o.qd.empty() ? Eigen::VectorXd::Zero(q.size()) : parse_vector("--qd", o.qd, velocity_names);
  const GiNaC::lst at = eq.point({q.data(), q.data() + q.size()}, {qd.data(), qd.data() + qd.size()});
  const auto value = [&](const ExMatrix& m) {
    Eigen::MatrixXd out(m.rows, m.cols);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c) out(r, c) = expression_value(m(r, c).subs(at));
    return out;
  };
  const Eigen::MatrixXd D = value(eq.terms.at("D")), C = value(eq.terms.at("C")), B = value(eq.terms.at("B"));
  const Eigen::VectorXd Cqd = value(eq.terms.at("Cqd")), G = value(eq.terms.at("G"));
  const double T = value(eq.terms.at("T"))(0, 0), U = value(eq.terms.at("U"))(0, 0);
  Eigen::VectorXd tau, qdd;
  if (!o.qdd.empty()) {
    std::vector<std::string> n;
    for (const auto& c : names) n.push_back(c + "ddot");
    tau = D * parse_vector("--qdd", o.qdd, n) + Cqd + G;
  }
  if (!o.u.empty()) qdd = D.llt().solve(B * parse_vector("--u", o.u, eq.inputs) - Cqd - G);
  if (o.format == "json") {
    const int p = o.precision;
    nlohmann::json out;
    out["model"] = eq.name;
    out["coordinates"] = names;
    out["velocities"] = velocity_names;
    out["inputs"] = eq.inputs;
    out["q"] = json_vector(q, p);
    out["qd"] = json_vector(qd, p);
    out["T"] = rounded(T, p);
    out["U"] = rounded(U, p);
    out["D"] = json_matrix(D, p);
    out["C"] = json_matrix(C, p);
    out["Cqd"] = json_vector(Cqd, p);
    out["G"] = json_vector(G, p);
    out["B"] = json_matrix(B, p);
    if (tau.size() > 0) out["tau"] = json_vector(tau, p);
    if (qdd.size() > 0) out["qdd"] = json_vector(qdd, p);
    std::cout << out.dump(2) << "\n";
    return;
  }
  const int p = o.precision < 0 ? 4 : o.precision;
  std::string text = fmt::format("energy file {}: coordinates q = ({})\n\n", o.model, joined(names));
  text += fmt::format("T = {} J (kinetic energy)\nU = {} J (potential energy)\n\n", format_number(T, p), format_number(U, p));
  text += labelled("D", "mass matrix", D, p) + labelled("C", "Coriolis matrix, Christoffel symbols", C, p) +
          labelled("Cqd", "C(q, qd) qd", Cqd, p) + labelled("G", "gravity vector", G, p) + labelled("B", "input matrix", B, p);
  if (tau.size() > 0) text += labelled("tau", "inverse dynamics D qdd + C qd + G", tau, p);
  if (qdd.size() > 0) text += labelled("qdd", "forward dynamics D^-1 (B u - C qd - G)", qdd, p);
  std::cout << text;
}

void run_eval(const EvalOptions& o) {
  ParameterValues overrides;
  for (const std::string& s : o.set) {
    for (const auto& [name, value] : parse_assignments(s)) overrides[name] = value;
  }
  if (is_energy_file(o.model)) {
    run_eval_energy(o, overrides);
    return;
  }
  const Model model = load_model(o.model, overrides);
  std::vector<std::string> velocity_names;
  for (const auto& c : model.coordinate_name) velocity_names.push_back(c + "dot");

  const Eigen::VectorXd q = parse_vector("--q", o.q, model.coordinate_name);
  const Eigen::VectorXd qd = o.qd.empty() ? Eigen::VectorXd::Zero(model.nv)
                                          : parse_vector("--qd", o.qd, velocity_names);

  // compute everything before printing anything
  Data data(model);
  compute_velocities(model, data, q, qd);
  const Eigen::MatrixXd P = data.P, Pdot = data.Pdot;
  const double T = compute_kinetic_energy(model, data, q, qd);
  const double U = compute_potential_energy(model, data, q);
  const Eigen::MatrixXd D = compute_mass_matrix(model, data, q);
  const Eigen::MatrixXd C = compute_coriolis_matrix(model, data, q, qd);
  const Eigen::VectorXd Cqd = compute_coriolis_vector(model, data, q, qd);
  const Eigen::VectorXd G = compute_gravity(model, data, q);
  const Eigen::MatrixXd& B = model.input_matrix;
  Eigen::VectorXd tau, qdd;
  if (!o.qdd.empty()) {
    std::vector<std::string> names;
    for (const auto& c : model.coordinate_name) names.push_back(c + "ddot");
    tau = compute_inverse_dynamics(model, data, q, qd, parse_vector("--qdd", o.qdd, names));
  }
  if (!o.u.empty()) {
    qdd = compute_forward_dynamics(model, data, q, qd, parse_vector("--u", o.u, model.input_name));
  }
  std::vector<std::string> bodies;
  for (int i : model.body_link) bodies.push_back(model.link_name[i]);

  if (o.format == "json") {
    const int p = o.precision;
    nlohmann::json out;
    out["model"] = model.name;
    out["coordinates"] = model.coordinate_name;
    out["velocities"] = velocity_names;
    out["bodies"] = bodies;
    out["inputs"] = model.input_name;
    out["q"] = json_vector(q, p);
    out["qd"] = json_vector(qd, p);
    out["P"] = json_matrix(P, p);
    out["Pdot"] = json_matrix(Pdot, p);
    out["T"] = rounded(T, p);
    out["U"] = rounded(U, p);
    out["D"] = json_matrix(D, p);
    out["C"] = json_matrix(C, p);
    out["Cqd"] = json_vector(Cqd, p);
    out["G"] = json_vector(G, p);
    out["B"] = json_matrix(B, p);
    if (tau.size() > 0) out["tau"] = json_vector(tau, p);
    if (qdd.size() > 0) out["qdd"] = json_vector(qdd, p);
    std::cout << out.dump(2) << "\n";
    return;
  }

  const int p = o.precision < 0 ? 4 : o.precision;
  std::string text = fmt::format("model {}: coordinates q = ({}), bodies {}, inputs u = ({})\n\n",
                                 model.name.empty() ? o.model : model.name,
                                 joined(model.coordinate_name), joined(bodies),
                                 joined(model.input_name));
  const std::string columns = "columns " + joined(bodies);
  text += labelled("P", "centre of mass of each body, m; " + columns, P, p);
  text += labelled("Pdot", "velocity of each centre of mass, m/s; " + columns, Pdot, p);
  text += fmt::format("T = {} J (kinetic energy)\n", format_number(T, p));
  text += fmt::format("U = {} J (potential energy)\n\n", format_number(U, p));
  text += labelled("D", "mass matrix", D, p);
  text += labelled("C", "Coriolis matrix, Christoffel symbols", C, p);
  text += labelled("Cqd", "C(q, qd) qd", Cqd, p);
  text += labelled("G", "gravity vector", G, p);
  text += labelled("B", "input matrix; columns " + joined(model.input_name), B, p);
  if (tau.size() > 0) text += labelled("tau", "inverse dynamics D qdd + C qd + G", tau, p);
  if (qdd.size() > 0) text += labelled("qdd", "forward dynamics D^-1 (B u - C qd - G)", qdd, p);
  std::cout << text;
}

}  // namespace

Run add_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Evaluate P, Pdot, T, U, D, C, C qd, G, B (and inverse or forward dynamics) at a state");
  sub->add_option("MODEL", options->model, "Model file (.yaml)")->required();
  sub->add_option("--q", options->q,
                  "Coordinates, in the model's order; expressions allowed: \"0.5 sqrt(3)/2 150deg\"")
      ->required();
  sub->add_option("--qd", options->qd, "Velocities (default: zero)");
  sub->add_option("--qdd", options->qdd, "Accelerations: also print tau, the inverse dynamics");
  sub->add_option("--u", options->u, "Inputs: also print qdd, the forward dynamics");
  sub->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--precision", options->precision,
                  "Decimals (text default 4; JSON default full precision)")
      ->check(CLI::Range(0, 17));
  sub->add_option("--set", options->set, "Override parameters for this run: m_leg=6,l_leg=0.9");
  sub->footer(
      "Values are separated by spaces or commas and may be expressions: numbers, pi, "
      "sqrt(3)/2, 150deg.\nExit status 2 on bad input, with one line on stderr saying what and "
      "where.");
  return [options, sub] {
    if (sub->parsed()) run_eval(*options);
  };
}

}  // namespace eom::cli
