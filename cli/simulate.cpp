// eom simulate: runs a hybrid system file (domains, guards, resets) with
// CVODE, prints every impact and each step's metrics, writes the samples.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/eom.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/simulation/step_metrics.hpp"
#include "eom/io/text_file.hpp"
#include "eom/plot/animation.hpp"
#include "eom/plot/svg_plot.hpp"
#include "output_file.hpp"
#include "physical_checks_cli.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct SimulateOptions {
  std::string file;
  int steps = -1;
  double tf = -1;
  double dt = -1;
  std::string q0, qd0;
  std::string format = "text";
  std::string output, plot, animate;
  std::string checks;
  std::vector<std::string> set;
};

// Progress on stderr for runs longer than a moment: a line rewritten in
// place when a person watches a terminal, else a line every 5 s (a log).
class Progress {
 public:
  explicit Progress(double t_final, int steps) : t_final_(t_final), steps_(steps), tty_(isatty(2) != 0) {}
  ~Progress() {
    if (shown_ && tty_) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
  }
  void operator()(double t, int impacts) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < (tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000))) return;
    if (!started_ && tty_) {
      started_ = true;
      last_ = now;
      return;  // the first 0.2 s stay quiet
    }
    last_ = now;
    shown_ = true;
    const std::string line = fmt::format("simulate: t = {:.3f} s", t) + (t_final_ < 1e5 ? fmt::format(" of {:.3g} s", t_final_) : "") +
                             fmt::format(", {} impact{}", impacts, impacts == 1 ? "" : "s") + (steps_ > 0 ? fmt::format(" of {}", steps_) : "");
    if (tty_) std::cerr << "\r" << line << "   " << std::flush;
    else std::cerr << line << "\n" << std::flush;
  }

 private:
  double t_final_;
  int steps_;
  bool tty_, started_ = false, shown_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// States, inputs, HZD outputs over time (impacts dashed), and the phase
// portrait of every coordinate that is not a position of the base.
std::string simulation_plot(const HybridSystem& s, const HybridTrajectory& traj, const std::string& title) {
  const Model& model = s.model;
  Plot plot;
  plot.title = title;
  plot.x_label = "t (s)";
  plot.x = traj.t;
  for (const HybridEvent& e : traj.events) plot.markers.push_back(e.t);
  PlotPanel q{"q (rad, m)", {}, ""}, qd{"qd (rad/s, m/s)", {}, ""}, u{"u (N m, N)", {}, ""}, y{"HZD outputs y (rad)", {}, ""};
  PlotPanel phase{"qd (rad/s)", {}, "q (rad)"};
  for (int i = 0; i < model.nq; ++i) {
    PlotSeries a{model.coordinate_name[static_cast<std::size_t>(i)], {}, {}}, b{model.velocity_name[static_cast<std::size_t>(i)], {}, {}};
    for (std::size_t k = 0; k < traj.t.size(); ++k) {
      a.y.push_back(traj.q[k][i]);
      b.y.push_back(traj.qd[k][i]);
    }
    q.series.push_back(a);
    qd.series.push_back(b);
    if (model.nq == model.nv) {
      // the phase portrait of the angles (the joint of coordinate i is revolute)
      bool revolute = false;
      for (int l = 0; l < model.nlink; ++l) {
        revolute = revolute || (model.joint_q_index[l] == i && model.joint_type[l] == JointType::kRevolute);
      }
      if (revolute) phase.series.push_back({model.coordinate_name[static_cast<std::size_t>(i)], b.y, a.y});
    }
  }
  for (int i = 0; i < model.nu; ++i) {
    PlotSeries a{"u_" + model.input_name[static_cast<std::size_t>(i)], {}, {}};
    for (const Eigen::VectorXd& uk : traj.u) a.y.push_back(uk[i]);
    u.series.push_back(a);
  }
  bool any_y = false;
  for (const Eigen::VectorXd& yk : traj.y) any_y = any_y || yk.size() > 0;
  if (any_y) {
    for (int i = 0; i < model.nu; ++i) {
      PlotSeries a{"y" + std::to_string(i + 1), {}, {}};
      for (const Eigen::VectorXd& yk : traj.y) a.y.push_back(yk.size() > i ? yk[i] : 0.0);
      y.series.push_back(a);
    }
  }
  plot.panels = {q, qd};
  if (model.nu > 0) plot.panels.push_back(u);
  if (any_y) plot.panels.push_back(y);
  // the held contacts' normal forces (NaN where not held) and every contact's height
  if (model.ncontact > 0 && traj.contact_force.size() == traj.t.size()) {
    PlotPanel force{"normal force (N), held contacts", {}, ""}, height{"height above the ground (m)", {}, ""};
    for (int c = 0; c < model.ncontact; ++c) {
      const std::string& name = model.contact_name[static_cast<std::size_t>(c)];
      PlotSeries f{name, {}, {}}, h{name, {}, {}};
      for (std::size_t k = 0; k < traj.t.size(); ++k) {
        const bool held = s.domains[static_cast<std::size_t>(traj.domain[k])].contacts.contains(c);
        f.y.push_back(held ? split_normal(model, c, traj.contact_force[k], s.ground.normal).normal : std::nan(""));
        h.y.push_back(traj.contact_height[k][c]);
      }
      force.series.push_back(f);
      height.series.push_back(h);
    }
    plot.panels.push_back(force);
    plot.panels.push_back(height);
  }
  if (!phase.series.empty()) plot.panels.push_back(phase);
  return svg_plot(plot);
}

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

std::string csv(const Model& model, const HybridTrajectory& traj) {
  std::ostringstream os;
  os.precision(17);
  os << "t";
  for (const auto& c : model.coordinate_name) os << "," << c;
  for (const auto& v : model.velocity_name) os << "," << v;
  for (const auto& u : model.input_name) os << ",u_" << u;
  const bool hzd = std::any_of(traj.y.begin(), traj.y.end(), [](const Eigen::VectorXd& y) { return y.size() > 0; });
  for (int i = 0; hzd && i < model.nu; ++i) os << ",y" << i + 1;
  const bool contacts = traj.contact_force.size() == traj.t.size() && model.ncontact > 0;
  static const char* kAxis[] = {"x", "y", "z"};
  for (int c = 0; contacts && c < model.ncontact; ++c) {
    for (int r = 0; r < contact_dim(model.contact_type[static_cast<std::size_t>(c)]); ++r) os << ",force_" << model.contact_name[static_cast<std::size_t>(c)] << "_" << kAxis[r];
  }
  for (int c = 0; contacts && c < model.ncontact; ++c) os << ",height_" << model.contact_name[static_cast<std::size_t>(c)];
  os << ",domain\n";
  for (std::size_t k = 0; k < traj.t.size(); ++k) {
    os << traj.t[k];
    for (Eigen::Index i = 0; i < traj.q[k].size(); ++i) os << "," << traj.q[k][i];
    for (Eigen::Index i = 0; i < traj.qd[k].size(); ++i) os << "," << traj.qd[k][i];
    for (Eigen::Index i = 0; i < traj.u[k].size(); ++i) os << "," << traj.u[k][i];
    for (int i = 0; hzd && i < model.nu; ++i) os << "," << (traj.y[k].size() > i ? traj.y[k][i] : 0.0);
    for (Eigen::Index i = 0; contacts && i < traj.contact_force[k].size(); ++i) os << "," << traj.contact_force[k][i];
    for (Eigen::Index i = 0; contacts && i < traj.contact_height[k].size(); ++i) os << "," << traj.contact_height[k][i];
    os << "," << traj.domain[k] << "\n";
  }
  return os.str();
}

void run_simulate(const SimulateOptions& o) {
  HybridFile h = read_hybrid_input(o.file, o.set);
  const Model& model = h.system.model;
  // --steps asks for impacts within tf (the file's, else 10 s): never past it
  if (o.steps >= 0) h.options.max_events = o.steps;
  if (o.tf >= 0) h.options.t_final = o.tf;
  if (o.dt > 0) h.options.sample_dt = o.dt;
  apply_checks_option(h.system, o.checks);
  set_initial_state(h, o.q0, o.qd0, "initial state");
  for (const auto& [path, ext] : {std::pair{o.plot, ".svg"}, std::pair{o.animate, ".html"}}) {
    if (!path.empty() && !has_extension(path, ext)) throw InputError({path == o.plot ? "--plot" : "--animate", 0}, std::string("the file must end in ") + ext);
  }
  HybridTrajectory traj;
  Progress progress(h.options.t_final, h.options.max_events);
  h.options.progress = [&progress](double t, int impacts) { progress(t, impacts); };
  try {
    traj = simulate(h.system, h.initial_domain, h.q0, h.qd0, h.options);
  } catch (const ArgumentError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const IntegrationError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const PhysicsError& e) {
    throw InputError({o.file, 0}, e.what());
  }
  // warnings first: a run that fails below still shows what it broke
  for (const CheckViolation& w : traj.warnings) std::cerr << "warning: " << w.check << ": " << w.message << "\n";
  if (traj.end == RunEnd::kIntegratorBudget || traj.end == RunEnd::kEventBudget) {
    throw InputError({o.file, 0}, "simulate: " + traj.end_message + " (a shorter tf, or fewer steps)");
  }
  if (o.steps > 0 && static_cast<int>(traj.events.size()) < o.steps) {
    throw InputError({o.file, 0}, fmt::format("only {} of {} steps by tf = {:.6g} s: no guard fired after t = {:.6g} s (the walker fell or "
                                              "stopped, the guard never triggers, or tf is too short: --tf)",
                                              traj.events.size(), o.steps, h.options.t_final, traj.events.empty() ? 0.0 : traj.events.back().t));
  }
  const std::vector<StepMetrics> metrics = step_metrics(h.system, traj);
  const auto striking = [&](const Transition& tr) {
    const int c = striking_contact(model, tr);
    return c >= 0 ? model.contact_name[static_cast<std::size_t>(c)] : std::string("-");
  };

  if (!o.output.empty()) {
    if (has_extension(o.output, ".csv")) {
      write_output(o.output, csv(model, traj));
    } else if (has_extension(o.output, ".json")) {
      nlohmann::json j;
      j["t"] = traj.t;
      j["domain"] = traj.domain;
      for (std::size_t k = 0; k < traj.t.size(); ++k) {
        j["q"].push_back(as_vector(traj.q[k]));
        j["qd"].push_back(as_vector(traj.qd[k]));
        j["u"].push_back(as_vector(traj.u[k]));
        j["y"].push_back(as_vector(traj.y[k]));
        j["contact_force"].push_back(as_vector(traj.contact_force[k]));
        j["contact_height"].push_back(as_vector(traj.contact_height[k]));
      }
      j["contacts"] = model.contact_name;
      write_output(o.output, j.dump() + "\n");
    } else {
      throw InputError({"-o", 0}, "the samples go to a .csv or a .json file");
    }
  }
  const std::string title = fmt::format("{}: {} impact{} in {:.3f} s", model.name, traj.events.size(), traj.events.size() == 1 ? "" : "s", traj.t_final);
  if (!o.plot.empty()) {
    write_output(o.plot, simulation_plot(h.system, traj, title));
    report_after_commit("plot written to " + o.plot);
  }
  if (!o.animate.empty()) {
    AnimationScene scene;
    scene.title = title;
    scene.ground_point = h.system.ground.point;
    scene.ground_normal = h.system.ground.normal;
    for (const HybridEvent& e : traj.events) scene.events.push_back(e.t);
    scene.contact_force = traj.contact_force;
    write_output(o.animate, html_animation(model, traj.t, traj.q, scene));
    report_after_commit("animation written to " + o.animate + " (open it in a browser)");
  }

  nlohmann::ordered_json out;
  out["model"] = model.name;
  out["file"] = o.file;
  out["coordinates"] = model.coordinate_name;
  out["velocities"] = model.velocity_name;
  out["t_final"] = traj.t_final;
  out["samples"] = traj.t.size();
  out["end"] = run_end_name(traj.end);
  out["end_message"] = traj.end_message;
  out["integrator_steps"] = traj.integrator_steps;
  out["warnings"] = violations_json(traj.warnings);
  nlohmann::ordered_json steps = nlohmann::json::array();
  std::ostringstream text;
  text << fmt::format("simulated {} ({}): {} impact{} in {:.4f} s ({}; {} integrator steps)\n", model.name, o.file, traj.events.size(),
                      traj.events.size() == 1 ? "" : "s", traj.t_final, traj.end_message, traj.integrator_steps);
  text << (traj.warnings.empty() ? "checks: none failed (docs/hybrid-format.md#checks)\n\n"
                                 : fmt::format("checks: {} failed under 'warn' (on stderr)\n\n", traj.warnings.size()));
  if (!traj.events.empty()) {
    text << "step  impact at (s)  striking  duration (s)  length (m)  speed (m/s)  peak |u|  CoT      energy lost (J)  min normal (N)  "
            "max |t|/n  min clearance (m)\n";
  }
  const auto maybe = [](double v, const char* spec) { return std::isnan(v) ? std::string("-") : fmt::format(fmt::runtime(spec), v); };
  for (std::size_t k = 0; k < traj.events.size(); ++k) {
    const HybridEvent& e = traj.events[k];
    const StepMetrics& m = metrics[k];
    const Transition& tr = h.system.transitions[static_cast<std::size_t>(e.transition)];
    text << fmt::format("{:>4}  {:>13.6f}  {:<8}  {:>12.4f}  {:>10.4f}  {:>11.4f}  {:>8.3f}  {:<7.4f}  {:>15.4f}  {:>14}  {:>9}  {:>17}\n", k + 1,
                        e.t, striking(tr), m.duration, m.length, m.speed, m.peak_torque, m.cost_of_transport, m.energy_lost,
                        maybe(m.min_normal_force, "{:.2f}"), maybe(m.max_friction_ratio, "{:.4f}"), maybe(m.min_clearance, "{:.5f}"));
    nlohmann::ordered_json s;
    s["t"] = e.t;
    s["from"] = h.system.domains[static_cast<std::size_t>(e.from)].name;
    s["to"] = h.system.domains[static_cast<std::size_t>(e.to)].name;
    s["striking"] = striking(tr);
    s["guard_height"] = e.guard_height;
    s["q"] = as_vector(e.q);
    s["qd_minus"] = as_vector(e.qd_minus);
    s["qd_plus"] = as_vector(e.qd_plus);
    s["q_after"] = as_vector(e.q_after);
    s["qd_after"] = as_vector(e.qd_after);
    s["impulse"] = as_vector(e.impulse);
    s["duration"] = m.duration;
    s["step_length"] = m.length;
    s["speed"] = m.speed;
    s["peak_torque"] = m.peak_torque;
    s["cost_of_transport"] = m.cost_of_transport;
    s["energy_lost"] = m.energy_lost;
    s["min_normal_force"] = m.min_normal_force;
    s["max_friction_ratio"] = m.max_friction_ratio;
    s["min_clearance"] = m.min_clearance;
    steps.push_back(s);
  }
  out["steps"] = steps;
  if (!traj.events.empty()) {
    // every impact's state and impulse: q at the impact, qd before and after it
    const auto vec = [](const Eigen::VectorXd& v) {
      std::string r = "[";
      for (Eigen::Index i = 0; i < v.size(); ++i) r += fmt::format("{}{:.4f}", i > 0 ? " " : "", v[i]);
      return r + "]";
    };
    text << "\nimpacts: t (s), q, qd before, qd after the impact (before relabelling), impulse (N s, contact rows)\n";
    for (std::size_t k = 0; k < traj.events.size(); ++k) {
      const HybridEvent& e = traj.events[k];
      text << fmt::format("{:>4}  {:.6f}  q {}  qd- {}  qd+ {}  impulse {}\n", k + 1, e.t, vec(e.q), vec(e.qd_minus), vec(e.qd_plus),
                          vec(e.impulse));
    }

    const HybridEvent& last = traj.events.back();
    write_labelled(text << "\n", "q_after", "configuration after the last impact and relabelling", last.q_after, 4);
    write_labelled(text, "qd_after", "velocity after the last impact and relabelling", last.qd_after, 4);
  }
  if (!o.output.empty()) report_after_commit(fmt::format("samples ({}) written to {}", traj.t.size(), o.output));
  write_output("", o.format == "json" ? out.dump(2) + "\n" : text.str());
}

}  // namespace

Run add_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Run a hybrid system (a walking robot): impacts, per-step metrics, samples");
  sub->add_option("FILE", o->file, "Hybrid system file (.yaml, docs/hybrid-format.md) or compiled system (.eomc, eom compile)")->required();
  sub->add_option("--steps", o->steps, "Stop after this many impacts")->check(non_negative_number());
  sub->add_option("--tf", o->tf, "Stop at this time, s (default: the file's, else 10); --steps never runs past it")->check(non_negative_number());
  sub->add_option("--dt", o->dt, "Time between samples, s (default 0.01; impacts are always sampled)")->check(positive_number());
  add_checks_option(sub, o->checks, "");
  sub->add_option("--q0", o->q0, "Initial configuration (default: the file's 'initial:')");
  sub->add_option("--qd0", o->qd0, "Initial velocity (default: the file's, else zero)");
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("-o,--output", o->output, "Write the samples (t, q, qd, u, HZD outputs, contact forces and heights, domain) to a .csv or .json file");
  sub->add_option("--plot", o->plot, "Plot states, inputs, HZD outputs and the phase portrait to an .svg file");
  sub->add_option("--animate", o->animate, "Write an animation of the motion: a self-contained .html page (play, pause, time slider)");
  sub->add_option("--set", o->set, "Override model parameters: m_H=12");
  sub->footer("Integration by SUNDIALS CVODE with event location. Physical checks (lift-off, slip, penetration, impacts, falls, joint\n"
              "limits, starts; docs/hybrid-format.md#checks) stop the run unless the file says warn or off. Budgets: 10^6 integrator\n"
              "steps, 10^5 impacts, 10^6 samples. Exit status 2 on bad input, a failed check or a run a budget ended.");
  return [o, sub] {
    if (sub->parsed()) run_simulate(*o);
  };
}

}  // namespace eom::cli
