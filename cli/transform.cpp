// eom transform: the equations of motion in new coordinates qt = h(q).
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/change_of_coordinates.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/expression_printer.hpp"
#include "eom/symbolic/output.hpp"
#include "output_file.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct TransformOptions {
  std::string model, to, q, qd, format = "text", keep, write, output;
  bool from_new = false;
  std::vector<std::string> set;
  int precision = 4;
  ModelOptions model_options;
};

Eigen::MatrixXd numbers(const GiNaC::matrix& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(m(r, c))).to_double();
  return out;
}

std::string exact(const GiNaC::matrix& m, const ExpressionPrinter& p) {
  std::vector<std::vector<std::string>> rows(m.rows());
  std::size_t width = 0;
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c) {
      rows[r].push_back(p.print(m(r, c)));
      width = std::max(width, rows[r].back().size());
    }
  std::string out;
  for (const auto& row : rows) {
    out += "    ";
    for (const auto& cell : row) out += fmt::format("{:>{}}", cell, width + 2);
    out += "\n";
  }
  return out;
}

nlohmann::json json_matrix(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c) row[static_cast<std::size_t>(c)] = m(r, c);
    rows.push_back(row);
  }
  return rows;
}

void run_transform(const TransformOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  const ModelSpec spec = read_spec_for_cli(o.model, o.model_options, overrides);
  const KeepSymbolic keep = parse_keep(o.keep, &spec);
  const Model model = build_model(spec, overrides);
  std::vector<GiNaC::symbol> old_q;
  for (const std::string& c : model.coordinate_name) old_q.push_back(spec.coordinate_symbols.at(c));
  // parameters in the map: their values, unless kept symbolic
  SymbolTable parameters;
  const std::vector<double> values = parameter_values(spec, overrides);
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const auto& p = spec.parameters[i];
    parameters[p.name] = keep.all || keep.names.count(p.name) ? GiNaC::ex(p.symbol) : GiNaC::ex(TrigPoly::exact(values[i]));
  }
  const CoordinateMap map = parse_coordinate_map(o.to, old_q, parameters);
  std::vector<GiNaC::symbol> order = map.new_q;
  order.insert(order.end(), old_q.begin(), old_q.end());
  const ExpressionPrinter printer(Syntax::kText, order, order.size());
  std::vector<std::string> new_names;
  for (const auto& s : map.new_q) new_names.push_back(s.get_name());

  std::string text = "new coordinates qt = (" + fmt::format("{}", fmt::join(new_names, ", ")) + ")\n";
  for (std::size_t i = 0; i < map.h.size(); ++i) text += "  " + new_names[i] + " = " + printer.print(map.h[i]) + "\n";
  nlohmann::json j;
  j["coordinates"] = new_names;
  j["affine"] = map.affine;
  if (map.affine) {
    // A, not T: T is the kinetic energy everywhere else in eom
    text += "\naffine: qt = A q + d, with\nA =\n" + exact(map.T, printer) + "d =\n";
    for (const GiNaC::ex& e : map.d) text += "    " + printer.print(e) + "\n";
    text += "det A = " + printer.print(map.T.determinant()) + "\nA^-1 =\n" + exact(map.T_inverse, printer);
    text += "inverse map, q = A^-1 (qt - d):\n";
    for (std::size_t i = 0; i < old_q.size(); ++i) text += "  " + old_q[i].get_name() + " = " + printer.print(map.inverse[i]) + "\n";
    text += "velocities: qtdot = A qdot, qdot = A^-1 qtdot\n";
    j["A"] = json_matrix(numbers(map.T));
    j["A_inverse"] = json_matrix(numbers(map.T_inverse));
  } else {
    text += "\nnot affine: J = dq/dqt = (dqt/dq)^-1 at each state\n";
  }

  if (!o.q.empty()) {
    // numbers at a state given in the old coordinates
    std::vector<std::string> velocity_names;
    for (const auto& c : model.coordinate_name) velocity_names.push_back(c + "dot");
    std::vector<std::string> new_velocity_names;
    for (const auto& c : new_names) new_velocity_names.push_back(c + "dot");
    Eigen::VectorXd q = parse_vector("--q", o.q, o.from_new ? new_names : model.coordinate_name);
    Eigen::VectorXd qd = o.qd.empty() ? Eigen::VectorXd::Zero(model.nv) : parse_vector("--qd", o.qd, o.from_new ? new_velocity_names : velocity_names);
    if (o.from_new) {  // the state was given in the new coordinates: map it back
      const Eigen::VectorXd qt = q, qtd = qd;
      old_state(map, qt, qtd, Eigen::VectorXd::Zero(model.nq), q, qd);
      text += "\n" + labelled("q", "the state in the old coordinates", q, o.precision) + labelled("qdot", "its velocities", qd, o.precision);
      j["q"] = std::vector<double>(q.data(), q.data() + q.size());
      j["qdot"] = std::vector<double>(qd.data(), qd.data() + qd.size());
    }
    const TransformedState s = transform_at_state(model, map, q, qd);
    const int p = o.precision;
    if (o.format == "json") {
      j["qt"] = std::vector<double>(s.qt.data(), s.qt.data() + s.qt.size());
      j["qtdot"] = std::vector<double>(s.qtd.data(), s.qtd.data() + s.qtd.size());
      j["D"] = json_matrix(s.D);
      j["C"] = json_matrix(s.C);
      j["Cqd"] = std::vector<double>(s.Cqd.data(), s.Cqd.data() + s.Cqd.size());
      j["G"] = std::vector<double>(s.G.data(), s.G.data() + s.G.size());
      j["B"] = json_matrix(s.B);
      j["T"] = s.T_energy;  // kinetic energy, as in eval
      write_output(o.output, j.dump(2) + "\n");
      return;
    }
    text += "\n" + labelled("qt", "the state in the new coordinates", s.qt, p);
    text += labelled("qtdot", "its velocities", s.qtd, p);
    text += labelled("D", "mass matrix, J^T D J", s.D, p);
    text += labelled("C", "Coriolis matrix, J^T C J + J^T D Jdot", s.C, p);
    text += labelled("Cqd", "C(qt, qtdot) qtdot", s.Cqd, p);
    text += labelled("G", "gravity vector, J^T G", s.G, p);
    text += labelled("B", "input matrix, J^T B", s.B, p);
    text += fmt::format("T = {} J (kinetic energy, the same in both coordinate sets)\n", format_number(s.T_energy, p));
    write_output(o.output, text);
    return;
  }

  // closed forms in the new coordinates (affine maps)
  const SymbolicModel sm = build_symbolic_model(spec, keep, overrides);
  const Equations old = derive_equations(sm, {"T", "U", "D", "C", "Cqd", "G", "B"});
  const Equations eq = transform_equations(old, map);
  if (!o.write.empty()) {
    GiNaC::lst back;
    for (std::size_t i = 0; i < old_q.size(); ++i) back.append(old_q[i] == map.inverse[i]);
    std::vector<std::string> actuated;
    for (const InputSpec& input : spec.inputs) actuated.push_back(printer.print(input.value.subs(parameters.empty() ? GiNaC::lst{} : GiNaC::lst{}).subs(back).expand()));
    write_output(o.write, write_energy_file(eq, actuated, o.model));
  }
  if (o.format == "text") {
    write_output(o.output, text + "\n" + write_text(eq, o.model));
  } else {
    write_output(o.output, write_equations(eq, o.format, o.model));
  }
}

}  // namespace

Run add_transform(CLI::App& app) {
  auto o = std::make_shared<TransformOptions>();
  CLI::App* sub = app.add_subcommand("transform", "The equations of motion in new coordinates qt = h(q)");
  sub->add_option("MODEL", o->model, "Model file")->required();
  sub->add_option("--to", o->to, "New coordinates: \"x, y, th1 = q1 + q3 - pi, th2 = pi - q2 - q3, th3 = q3\"")->required();
  sub->add_option("--q", o->q, "Evaluate at this state (old coordinates); any smooth invertible map");
  sub->add_option("--qd", o->qd, "Velocities at that state (old coordinates)");
  sub->add_flag("--from-new", o->from_new, "--q and --qd are in the new coordinates: also print the old state");
  sub->add_option("--format", o->format, "text, json (and, for closed forms, latex, matlab, cpp, python)")
      ->check(CLI::IsMember({"text", "json", "latex", "matlab", "cpp", "python"}));
  sub->add_option("--precision", o->precision, "Decimals at a state (default 4)")->check(CLI::Range(0, 17));
  sub->add_option("--keep-symbolic", o->keep, "Parameters left as symbols: m_leg,l_leg or all");
  sub->add_option("--write", o->write, "Write the transformed system as an energy file (affine maps)");
  sub->add_option("-o,--output", o->output, "Write the printout to this file");
  sub->add_option("--set", o->set, "Override parameter values");
  add_exact_options(sub, o->model_options);
  sub->footer("Closed forms (no --q) need an affine map qt = A q + d, which eom recognises and inverts.\n"
              "D~ = J^T D J, C~ = J^T C J + J^T D Jdot, G~ = J^T G, B~ = J^T B with J = dq/dqt.");
  return [o, sub] {
    if (sub->parsed()) run_transform(*o);
  };
}

}  // namespace eom::cli
