// eom jacobian: the Jacobians Jv (linear velocity of a body's centre of mass)
// and Jw (its angular velocity), symbolic or at a state, in a chosen frame.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/algorithm/jacobian.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/expression_printer.hpp"
#include "output_file.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct JacobianOptions {
  std::string model, body, frame = "world", q, format = "text", keep, point = "com";
  std::vector<std::string> set;
  ModelOptions model_options;
  double budget = kDefaultBudget;
};

int link_of(const std::vector<std::string>& names, const std::string& name, const std::string& option,
            const std::string& file) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  throw InputError({option, 0}, "no link '" + name + "' in " + file + did_you_mean(name, names));
}

void run_jacobian(const JacobianOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  // numbers at a state come from the file's values as written; closed forms
  // from its exact numbers (right angles snapped)
  const ModelSpec spec = o.q.empty() ? read_spec_for_cli(o.model, o.model_options, overrides) : ModelSpec{};
  const Model model = o.q.empty() ? build_model(spec, overrides) : load_model_for_cli(o.model, o.model_options, overrides);
  const int link = link_of(model.link_name, o.body, "--body", o.model);
  const int frame = o.frame == "world" ? -1 : link_of(model.link_name, o.frame, "--frame", o.model);
  const bool origin = o.point == "origin";
  const std::string what = origin ? "origin of link '" + o.body + "'" : "centre of mass of '" + o.body + "'";
  const std::string in = o.frame == "world" ? "world frame" : "frame of '" + o.frame + "'";

  if (!o.q.empty()) {
    // numbers at a state
    Eigen::VectorXd q = parse_vector("--q", o.q, model.coordinate_name, coordinates_hint(model, o.model_options, false));
    normalize_configuration(model, q);
    Data data(model);
    Eigen::MatrixXd J = origin ? compute_link_jacobian(model, data, q, link) : compute_com_jacobian(model, data, q, link);
    if (frame >= 0) {
      compute_forward_kinematics(model, data, q);
      const Eigen::Matrix3d R = data.link_R_WL[frame].transpose();
      J.topRows<3>() = R * J.topRows<3>();
      J.bottomRows<3>() = R * J.bottomRows<3>();
    }
    if (o.format == "json") {
      nlohmann::json j;
      j["model"] = model.name;
      j["body"] = o.body;
      j["frame"] = o.frame;
      j["point"] = o.point;
      j["q"] = std::vector<double>(q.data(), q.data() + q.size());
      j["coordinates"] = model.coordinate_name;
      j["velocities"] = model.velocity_name;  // the columns
      j["Jv"] = nlohmann::json::array();
      j["Jw"] = nlohmann::json::array();
      for (int r = 0; r < 3; ++r) {
        j["Jv"].push_back(std::vector<double>(model.nv));
        j["Jw"].push_back(std::vector<double>(model.nv));
        for (int c = 0; c < model.nv; ++c) {
          j["Jv"][r][c] = J(r, c);
          j["Jw"][r][c] = J(r + 3, c);
        }
      }
      write_output("", j.dump(2) + "\n");
      return;
    }
    write_output("", labelled("Jv", "linear velocity of the " + what + ", " + in, J.topRows<3>(), 4) +
                         labelled("Jw", "angular velocity of '" + o.body + "', " + in, J.bottomRows<3>(), 4));
    return;
  }

  // closed forms
  const SymbolicModel sm = build_symbolic_model(spec, parse_keep(o.keep, &spec), overrides);
  Equations eq;
  within_budget(o.budget, {o.model, 0}, "the Jacobian of '" + o.body + "'",
                "evaluate it at a state with --q (or use eom codegen for code)",
                [&] { eq = derive_jacobian(sm, link, !origin, frame); });
  std::vector<GiNaC::symbol> order = sm.q;
  for (const auto& p : sm.parameters) order.push_back(p.symbol);
  ExpressionPrinter printer(o.format == "json" ? Syntax::kSympy : Syntax::kText, order, sm.q.size());
  printer.print_decimals(o.format != "json" && eq.decimal_numbers);
  nlohmann::json j;
  j["model"] = sm.model.name;
  j["body"] = o.body;
  j["frame"] = o.frame;
  j["point"] = o.point;
  j["coordinates"] = sm.model.coordinate_name;
  std::string text = fmt::format("Jacobians of the {}, {}, q = ({})\n", what, in,
                                 [&] {
                                   std::string s;
                                   for (const auto& c : sm.model.coordinate_name) s += (s.empty() ? "" : ", ") + c;
                                   return s;
                                 }());
  for (const auto& [name, first] : {std::pair<std::string, int>{"Jv", 0}, {"Jw", 3}}) {
    const AngleScope scope(*sm.angles);
    text += "\n" + name + (first == 0 ? " (linear velocity)" : " (angular velocity)") + "\n";
    j[name] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
      std::vector<std::string> row;
      for (int c = 0; c < sm.model.nv; ++c) {
        row.push_back(printer.print(eq.terms.at(name)(r, c)));
        text += fmt::format("{}[{},{}] = {}\n", name, r + 1, c + 1, row.back());
      }
      j[name].push_back(row);
    }
  }
  write_output("", o.format == "json" ? j.dump(2) + "\n" : text);
}

}  // namespace

Run add_jacobian(CLI::App& app) {
  auto o = std::make_shared<JacobianOptions>();
  CLI::App* sub = app.add_subcommand("jacobian", "Jv and Jw of a body's centre of mass (closed form, or at --q)");
  sub->add_option("MODEL", o->model, "Model file")->required();
  sub->add_option("--body", o->body, "The link")->required();
  sub->add_option("--frame", o->frame, "Express in this link's frame (default: world)");
  sub->add_option("--point", o->point, "com (default) or origin (the link frame's origin)")->check(CLI::IsMember({"com", "origin"}));
  sub->add_option("--q", o->q, "Evaluate at these coordinates (default: closed form)");
  sub->add_option("--keep-symbolic", o->keep, "Parameters left as symbols (closed form): m1,L1 or all");
  sub->add_option("--set", o->set, "Override parameter values");
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  add_model_options(sub, o->model_options);
  add_exact_options(sub, o->model_options);
  add_budget_option(sub, o->budget);
  return [o, sub] {
    if (sub->parsed()) run_jacobian(*o);
  };
}

}  // namespace eom::cli
