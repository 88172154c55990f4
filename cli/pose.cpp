// eom pose: where a link's frame (or its centre-of-mass frame) is, as the
// homogeneous transform 0_T_F, in closed form or at a configuration.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "eom/files/load_model.hpp"
#include "eom/model/data.hpp"
#include "eom/symbolic/derive.hpp"
#include "output_file.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct PoseOptions {
  std::string model;
  std::vector<std::string> frames;
  std::string q;
  std::string format = "text";
  std::string keep;
  std::string output;
  std::vector<std::string> set;
  ModelOptions model_options;
};

std::vector<FrameRequest> parse_frames(const std::vector<std::string>& words) {
  std::vector<FrameRequest> out;
  for (const std::string& list : words) {
    for (const std::string& w : split_list(list)) {
      FrameRequest f;
      const std::size_t at = w.find('@');
      f.link = w.substr(0, at);
      if (at != std::string::npos) {
        if (w.substr(at + 1) != "com") {
          throw InputError({"--frame", 0}, "'" + w + "': after '@' only 'com' is known (the centre-of-mass frame)");
        }
        f.at_com = true;
      }
      out.push_back(f);
    }
  }
  if (out.empty()) throw InputError({"--frame", 0}, "name at least one link");
  return out;
}

void run_pose(const PoseOptions& o) {
  const ParameterValues overrides = parse_overrides(o.set);
  const std::vector<FrameRequest> frames = parse_frames(o.frames);
  if (o.q.empty()) {  // closed form, in every equation format
    const ModelSpec spec = read_spec_for_cli(o.model, o.model_options, overrides);
    const SymbolicModel model = build_symbolic_model(spec, parse_keep(o.keep, &spec), overrides);
    const Equations eq = derive_poses(model, frames);
    const AngleScope scope(*model.angles);
    write_output(o.output, write_equations(eq, o.format, o.model));
    return;
  }
  if (o.format != "text" && o.format != "json") {
    throw InputError({"--format", 0}, "at a configuration (--q) the formats are text and json");
  }
  const Model model = load_model_for_cli(o.model, o.model_options, overrides);
  Eigen::VectorXd q = parse_vector("--q", o.q, model.coordinate_name, coordinates_hint(model, o.model_options, false));
  normalize_configuration(model, q);
  Data data(model);
  compute_forward_kinematics(model, data, q);
  nlohmann::json j;
  j["model"] = model.name;
  j["coordinates"] = model.coordinate_name;
  j["q"] = std::vector<double>(q.data(), q.data() + q.size());
  j["frames"] = nlohmann::json::array();
  std::ostringstream text;
  text << "model " << model.name << " (" << o.model << ") at q = (" << o.q << ")\n\n";
  for (const FrameRequest& f : frames) {
    const auto at = std::find(model.link_name.begin(), model.link_name.end(), f.link);
    if (at == model.link_name.end()) {
      throw InputError({"--frame", 0}, "unknown link '" + f.link + "'" + did_you_mean(f.link, model.link_name));
    }
    const auto i = static_cast<std::size_t>(at - model.link_name.begin());
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = data.link_R_WL[i];
    T.topRightCorner<3, 1>() = f.at_com ? data.link_com_W[i] : data.link_p_WL[i];
    require_finite(T, f.term());
    nlohmann::json frame;
    frame["term"] = f.term();
    frame["link"] = f.link;
    frame["origin"] = f.at_com ? "com" : "link";
    frame["T"] = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) frame["T"].push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
    j["frames"].push_back(frame);
    write_labelled(text, f.term(), f.description(), T, 4);
  }
  write_output(o.output, o.format == "json" ? j.dump(2) + "\n" : text.str());
}

}  // namespace

Run add_pose(CLI::App& app) {
  auto o = std::make_shared<PoseOptions>();
  CLI::App* sub = app.add_subcommand("pose", "Poses 0_T_F of link frames or centre-of-mass frames (closed form, or at --q)");
  sub->add_option("MODEL", o->model, "Model file (.yaml, .urdf)")->required();
  sub->add_option("--frame", o->frames, "Links: link1,link2; link1@com is the frame at link1's centre of mass (link1's orientation)")
      ->required();
  sub->add_option("--q", o->q, "Coordinates: numbers instead of closed forms");
  sub->add_option("--format", o->format, "text, json; closed forms also latex, matlab, cpp, python")
      ->check(CLI::IsMember({"text", "latex", "matlab", "cpp", "python", "json"}));
  sub->add_option("-o,--output", o->output, "Write to this file instead of stdout (whole or not at all)");
  sub->add_option("--keep-symbolic", o->keep, "Parameters left as symbols: L1,L2, all or none (default: the model file's 'symbolic:')");
  sub->add_option("--set", o->set, "Override parameter values: L1=0.6");
  add_model_options(sub, o->model_options);
  add_exact_options(sub, o->model_options);
  sub->footer("Exit status 2 on bad input.");
  return [o, sub] {
    if (sub->parsed()) run_pose(*o);
  };
}

}  // namespace eom::cli
