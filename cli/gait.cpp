// eom gait: a periodic orbit of a hybrid system — the fixed point of its
// Poincaré map on the section after the impact, by Newton's method — with
// its period, step length, speed and the map's eigenvalues (stability).
#include <complex>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/io/hybrid_file.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "output_file.hpp"
#include "text_table.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct GaitCliOptions {
  std::string file;
  std::string q0, qd0;
  double tolerance = 1e-10;
  std::string format = "text";
  std::vector<std::string> set;
};

void run_gait(const GaitCliOptions& o) {
  HybridFile h = read_hybrid_yaml(o.file, parse_overrides(o.set));
  const Model& model = h.system.model;
  set_initial_state(h, o.q0, o.qd0, "initial guess");
  GaitOptions options;
  options.tolerance = o.tolerance;
  PeriodicGait g;
  try {
    g = find_periodic_gait(h.system, h.initial_domain, h.q0, h.qd0, options);
  } catch (const ArgumentError& e) {
    throw InputError({o.file, 0}, e.what());
  } catch (const IntegrationError& e) {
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
  j["stable"] = g.stable;
  j["iterations"] = g.iterations;
  j["residuals"] = g.residuals;
  if (o.format == "json") {
    write_output("", j.dump(2) + "\n");
    return;
  }
  std::ostringstream t;
  t << fmt::format("periodic gait of {} ({}): Newton converged in {} iterations (|P(z) - z| = {:.2e})\n\n", model.name, o.file,
                   g.iterations, g.residuals.empty() ? 0.0 : g.residuals.back());
  t << "fixed point on the section after the impact:\n";
  for (std::size_t k = 0; k < names.size(); ++k) t << fmt::format("  {:<10} {: .10f}\n", names[k], g.z[static_cast<Eigen::Index>(k)]);
  t << fmt::format("\nperiod {:.6f} s, step length {:.6f} m, speed {:.6f} m/s\n\n", g.period, g.step_length, g.speed);
  t << "eigenvalues of the Poincaré map's Jacobian:\n";
  for (Eigen::Index k = 0; k < g.eigenvalues.size(); ++k) {
    const std::complex<double> l = g.eigenvalues[k];
    t << fmt::format("  {: .6f}{}  |{:.6f}|\n", l.real(), std::abs(l.imag()) > 1e-12 ? fmt::format(" {:+.6f}i", l.imag()) : std::string(),
                     std::abs(l));
  }
  t << fmt::format("\n{}: spectral radius {:.6f} {} 1\n", g.stable ? "stable" : "unstable", g.spectral_radius, g.stable ? "<" : ">=");
  write_output("", t.str());
}

}  // namespace

Run add_gait(CLI::App& app) {
  auto o = std::make_shared<GaitCliOptions>();
  CLI::App* sub = app.add_subcommand("gait", "Find a periodic gait (Poincaré fixed point, Newton) and its stability (eigenvalues)");
  sub->add_option("FILE", o->file, "Hybrid system file (.yaml), see docs/hybrid-format.md")->required();
  sub->add_option("--q0", o->q0, "Initial guess, configuration (default: the file's 'initial:')");
  sub->add_option("--qd0", o->qd0, "Initial guess, velocity");
  sub->add_option("--tolerance", o->tolerance, "|P(z) - z| at the fixed point (default 1e-10)")->check(CLI::PositiveNumber);
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--set", o->set, "Override model parameters: m_H=12");
  sub->footer("The section: just after the impact into the first domain; the held contacts fix the dependent coordinates.\n"
              "Exit status 2 on bad input or when Newton's method does not converge.");
  return [o, sub] {
    if (sub->parsed()) run_gait(*o);
  };
}

}  // namespace eom::cli
