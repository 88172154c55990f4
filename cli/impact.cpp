// eom impact: the velocity jump when contacts strike (the impact map), the
// energy it takes, where every contact goes next, and whether the rigid
// impact's assumptions hold; optionally followed by the relabelling.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "output_file.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct ImpactCliOptions {
  std::string model;
  std::vector<std::string> contact, hold, release;
  std::string q, qd;
  bool relabel = false;
  bool derivatives = false;
  double mu = -1;  // < 0: no friction check
  double restitution = 0;
  std::string format = "text";
  std::string output;
  int precision = 4;
  std::vector<std::string> set;
  ModelOptions model_options;
};

std::vector<double> values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

std::string numbers(const Eigen::VectorXd& v, int precision) {
  std::string out;
  for (Eigen::Index k = 0; k < v.size(); ++k) out += (k > 0 ? ", " : "") + format_number(v[k], precision);
  return out;
}

const char* axis_name(int r) { return r == 0 ? "x" : r == 1 ? "y" : "z"; }

void run_impact(ImpactCliOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  const std::vector<std::string> arriving = contact_names("--contact", o.contact, o.model_options);
  const std::vector<std::string> holding = contact_names("--hold", o.hold, o.model_options);
  const std::vector<std::string> released = contact_names("--release", o.release, o.model_options);
  if (arriving.empty()) throw InputError({"--contact", 0}, "name the contact that strikes");
  if (!(o.restitution >= 0 && o.restitution <= 1)) {
    throw InputError({"--restitution", 0}, fmt::format("must be in [0, 1], got {}", o.restitution));
  }
  const Model model = load_model_for_cli(o.model, o.model_options, overrides);
  const ContactSet arrive = contact_set(model, "--contact", arriving), hold = contact_set(model, "--hold", holding),
                   release = contact_set(model, "--release", released);
  for (const auto& [a, b, what] : {std::tuple{arrive, hold, "--contact and --hold"}, {arrive, release, "--contact and --release"},
                                   {hold, release, "--hold and --release"}}) {
    if (!(a & b).empty()) {
      for (int c = 0; c < model.ncontact; ++c) {
        if ((a & b).contains(c)) throw InputError({"--release", 0}, fmt::format("contact '{}' is in both {}", model.contact_name[c], what));
      }
    }
  }
  if (o.relabel && model.relabel.empty()) {
    throw InputError({"--relabel", 0}, "model '" + model.name + "' has no relabel map (add 'relabel:' to the model file or a --contacts file)");
  }
  Eigen::VectorXd q = parse_vector("--q", o.q, model.coordinate_name, coordinates_hint(model, o.model_options, false));
  normalize_configuration(model, q);
  const Eigen::VectorXd qd = parse_vector("--qd", o.qd, model.velocity_name, coordinates_hint(model, o.model_options, true));

  const ContactSet closed = arrive | hold;
  Data data(model);
  try {
    compute_reset(model, data, q, qd, closed, {o.restitution});
  } catch (const ArgumentError& e) {
    throw InputError({"--contact", 0}, e.what());
  }
  const double T_minus = compute_kinetic_energy(model, data, q, qd);
  const double T_plus = compute_kinetic_energy(model, data, q, data.qd_plus);
  require_finite(data.qd_plus, "qd+");
  const std::vector<std::string> problems = check_impact(model, data, closed, release, o.mu);
  const Vec3<double> n = ground_normal(model);

  // per contact: its role, impulse and velocities
  nlohmann::ordered_json contacts = nlohmann::json::array();
  std::ostringstream text;
  const int p = o.precision;
  text << fmt::format("impact of {} ({}): {} strike{}{}{}\n\n", model.name, o.model, fmt::join(arriving, ", "),
                      arriving.size() == 1 ? "s" : "", holding.empty() ? "" : ", " + fmt::format("{}", fmt::join(holding, ", ")) + " held",
                      released.empty() ? "" : ", " + fmt::format("{}", fmt::join(released, ", ")) + " released");
  write_labelled(text, "qd-", "velocity before the impact", qd, p);
  write_labelled(text, "qd+", "velocity after the impact", data.qd_plus, p);
  const double lost = T_minus - T_plus;
  text << fmt::format("kinetic energy: {} J before, {} J after, {} J lost ({}%)\n\n", format_number(T_minus, p),
                      format_number(T_plus, p), format_number(lost, p),
                      format_number(T_minus > 0 ? 100 * lost / T_minus : 0.0, 1));
  text << fmt::format("contacts (rows along world {}; ground normal ({}, {}, {})):\n", "x y z", format_number(n.x(), 3),
                      format_number(n.y(), 3), format_number(n.z(), 3));
  for (int c = 0; c < model.ncontact; ++c) {
    const std::string role = arrive.contains(c) ? "strikes" : hold.contains(c) ? "held" : release.contains(c) ? "released" : "free";
    const int dim = contact_dim(model.contact_type[c]);
    const int row = model.contact_row[c];
    nlohmann::ordered_json j;
    j["name"] = model.contact_name[c];
    j["role"] = role;
    j["link"] = model.link_name[model.contact_link[c]];
    j["type"] = contact_type_name(model.contact_type[c]);
    std::vector<std::string> axes;
    for (int r = 0; r < dim; ++r) axes.push_back(axis_name(r));
    j["axes"] = axes;
    j["position"] = values(data.contact_p_W.col(c).head(dim));
    j["velocity_before"] = values(data.contact_v_W.col(c).head(dim));
    j["velocity_after"] = values(data.contact_v_plus.segment(row, dim));
    const NormalSplit v = split_normal(model, c, data.contact_v_plus, n);
    j["normal_velocity_after"] = v.normal;
    std::string line = fmt::format("  {} ({}): velocity after ({}) m/s", model.contact_name[c], role,
                                   numbers(data.contact_v_plus.segment(row, dim), p));
    if (release.contains(c)) line += fmt::format(", lift-off (normal) {} m/s", format_number(v.normal, p));
    if (closed.contains(c)) {
      const NormalSplit s = split_normal(model, c, data.contact_impulse, n);
      j["impulse"] = values(data.contact_impulse.segment(row, dim));
      j["normal_impulse"] = s.normal;
      j["tangential_impulse"] = s.tangential;
      j["tangential_normal_ratio"] = s.normal > 0 ? nlohmann::json(s.tangential / s.normal) : nlohmann::json(nullptr);
      line += fmt::format("; impulse ({}) N s, normal {}, tangential/normal {}",
                          numbers(data.contact_impulse.segment(row, dim), p),
                          format_number(s.normal, p), s.normal > 0 ? format_number(s.tangential / s.normal, p) : "-");
    }
    text << line << "\n";
    contacts.push_back(j);
  }
  text << "\n";
  nlohmann::ordered_json out;
  out["model"] = model.name;
  out["coordinates"] = model.coordinate_name;
  out["velocities"] = model.velocity_name;
  out["q"] = values(q);
  out["qd_minus"] = values(qd);
  out["qd_plus"] = values(data.qd_plus);
  out["restitution"] = o.restitution;
  out["kinetic_energy"] = {{"before", T_minus}, {"after", T_plus}, {"lost", lost}};
  out["contacts"] = contacts;
  if (o.relabel) {
    // where each contact is, and how it moves, in the relabelled state
    Data after(model);
    compute_contact_kinematics(model, after, data.reset_q, data.reset_qd);
    nlohmann::ordered_json relabelled_contacts = nlohmann::json::array();
    write_labelled(text, "q_relabelled", "configuration once the legs swap roles", data.reset_q, p);
    write_labelled(text, "qd_relabelled", "velocity after the impact and the relabelling", data.reset_qd, p);
    text << "contacts after relabelling:\n";
    for (int c = 0; c < model.ncontact; ++c) {
      const int dim = contact_dim(model.contact_type[c]);
      relabelled_contacts.push_back({{"name", model.contact_name[c]},
                                     {"position", values(after.contact_p_W.col(c).head(dim))},
                                     {"velocity", values(after.contact_v_W.col(c).head(dim))}});
      text << fmt::format("  {} at ({}) m, velocity ({}) m/s\n", model.contact_name[c], numbers(after.contact_p_W.col(c).head(dim), p),
                          numbers(after.contact_v_W.col(c).head(dim), p));
    }
    out["relabelled"] = {{"q", values(data.reset_q)}, {"qd", values(data.reset_qd)}, {"contacts", relabelled_contacts}};
  }
  if (o.derivatives) {
    // the map's partials (docs/conventions.md#derivatives), from a workspace of their own
    Data partials(model);
    compute_impact_derivatives(model, partials, q, qd, closed, {o.restitution});
    const auto rows = [](const Eigen::MatrixXd& m) {
      nlohmann::json table = nlohmann::json::array();
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        table.push_back(std::vector<double>(m.cols()));
        for (Eigen::Index c = 0; c < m.cols(); ++c) table.back()[static_cast<std::size_t>(c)] = m(r, c);
      }
      return table;
    };
    require_finite(partials.dqd_plus_dq, "dqd_plus_dq");
    out["dqd_plus_dq"] = rows(partials.dqd_plus_dq);
    out["dqd_plus_dqd_minus"] = rows(partials.dqd_plus_dqd_minus);
    write_labelled(text, "dqd_plus_dq", "d qd+ / d q; columns: q's tangent directions, in velocity order",
                   partials.dqd_plus_dq, p);
    write_labelled(text, "dqd_plus_dqd_minus", "d qd+ / d qd-; columns: velocities", partials.dqd_plus_dqd_minus, p);
    text << "\n";
  }
  out["warnings"] = problems;
  for (const std::string& w : problems) report_after_commit("eom impact: warning: " + w);
  write_output(o.output, o.format == "json" ? out.dump(2) + "\n" : text.str());
}

}  // namespace

Run add_impact(CLI::App& app) {
  auto o = std::make_shared<ImpactCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "impact", "The rigid impact map: velocity after contacts strike, impulses, energy lost, lift-off, assumption checks");
  sub->add_option("MODEL", o->model, "Model file (.yaml, .urdf)")->required();
  sub->add_option("--contact", o->contact,
                  "Contacts that strike (held after the impact): foot2, or on URDF robots NAME=LINK[@x,y,z] "
                  "(a point on a link or frame)")
      ->required();
  sub->add_option("--hold", o->hold, "Contacts on the ground before and after (stay held)");
  sub->add_option("--release", o->release, "Contacts that leave the ground at the impact (checked to lift off)");
  sub->add_option("--q", o->q, "Configuration at the impact")->required();
  sub->add_option("--qd", o->qd, "Velocity just before the impact")->required();
  sub->add_flag("--relabel", o->relabel, "Then apply the model's relabel map (the legs swap roles)");
  sub->add_flag("--derivatives", o->derivatives,
                "Also the impact map's analytic partials dqd_plus_dq (along q's tangent directions) and "
                "dqd_plus_dqd_minus");
  sub->add_option("--mu", o->mu, "Friction coefficient: warn when an impulse leaves the friction cone")
      ->check(non_negative_number());
  sub->add_option("--restitution", o->restitution, "Restitution e in [0, 1] (default 0: plastic impact)");
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--precision", o->precision, "Decimals in text (default 4)")->check(CLI::Range(0, 17));
  sub->add_option("-o,--output", o->output, "Write to this file instead of stdout (whole or not at all)");
  sub->add_option("--set", o->set, "Override parameters: m_leg=6");
  add_contacts_file_option(sub, o->model_options);
  add_model_options(sub, o->model_options);
  sub->footer(
      "Solves [D -J^T; J 0] [qd+; Lambda] = [D qd-; -e J qd-] for the contacts held after the impact.\n"
      "Warnings (stderr, and 'warnings' in JSON) when the released foot would move into the ground, an\n"
      "impulse leaves the friction cone, or a normal impulse is negative. Exit status 2 on bad input.");
  return [o, sub] {
    if (sub->parsed()) run_impact(*o);
  };
}

}  // namespace eom::cli
