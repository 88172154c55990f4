// eom info: what a model file describes: coordinates, bodies, mass, warnings.
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/model/lump_fixed_links.hpp"
#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {

Run add_info(CLI::App& app) {
  struct Options {
    std::string model, format = "text";
    ModelOptions model_options;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a model: coordinates, velocities, bodies, total mass, warnings");
  sub->add_option("MODEL", o->model, "Model file (.yaml or .urdf)")->required();
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  add_contacts_file_option(sub, o->model_options);
  add_model_options(sub, o->model_options);
  return [o, sub] {
    if (!sub->parsed()) return;
    std::vector<std::string> warnings;
    const Model model = load_model_for_cli(o->model, o->model_options, {}, &warnings);
    const std::vector<std::string>& velocities = model.velocity_name;
    std::vector<std::string> bodies;
    for (int i : model.body_link) bodies.push_back(model.link_name[static_cast<std::size_t>(i)]);
    // each relabelled coordinate's new value, as the file would write it
    std::vector<std::pair<std::string, std::string>> relabel;
    if (!model.relabel.empty()) {
      for (int r = 0; r < model.nq; ++r) {
        const auto row = model.relabel.A.row(r);
        if (row.isApprox(Eigen::RowVectorXd::Unit(model.nq, r), 0) && model.relabel.b[r] == 0) continue;
        std::string value;
        for (int c = 0; c < model.nq; ++c) {
          const double a = row[c];
          if (a == 0) continue;
          const std::string sign = a < 0 ? (value.empty() ? "-" : " - ") : (value.empty() ? "" : " + ");
          value += sign + (std::abs(a) == 1 ? "" : fmt::format("{:g}*", std::abs(a))) + model.coordinate_name[c];
        }
        if (model.relabel.b[r] != 0) value += fmt::format(" {} {:g}", model.relabel.b[r] < 0 ? "-" : "+", std::abs(model.relabel.b[r]));
        relabel.emplace_back(model.coordinate_name[r], value.empty() ? "0" : value);
      }
    }
    if (o->format == "json") {
      nlohmann::ordered_json j;
      j["model"] = model.name;
      j["nq"] = model.nq;
      j["nv"] = model.nv;
      j["nu"] = model.nu;
      j["nlink"] = model.nlink;
      j["nlink_lumped"] = lump_fixed_links(model).nlink;  // what eom.load_model and hybrid files keep
      j["coordinates"] = model.coordinate_name;
      j["velocities"] = velocities;
      j["bodies"] = bodies;
      j["links"] = model.link_name;
      j["inputs"] = model.input_name;
      j["total_mass"] = model.total_mass();
      // joint limits by coordinate (null: none), as the file gives them
      const auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
      nlohmann::ordered_json limits;
      for (int i = 0; i < model.nlink; ++i) {
        if (model.joint_type[i] != JointType::kRevolute && model.joint_type[i] != JointType::kPrismatic) continue;
        const int k = model.joint_q_index[i], v = model.joint_v_index[i];
        limits[model.coordinate_name[k]] = {{"lower", finite(model.position_lower[k])}, {"upper", finite(model.position_upper[k])},
                                            {"velocity", finite(model.velocity_limit[v])}, {"effort", finite(model.effort_limit[v])}};
      }
      j["limits"] = limits;
      nlohmann::ordered_json contacts = nlohmann::json::array();
      for (int c = 0; c < model.ncontact; ++c) {
        const Eigen::Vector3d& p = model.contact_point[c];
        contacts.push_back({{"name", model.contact_name[c]}, {"link", model.link_name[model.contact_link[c]]},
                            {"type", contact_type_name(model.contact_type[c])}, {"point", {p.x(), p.y(), p.z()}}});
      }
      j["contacts"] = contacts;
      if (model.relabel.empty()) {
        j["relabel"] = nullptr;
      } else {
        nlohmann::ordered_json map;
        for (const auto& [name, value] : relabel) map[name] = value;
        nlohmann::json A = nlohmann::json::array();
        for (int r = 0; r < model.nq; ++r) {
          std::vector<double> row;
          for (int c = 0; c < model.nq; ++c) row.push_back(model.relabel.A(r, c));
          A.push_back(row);
        }
        j["relabel"] = {{"map", map}, {"A", A},
                        {"b", std::vector<double>(model.relabel.b.data(), model.relabel.b.data() + model.relabel.b.size())}};
      }
      j["warnings"] = warnings;
      write_output("", j.dump(2) + "\n");
      return;
    }
    for (const std::string& w : warnings) std::cerr << w << "\n";
    std::string text = fmt::format("model {} ({})\n", model.name, o->model);
    text += fmt::format("  {} coordinates (nq): {}\n", model.nq, fmt::join(model.coordinate_name, " "));
    text += fmt::format("  {} velocities (nv): {}\n", model.nv, fmt::join(velocities, " "));
    text += fmt::format("  {} links, {} with mass: {}\n", model.nlink, bodies.size(), fmt::join(bodies, " "));
    text += fmt::format("  {} inputs: {}\n", model.nu, fmt::join(model.input_name, " "));
    text += fmt::format("  total mass {:.6g} kg, gravity ({:g}, {:g}, {:g}) m/s^2\n", model.total_mass(), model.gravity[0], model.gravity[1], model.gravity[2]);
    if (const int lumped = lump_fixed_links(model).nlink; lumped != model.nlink) {
      text += fmt::format("  {} links move apart after lumping the fixed ones (as eom.load_model and hybrid files read the file; same dynamics)\n", lumped);
    }
    // joint limits, one line a limited joint (URDF's <limit>, model files' limits:)
    std::string limit_text;
    int limited = 0;
    const auto show = [](double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string("-"); };
    for (int i = 0; i < model.nlink; ++i) {
      if (model.joint_type[i] != JointType::kRevolute && model.joint_type[i] != JointType::kPrismatic) continue;
      const int k = model.joint_q_index[i], v = model.joint_v_index[i];
      if (!std::isfinite(model.position_lower[k]) && !std::isfinite(model.position_upper[k]) && !std::isfinite(model.velocity_limit[v]) &&
          !std::isfinite(model.effort_limit[v])) {
        continue;
      }
      ++limited;
      const bool prismatic = model.joint_type[i] == JointType::kPrismatic;
      limit_text += fmt::format("    {:<16} {:>10} {:>10} {:>10} {:>10}  ({})\n", model.coordinate_name[k], show(model.position_lower[k]),
                                show(model.position_upper[k]), show(model.velocity_limit[v]), show(model.effort_limit[v]),
                                prismatic ? "m, m/s, N" : "rad, rad/s, N m");
    }
    if (limited == 0) {
      text += "  no joint limits\n";
    } else {
      text += fmt::format("  joint limits ({} joints; simulate and gait check them):\n    {:<16} {:>10} {:>10} {:>10} {:>10}\n{}", limited, "coordinate",
                          "lower", "upper", "velocity", "effort", limit_text);
    }
    if (model.ncontact > 0) {
      std::vector<std::string> contacts;
      for (int c = 0; c < model.ncontact; ++c) {
        contacts.push_back(fmt::format("{} ({} on {})", model.contact_name[c], contact_type_name(model.contact_type[c]),
                                       model.link_name[model.contact_link[c]]));
      }
      text += fmt::format("  {} contacts: {}\n", model.ncontact, fmt::join(contacts, ", "));
    }
    if (!relabel.empty()) {
      std::vector<std::string> items;
      for (const auto& [name, value] : relabel) items.push_back(name + " <- " + value);
      text += fmt::format("  relabel: {}\n", fmt::join(items, ", "));
    }
    if (!warnings.empty()) text += fmt::format("  {} warnings (on stderr)\n", warnings.size());
    write_output("", text);
  };
}

}  // namespace eom::cli
