// eom optimize: design a periodic gait by direct collocation (the hybrid
// file's `optimize:` section, docs/optimization.md), solved by IPOPT.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/impact.hpp"
#include "eom/files/gait_controller_file.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/io/text_file.hpp"
#include "eom/optimization/solve_gait.hpp"
#include "eom/plot/animation.hpp"
#include "eom/plot/svg_plot.hpp"
#include "eom/optimization/gait_motion.hpp"
#include "eom/optimization/gait_summary.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct OptimizeCliOptions {
  std::string file;
  std::string output, plot, animate, warm_start, write_hybrid;
  std::string format = "text";
  std::vector<std::string> set;
  int ipopt_print = 0;
  bool check_derivatives = false;
};

nlohmann::ordered_json nodes_json(const GaitProgram& program, const GaitSolution& s) {
  nlohmann::ordered_json phases = nlohmann::json::array();
  const auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  for (int p = 0; p < program.num_phases(); ++p) {
    const PhaseTrajectory& t = s.phases[static_cast<std::size_t>(p)];
    nlohmann::ordered_json j;
    const GaitPhase& ph = program.problem().phases[static_cast<std::size_t>(p)];
    j["domain"] = program.problem().system.domains[static_cast<std::size_t>(ph.domain)].name;
    j["transcription"] = transcription_name(ph.transcription);
    j["duration"] = t.duration;
    j["t"] = vec(t.t);
    nlohmann::json q = nlohmann::json::array(), qd = nlohmann::json::array(), u = nlohmann::json::array(), f = nlohmann::json::array();
    for (Eigen::Index k = 0; k < t.q.cols(); ++k) {
      q.push_back(vec(t.q.col(k))), qd.push_back(vec(t.qd.col(k))), u.push_back(vec(t.u.col(k)));
      f.push_back(vec(t.contact_force.col(k)));
    }
    j["q"] = q, j["qd"] = qd, j["u"] = u, j["contact_force"] = f;
    phases.push_back(j);
  }
  return phases;
}

std::string nodes_csv(const GaitProgram& program, const GaitSolution& s) {
  const Model& m = program.problem().system.model;
  std::ostringstream o;
  o << "phase,t";
  for (const std::string& c : m.coordinate_name) o << "," << c;
  for (const std::string& c : m.velocity_name) o << "," << c;
  for (int k = 0; k < m.nu; ++k) o << ",u" << k + 1;
  for (int c = 0; c < m.ncontact; ++c) {
    for (int r = 0; r < contact_dim(m.contact_type[static_cast<std::size_t>(c)]); ++r) o << ",lambda_" << m.contact_name[static_cast<std::size_t>(c)] << "_" << "xyz"[r];
  }
  o << "\n";
  double t0 = 0;
  for (int p = 0; p < program.num_phases(); ++p) {
    const PhaseTrajectory& t = s.phases[static_cast<std::size_t>(p)];
    for (Eigen::Index k = 0; k < t.q.cols(); ++k) {
      o << p << "," << fmt::format("{:.17g}", t0 + t.t[k]);
      const auto put = [&](const Eigen::VectorXd& v) {
        for (Eigen::Index i = 0; i < v.size(); ++i) o << "," << fmt::format("{:.17g}", v[i]);
      };
      put(t.q.col(k)), put(t.qd.col(k)), put(t.u.col(k)), put(t.contact_force.col(k));
      o << "\n";
    }
    t0 += t.duration;
  }
  return o.str();
}

std::string result_plot(const GaitProgram& program, const GaitSolution& s) {
  const Model& m = program.problem().system.model;
  const HybridSystem& sys = program.problem().system;
  Plot plot;
  plot.title = fmt::format("{}: optimised gait (cost {:.6g})", m.name, s.cost);
  plot.x_label = "t (s)";
  PlotPanel angles{"q", {}, ""}, rates{"qd", {}, ""}, torques{"u (N m)", {}, ""}, forces{"normal force (N)", {}, ""},
      heights{"contact height (m)", {}, ""};
  angles.series.resize(static_cast<std::size_t>(m.nq)), rates.series.resize(static_cast<std::size_t>(m.nv));
  torques.series.resize(static_cast<std::size_t>(m.nu));
  forces.series.resize(static_cast<std::size_t>(m.ncontact)), heights.series.resize(static_cast<std::size_t>(m.ncontact));
  for (int j = 0; j < m.nq; ++j) angles.series[static_cast<std::size_t>(j)].label = m.coordinate_name[static_cast<std::size_t>(j)];
  for (int j = 0; j < m.nv; ++j) rates.series[static_cast<std::size_t>(j)].label = m.velocity_name[static_cast<std::size_t>(j)];
  for (int j = 0; j < m.nu; ++j) torques.series[static_cast<std::size_t>(j)].label = "u" + std::to_string(j + 1);
  for (int c = 0; c < m.ncontact; ++c) {
    forces.series[static_cast<std::size_t>(c)].label = heights.series[static_cast<std::size_t>(c)].label = m.contact_name[static_cast<std::size_t>(c)];
  }
  Data data(m);
  double t0 = 0;
  for (const PhaseTrajectory& t : s.phases) {
    for (Eigen::Index k = 0; k < t.q.cols(); ++k) {
      plot.x.push_back(t0 + t.t[k]);
      for (int j = 0; j < m.nq; ++j) angles.series[static_cast<std::size_t>(j)].y.push_back(t.q(j, k));
      for (int j = 0; j < m.nv; ++j) rates.series[static_cast<std::size_t>(j)].y.push_back(t.qd(j, k));
      for (int j = 0; j < m.nu; ++j) torques.series[static_cast<std::size_t>(j)].y.push_back(t.u(j, k));
      compute_contact_kinematics(m, data, t.q.col(k), t.qd.col(k));
      for (int c = 0; c < m.ncontact; ++c) {
        forces.series[static_cast<std::size_t>(c)].y.push_back(split_normal(m, c, t.contact_force.col(k), sys.ground.normal).normal);
        heights.series[static_cast<std::size_t>(c)].y.push_back(sys.ground.height_of(data.contact_p_W.col(c)));
      }
    }
    t0 += t.duration;
    plot.markers.push_back(t0);
  }
  plot.panels = {angles, rates, torques, forces, heights};
  return svg_plot(plot);
}

// a previous result (-o result.json) as the guess
GaitGuess read_warm_start(const std::string& path, const GaitProgram& program) {
  const std::string text = read_text_file(path, "warm start");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path, 0}, std::string("not a result of eom optimize (-o result.json): ") + e.what());
  }
  const Model& m = program.problem().system.model;
  GaitGuess g;
  try {
    const nlohmann::json& phases = j.at("phases");
    if (!phases.is_array() || static_cast<int>(phases.size()) != program.num_phases())
      throw InputError({path, 0}, fmt::format("the warm start has {} phases, the problem {}", phases.size(), program.num_phases()));
    for (const nlohmann::json& p : phases) {
      PhaseTrajectory t;
      t.duration = p.at("duration").get<double>();
      const auto& ts = p.at("t");
      const Eigen::Index K = static_cast<Eigen::Index>(ts.size());
      t.t.resize(K), t.q.resize(m.nq, K), t.qd.resize(m.nv, K), t.u.resize(m.nu, K);
      for (Eigen::Index k = 0; k < K; ++k) {
        t.t[k] = ts[static_cast<std::size_t>(k)].get<double>();
        const auto col = [&](const char* key, Eigen::MatrixXd& M) {
          const auto& v = p.at(key).at(static_cast<std::size_t>(k));
          if (static_cast<Eigen::Index>(v.size()) != M.rows())
            throw InputError({path, 0}, fmt::format("the warm start's {} has {} entries, the model {}", key, v.size(), M.rows()));
          for (Eigen::Index i = 0; i < M.rows(); ++i) {
            M(i, k) = v.at(static_cast<std::size_t>(i)).get<double>();
            if (!std::isfinite(M(i, k))) throw InputError({path, 0}, fmt::format("the warm start's {} is not finite", key));
          }
        };
        col("q", t.q), col("qd", t.qd), col("u", t.u);
      }
      if (!(t.duration > 0) || K < 1) throw InputError({path, 0}, "the warm start has an empty phase");
      g.phases.push_back(t);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path, 0}, std::string("not a result of eom optimize (-o result.json): ") + e.what());
  }
  return g;
}

struct Confirmation {
  nlohmann::ordered_json json;
  std::string text;
};

// Reads the written hybrid file back (from a scratch copy beside it, so that
// its model resolves), finds its periodic gait from the optimum's first state
// and compares it with the optimum the file records, as eom gait does.
Confirmation confirm(const std::string& text, const std::string& path) {
  Confirmation c;
  const std::string scratch = path + ".check.yaml";
  {
    std::ofstream out(scratch);
    out << text;
  }
  try {
    const HybridFile w = read_hybrid_yaml(scratch);
    std::remove(scratch.c_str());
    const PeriodicGait g = find_periodic_gait(w.system, w.initial_domain, w.q0, w.qd0);
    const GaitAgreement a = compare_with_record(g, w.optimum);
    c.json = {{"period", g.period}, {"step_length", g.step_length}, {"spectral_radius", g.spectral_radius}, {"stable", g.stable},
              {"period_difference", a.period_error}, {"state_difference", a.fixed_point_error}, {"agrees", a.agrees},
              {"explanation", a.explanation}};
    c.text = fmt::format("\nthe written controller's gait (as eom gait finds it): period {:.6f} s, step {:.6f} m, spectral radius {:.4f} ({})\n",
                         g.period, g.step_length, g.spectral_radius, g.stable ? "stable" : "unstable");
    c.text += fmt::format("  against the optimiser's: period {:.2e} and fixed point {:.2e} apart (relative): it {}\n", a.period_error,
                          a.fixed_point_error, a.explanation);
  } catch (const std::exception& e) {
    std::remove(scratch.c_str());
    c.json = {{"error", e.what()}};
    c.text = std::string("\nthe written controller's gait was not found: ") + e.what() + "\n";
  }
  return c;
}

void run_optimize(const OptimizeCliOptions& o) {
  HybridFile h = read_hybrid_input(o.file, o.set);
  if (!h.has_design) throw InputError({o.file, 0}, "no 'optimize:' section: what to design (docs/optimization.md)");
  if (!o.output.empty() && !has_extension(o.output, ".json") && !has_extension(o.output, ".csv"))
    throw InputError({"-o", 0}, "the result goes to a .json or .csv file");
  if (!o.plot.empty() && !has_extension(o.plot, ".svg")) throw InputError({"--plot", 0}, "the plot goes to an .svg file");
  if (!o.animate.empty() && !has_extension(o.animate, ".html")) throw InputError({"--animate", 0}, "the animation goes to an .html file");
  if (!o.write_hybrid.empty() && !has_extension(o.write_hybrid, ".yaml"))
    throw InputError({"--write-hybrid", 0}, "the hybrid file goes to a .yaml file");
  GaitProgram program(h.design.problem);
  GaitGuess guess = h.design.guess;
  if (!o.warm_start.empty()) {
    guess = read_warm_start(o.warm_start, program);
  } else if (!h.design.has_guess) {
    if (h.q0.size() == 0) throw InputError({o.file, 0}, "no initial guess: give optimize: guess: {start, end}, or --warm-start");
    guess = straight_line_guess(program.problem(), h.q0, h.q0);
  }
  SolveOptions options = h.design.solver;
  options.print_level = o.ipopt_print;
  options.check_derivatives = o.check_derivatives;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  options.progress = [terminal](int iteration, double cost, double primal, double dual) {
    if (terminal) std::cerr << fmt::format("\roptimize: iteration {:4d}, cost {:.6g}, infeasibility {:.2e}, dual {:.2e}   ", iteration, cost, primal, dual) << std::flush;
  };
  const Eigen::VectorXd z0 = program.initial_point(guess);
  const GaitSolution s = solve_gait(program, z0, options);
  if (terminal) std::cerr << "\n";
  if (!s.converged) {
    const std::string worst = s.worst_row >= 0 ? fmt::format("; most violated: {} (by {:.3g})", program.describe(s.worst_row), s.max_violation) : "";
    throw InputError({o.file, 0}, fmt::format("IPOPT: {} after {} iterations{}{}", s.status, s.iterations, worst,
                                              s.advice.empty() ? "" : " (" + s.advice + ")"));
  }
  const GaitSummary sum = summarize_gait(program, s);
  nlohmann::ordered_json j;
  j["model"] = h.system.model.name;
  j["file"] = o.file;
  j["status"] = s.status;
  j["cost"] = s.cost;
  j["duration"] = sum.duration;
  j["step_length"] = sum.step;
  j["speed"] = sum.speed;
  j["cost_of_transport"] = std::isfinite(sum.cost_of_transport) ? nlohmann::json(sum.cost_of_transport) : nlohmann::json(nullptr);
  j["peak_torque"] = sum.peak_torque;
  j["peak_normal_force"] = sum.peak_normal;
  j["min_normal_force"] = std::isfinite(sum.min_normal) ? nlohmann::json(sum.min_normal) : nlohmann::json(nullptr);
  j["max_friction_ratio"] = sum.friction_ratio;
  j["max_violation"] = s.max_violation;
  // the problem may have left the unilateral or friction rows out (contacts: min_normal_force: none,
  // friction: false): say when the optimum then needs a ground that pulls or a foot that would slip
  const std::string& unphysical = sum.unphysical;
  j["physical"] = unphysical.empty();
  if (!unphysical.empty()) j["unphysical"] = unphysical;
  j["iterations"] = s.iterations;
  j["seconds"] = s.seconds;
  j["evaluation_seconds"] = s.evaluation_seconds;
  j["variables"] = program.num_variables();
  j["constraints"] = program.num_constraints();
  j["jacobian_nonzeros"] = program.num_nonzeros();
  if (o.check_derivatives) j["derivative_errors"] = s.derivative_errors;
  if (!o.output.empty()) {
    if (has_extension(o.output, ".csv")) {
      write_output(o.output, nodes_csv(program, s));
    } else {
      nlohmann::ordered_json r = j;
      r["phases"] = nodes_json(program, s);
      write_output(o.output, r.dump(1) + "\n");
    }
    report_after_commit("result written to " + o.output);
  }
  if (!o.plot.empty()) {
    write_output(o.plot, result_plot(program, s));
    report_after_commit("plot written to " + o.plot);
  }
  if (!o.animate.empty()) {
    constexpr int kCycles = 4;  // the cycle over and over, moving on along the ground
    const GaitMotion motion = repeated_gait(program, s, kCycles);
    AnimationScene scene;
    scene.title = fmt::format("{}: the optimised gait (cost {:.6g}), its cycle {} times", h.system.model.name, s.cost, kCycles);
    scene.ground_point = h.system.ground.point;
    scene.ground_normal = h.system.ground.normal;
    scene.events = motion.events;
    scene.contact_force = motion.contact_force;
    write_output(o.animate, html_animation(h.system.model, motion.t, motion.q, scene));
    report_after_commit("animation written to " + o.animate + " (open it in a browser)");
  }
  std::string confirmation;
  if (!o.write_hybrid.empty()) {
    std::string text;
    try {
      text = hzd_hybrid_yaml(h, program, s, o.write_hybrid);
    } catch (const ArgumentError& e) {
      throw InputError({o.file, 0}, e.what());
    }
    // the loop closes: the written controller's gait, found as eom gait finds it
    const Confirmation c = confirm(text, o.write_hybrid);
    j["written_gait"] = c.json;
    confirmation = c.text;
    write_output(o.write_hybrid, text);
    report_after_commit("hybrid file with the gait's HZD controller written to " + o.write_hybrid + " (eom gait " + o.write_hybrid + ")");
  }
  if (o.format == "json") {
    write_output("", j.dump(2) + "\n");
    return;
  }
  std::ostringstream t;
  t << fmt::format("optimised gait of {} ({}): IPOPT, {}, {} iterations in {:.3f} s ({:.0f}% in eom's evaluations)\n",
                   h.system.model.name, o.file, s.status, s.iterations, s.seconds, s.seconds > 0 ? 100 * s.evaluation_seconds / s.seconds : 0.0);
  t << fmt::format("  {} variables, {} constraints, {} Jacobian nonzeros\n\n", program.num_variables(), program.num_constraints(),
                   program.num_nonzeros());
  t << fmt::format("cost {:.10g}\n", s.cost);
  t << fmt::format("duration {:.6f} s, step length {:.6f} m, speed {:.6f} m/s, cost of transport {:.4g}\n", sum.duration, sum.step, sum.speed,
                   sum.cost_of_transport);
  t << fmt::format("peak torque {:.4g} N m, normal force {} to {:.4g} N, max friction ratio |t|/n {:.4g}\n", sum.peak_torque,
                   std::isfinite(sum.min_normal) ? fmt::format("{:.4g}", sum.min_normal) : std::string("-"), sum.peak_normal,
                   sum.friction_ratio);
  t << fmt::format("largest constraint violation {:.2e}\n", s.max_violation);
  if (!unphysical.empty()) t << "NOT PHYSICAL: " << unphysical << " (the problem's contacts: conditions are off)\n";
  if (o.check_derivatives) t << fmt::format("IPOPT's derivative checker: {} suspicious entries\n", s.derivative_errors);
  t << confirmation;
  write_output("", t.str());
}

}  // namespace

Run add_optimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeCliOptions>();
  CLI::App* sub = app.add_subcommand("optimize", "Design a periodic gait: direct collocation of the file's 'optimize:' problem, solved by IPOPT");
  sub->add_option("FILE", o->file, "Hybrid system file with an 'optimize:' section (docs/optimization.md)")->required();
  sub->add_option("-o,--output", o->output, "Every node (t, q, qd, u, contact forces) to a .json or .csv file");
  sub->add_option("--plot", o->plot, "Angles, rates, torques, normal forces and contact heights to an .svg file");
  sub->add_option("--animate", o->animate, "The gait, its cycle four times over, as a self-contained .html page (play, pause, time slider)");
  sub->add_option("--warm-start", o->warm_start, "Start from a previous result (-o result.json)");
  sub->add_option("--write-hybrid", o->write_hybrid,
                  "A hybrid file (.yaml) whose HZD controller walks the gait found (its Bezier coefficients, or a fit of the optimum)");
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--set", o->set, "Override parameters: m_torso=12");
  sub->add_option("--ipopt-print", o->ipopt_print, "IPOPT's own log level (0 none, 5 its usual log)")->check(CLI::Range(0, 12));
  sub->add_flag("--check-derivatives", o->check_derivatives, "Run IPOPT's derivative checker on the program first");
  sub->footer("Progress (iteration, cost, infeasibility) goes to stderr when it is a terminal.\n"
              "Exit status 2 on bad input, or when IPOPT does not converge (with the most violated constraint).");
  return [o, sub] {
    if (sub->parsed()) run_optimize(*o);
  };
}

}  // namespace eom::cli
