// eom gait: a periodic orbit of a hybrid system — the fixed point of its
// Poincaré map on the section after the impact, by Newton's method — with
// its period, step length, speed and the map's eigenvalues (stability).
#include <chrono>
#include <cmath>
#include <complex>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/files/hybrid_file.hpp"
#include "eom/io/text_file.hpp"
#include "eom/plot/svg_plot.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "output_file.hpp"
#include "physical_checks_cli.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct GaitCliOptions {
  std::string file;
  std::string q0, qd0;
  double tolerance = 1e-10;
  std::string format = "text";
  std::string plot;
  std::string checks;
  int plot_steps = 12;
  std::vector<std::string> set;
};

// The Poincaré map iterated from starts around the fixed point: each
// section coordinate's rate nudged up and down by 5 % (or 0.01) and back,
// the distance to the fixed point per step on a log scale.
std::string convergence_plot(const HybridFile& h, const PeriodicGait& g, int steps, const std::vector<std::string>& names) {
  Plot plot;
  plot.title = fmt::format("{}: the Poincaré map from nearby starts (spectral radius {:.3f})", h.system.model.name, g.spectral_radius);
  plot.x_label = "step";
  for (int k = 0; k <= steps; ++k) plot.x.push_back(k);
  PlotPanel distance{"log10 |z_k - z*|", {}, ""};
  const Eigen::Index half = g.z.size() / 2;
  for (Eigen::Index i = half; i < g.z.size(); ++i) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::VectorXd z = g.z;
      z[i] += sign * std::max(0.05 * std::abs(z[i]), 0.01);
      PlotSeries s{fmt::format("{} {}", names[static_cast<std::size_t>(i)], sign > 0 ? "+" : "-"), {}, {}};
      Eigen::VectorXd q = g.q;
      for (int k = 0; k <= steps; ++k) {
        s.y.push_back(std::log10(std::max((z - g.z).norm(), 1e-16)));
        if (k == steps) break;
        try {
          z = poincare_map(h.system, g.section, z, q, {});
        } catch (const std::exception&) {
          break;  // this start falls: its curve ends
        }
      }
      distance.series.push_back(s);
    }
  }
  plot.panels = {distance};
  return svg_plot(plot);
}

void run_gait(const GaitCliOptions& o) {
  HybridFile h = read_hybrid_input(o.file, o.set);
  const Model& model = h.system.model;
  set_initial_state(h, o.q0, o.qd0, "initial guess");
  if (!o.plot.empty() && !has_extension(o.plot, ".svg")) throw InputError({"--plot", 0}, "the plot goes to an .svg file");
  apply_checks_option(h.system, o.checks);
  GaitOptions options;
  options.tolerance = o.tolerance;
  // progress: a line each Newton iteration once the search takes more than a moment
  const auto started = std::chrono::steady_clock::now();
  options.progress = [started](int iteration, double residual) {
    if (std::chrono::steady_clock::now() - started > std::chrono::seconds(2)) {
      std::cerr << fmt::format("gait: Newton iteration {}, |P(z) - z| = {:.3g}\n", iteration, residual) << std::flush;
    }
  };
  PeriodicGait g;
  try {
    g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0, options);
  } catch (const GaitError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const ArgumentError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const IntegrationError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const PhysicsError& e) {
    throw InputError({o.file, 0}, e.what());
  }
  std::vector<std::string> names;
  for (const int k : g.section.independent) names.push_back(model.coordinate_name[static_cast<std::size_t>(k)]);
  for (const int k : g.section.independent) names.push_back(model.velocity_name[static_cast<std::size_t>(k)]);
  nlohmann::ordered_json j;
  j["model"] = model.name;
  j["file"] = o.file;
  j["section"] = names;
  j["fixed_point"] = std::vector<double>(g.z.data(), g.z.data() + g.z.size());
  j["q"] = std::vector<double>(g.q.data(), g.q.data() + g.q.size());
  j["qd"] = std::vector<double>(g.qd.data(), g.qd.data() + g.qd.size());
  j["period"] = g.period;
  j["step_length"] = g.step_length;
  j["speed"] = g.speed;
  nlohmann::json eig = nlohmann::json::array();
  for (Eigen::Index k = 0; k < g.eigenvalues.size(); ++k) eig.push_back({g.eigenvalues[k].real(), g.eigenvalues[k].imag()});
  j["eigenvalues"] = eig;
  j["spectral_radius"] = g.spectral_radius;
  j["min_normal_force"] = g.min_normal_force;
  j["max_friction_ratio"] = g.max_friction_ratio;
  j["min_clearance"] = g.min_clearance;
  j["violations"] = violations_json(g.violations);
  j["stable"] = g.stable;
  j["iterations"] = g.iterations;
  j["residuals"] = g.residuals;
  // HZD designs as compiled: impact invariance chose alpha_0, alpha_1 and theta+
  nlohmann::ordered_json designs = nlohmann::json::array();
  std::string design_text;
  for (const Domain& d : h.system.domains) {
    const Controller& c = d.controller;
    if (c.kind != Controller::Kind::kHzd || c.bezier_alpha.size() == 0) continue;
    nlohmann::ordered_json x;
    x["domain"] = d.name;
    x["theta_plus"] = c.theta_plus;
    x["theta_minus"] = c.theta_minus;
    std::vector<std::vector<double>> rows;
    design_text += fmt::format("\nHZD design of domain '{}': phase from {:.10g} to {:.10g}, Bezier coefficients\n", d.name, c.theta_plus, c.theta_minus);
    for (Eigen::Index i = 0; i < c.bezier_alpha.rows(); ++i) {
      rows.emplace_back();
      design_text += "  [";
      for (Eigen::Index k = 0; k < c.bezier_alpha.cols(); ++k) {
        rows.back().push_back(c.bezier_alpha(i, k));
        design_text += fmt::format("{}{:.10g}", k > 0 ? ", " : "", c.bezier_alpha(i, k));
      }
      design_text += "]\n";
    }
    x["alpha"] = rows;
    designs.push_back(x);
  }
  if (!designs.empty()) j["hzd"] = designs;
  // the file's optimum (eom optimize wrote it with the controller): how near this orbit is
  std::string optimum_text;
  if (h.has_optimum) {
    const GaitAgreement a = compare_with_record(g, h.optimum);
    nlohmann::ordered_json x;
    x["period"] = h.optimum.period;
    x["intervals"] = h.optimum.intervals;
    x["period_error"] = a.period_error;
    x["fixed_point_error"] = a.fixed_point_error;
    x["agrees"] = a.agrees;
    x["explanation"] = a.explanation;
    j["optimum"] = x;
    optimum_text = fmt::format("the optimiser's gait (the file's optimum, {} intervals): period {:.6f} s; this orbit's period is {:.2e} from it, "
                               "its fixed point {:.2e} (relative):\n  it {}\n",
                               h.optimum.intervals, h.optimum.period, a.period_error, a.fixed_point_error, a.explanation);
  }
  if (!o.plot.empty()) {
    write_output(o.plot, convergence_plot(h, g, o.plot_steps, names));
    report_after_commit("plot written to " + o.plot);
  }
  if (o.format == "json") {
    write_output("", j.dump(2) + "\n");
    return;
  }
  std::ostringstream t;
  t << fmt::format("periodic gait of {} ({}): Newton converged in {} iterations (|P(z) - z| = {:.2e})\n\n", model.name, o.file,
                   g.iterations, g.residuals.empty() ? 0.0 : g.residuals.back());
  t << "fixed point on the section after the impact:\n";
  for (std::size_t k = 0; k < names.size(); ++k) t << fmt::format("  {:<10} {: .10f}\n", names[k], g.z[static_cast<Eigen::Index>(k)]);
  t << fmt::format("\nperiod {:.6f} s, step length {:.6f} m, speed {:.6f} m/s\n", g.period, g.step_length, g.speed);
  t << optimum_text << "\n";
  t << "eigenvalues of the Poincaré map's Jacobian:\n";
  for (Eigen::Index k = 0; k < g.eigenvalues.size(); ++k) {
    const std::complex<double> l = g.eigenvalues[k];
    t << fmt::format("  {: .6f}{}  |{:.6f}|\n", l.real(), std::abs(l.imag()) > 1e-12 ? fmt::format(" {:+.6f}i", l.imag()) : std::string(),
                     std::abs(l));
  }
  const auto maybe = [](double v, const char* unit) { return std::isnan(v) ? std::string("-") : fmt::format("{:.6g}{}", v, unit); };
  t << fmt::format("\non the orbit: min normal force {}, max friction ratio |t|/n {} (mu {}), min clearance {} (points not held, between the impacts)\n",
                   maybe(g.min_normal_force, " N"), maybe(g.max_friction_ratio, ""), fmt::format("{:.3g}", h.system.ground.friction),
                   maybe(g.min_clearance, " m"));
  for (const CheckViolation& v : g.violations) t << "breaks check " << v.check << " (policy warn): " << v.message << "\n";
  if (!g.violations.empty()) {
    t << fmt::format("\nnot a gait: the orbit breaks {} physical check{} (spectral radius {:.6f})\n", g.violations.size(), g.violations.size() == 1 ? "" : "s",
                     g.spectral_radius);
  } else {
    t << fmt::format("\n{}: spectral radius {:.6f} {} 1\n", g.stable ? "stable" : "unstable", g.spectral_radius, g.stable ? "<" : ">=");
  }
  t << design_text;
  write_output("", t.str());
}

}  // namespace

Run add_gait(CLI::App& app) {
  auto o = std::make_shared<GaitCliOptions>();
  CLI::App* sub = app.add_subcommand("gait", "Find a periodic gait (Poincaré fixed point, Newton) and its stability (eigenvalues)");
  sub->add_option("FILE", o->file, "Hybrid system file (.yaml, docs/hybrid-format.md) or compiled system (.eomc, eom compile)")->required();
  sub->add_option("--q0", o->q0, "Initial guess, configuration (default: the file's 'initial:')");
  sub->add_option("--qd0", o->qd0, "Initial guess, velocity");
  sub->add_option("--tolerance", o->tolerance, "|P(z) - z| at the fixed point (default 1e-10)")->check(positive_number());
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--plot", o->plot, "Plot the map's convergence from nearby starts to an .svg file");
  sub->add_option("--plot-steps", o->plot_steps, "Steps of the map in the plot (default 12)")->check(CLI::Range(1, 1000));
  sub->add_option("--set", o->set, "Override model parameters: m_H=12");
  add_checks_option(sub, o->checks, " on the orbit found");
  sub->footer("The section: just after the impact into the first domain; the held contacts fix the dependent coordinates.\n"
              "The orbit found is run once with the physical checks (docs/hybrid-format.md#checks): one it breaks is never stable.\n"
              "Exit status 2 on bad input, when Newton's method does not converge, or when the orbit breaks a check under 'error'.");
  return [o, sub] {
    if (sub->parsed()) run_gait(*o);
  };
}

}  // namespace eom::cli
