// eom trajectory: cubic (Hermite) and quintic segments, and cubic splines
// through via points, for one or several joints; coefficients, samples, plot.
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eom/core/error.hpp"
#include "eom/plot/svg_plot.hpp"
#include "eom/symbolic/expression_printer.hpp"
#include "eom/trajectory/polynomial.hpp"
#include "output_file.hpp"
#include "values.hpp"

namespace eom::cli {
namespace {

struct TrajectoryOptions {
  std::string q0, qf, qd0, qdf, qdd0, qddf, tf;
  std::string names;
  std::string times, points, velocities;
  bool heuristic = false, natural = false, clamped = false;
  std::string format = "text", plot, output;
  int samples = 0;
};

// One vector per joint: "0 1 2" (one joint) or "0 1 2; 3 4 5" (two joints).
std::vector<std::vector<double>> parse_rows(const std::string& option, const std::string& text) {
  std::vector<std::vector<double>> out;
  std::stringstream in(text);
  std::string row;
  while (std::getline(in, row, ';')) {
    std::vector<std::string> names;
    const std::size_t n = split_values(row).size();
    for (std::size_t k = 0; k < n; ++k) names.push_back("value " + std::to_string(k + 1));
    const Eigen::VectorXd v = parse_vector(option, row, names);
    out.emplace_back(v.data(), v.data() + v.size());
  }
  return out;
}

std::vector<double> parse_joint_values(const std::string& option, const std::string& text, std::size_t joints, double fallback) {
  if (text.empty()) return std::vector<double>(joints, fallback);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < joints; ++k) names.push_back("joint " + std::to_string(k + 1));
  const Eigen::VectorXd v = parse_vector(option, text, names);
  return {v.data(), v.data() + v.size()};
}

double parse_scalar(const std::string& option, const std::string& text) {
  return parse_vector(option, text, {"value"})[0];
}

// The Hermite basis and the cubic's coefficients, derived (seed 002 problem 3).
std::string hermite_report() {
  const GiNaC::symbol t("t"), tf("tf"), th0("th0"), thf("thf"), thd0("thd0"), thdf("thdf");
  const ExpressionPrinter p(Syntax::kText, {t, tf, th0, thf, thd0, thdf});
  // f_i: cubic a0 + a1 t + a2 t^2 + a3 t^3 with the end values e_i of (f(0), f(1), f'(0), f'(1))
  GiNaC::symbol a0("a0"), a1("a1"), a2("a2"), a3("a3");
  const GiNaC::ex f = a0 + a1 * t + a2 * t * t + a3 * t * t * t;
  std::vector<GiNaC::ex> basis;
  for (int i = 0; i < 4; ++i) {
    const int e[4] = {i == 0, i == 1, i == 2, i == 3};
    const GiNaC::lst equations{f.subs(t == 0) == e[0], f.subs(t == 1) == e[1], f.diff(t).subs(t == 0) == e[2],
                               f.diff(t).subs(t == 1) == e[3]};
    basis.push_back(f.subs(GiNaC::lsolve(equations, GiNaC::lst{a0, a1, a2, a3})).expand());
  }
  std::string out = "Hermite basis on [0, 1]:\n";
  for (int i = 0; i < 4; ++i) out += fmt::format("  f{}(t) = {}\n", i, p.print(basis[i]));
  // g_i on [0, tf]: f_i(t/tf), with the velocity terms scaled by tf
  std::vector<GiNaC::ex> g;
  for (int i = 0; i < 4; ++i) g.push_back(((i >= 2 ? GiNaC::ex(tf) : GiNaC::ex(1)) * basis[i].subs(t == t / tf)).expand());
  out += "Hermite basis on [0, tf]:\n";
  for (int i = 0; i < 4; ++i) out += fmt::format("  g{}(t) = {}\n", i, p.print(g[i]));
  const GiNaC::ex theta = (th0 * g[0] + thf * g[1] + thd0 * g[2] + thdf * g[3]).expand();
  out += "theta(t) = th0 g0(t) + thf g1(t) + thd0 g2(t) + thdf g3(t) = a0 + a1 t + a2 t^2 + a3 t^3 with\n";
  for (int k = 0; k < 4; ++k) out += fmt::format("  a{} = {}\n", k, p.print(theta.coeff(t, k).expand()));
  return out;
}

void emit(const TrajectoryOptions& o, const std::vector<Trajectory>& joints, const std::vector<double>& knots,
          const std::string& kind, std::string text) {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (const PolynomialSegment& s : joints[j].segments) {
      for (double a : s.a) {
        if (!std::isfinite(a)) {
          throw InputError({"--tf", 0}, fmt::format("joint {}: the coefficients overflow double precision on [{:g}, {:g}]; "
                                                    "the times are too close together", j + 1, s.t0, s.t1));
        }
      }
    }
  }
  const double t0 = joints.front().start(), t1 = joints.front().end();
  const int n = o.samples > 1 ? o.samples : 201;
  std::vector<double> ts;
  for (int i = 0; i < n; ++i) ts.push_back(t0 + (t1 - t0) * i / (n - 1));
  // names: --names, else q1, q2, ... (as in the CSV header)
  std::vector<std::string> names = split_values(o.names);  // commas or spaces
  if (!names.empty() && names.size() != joints.size()) {
    throw InputError({"--names", 0}, fmt::format("expected {} names, one per joint, got {}", joints.size(), names.size()));
  }
  for (std::size_t j = names.size(); j < joints.size(); ++j) names.push_back("q" + std::to_string(j + 1));
  // samples of each joint's q, qd, qdd; round-off below 1e-12 of a column's
  // largest value printed as the zero it is (2.2e-16 is not a result)
  const auto sampled = [&](const Trajectory& tr, int derivative, const std::vector<double>& at) {
    std::vector<double> v;
    for (double t : at) v.push_back(derivative == 0 ? tr.position(t) : derivative == 1 ? tr.velocity(t) : tr.acceleration(t));
    double largest = 0;
    for (double x : v) largest = std::max(largest, std::abs(x));
    for (double& x : v) x = std::abs(x) <= 1e-12 * largest ? 0.0 : x;
    return v;
  };

  if (!o.plot.empty()) {
    // the plot's own resolution: smooth curves whatever --samples says
    std::vector<double> fine;
    for (int i = 0; i < 501; ++i) fine.push_back(t0 + (t1 - t0) * i / 500);
    Plot plot;
    plot.title = kind + " trajectory" + (knots.size() > 2 ? fmt::format(", {} knots (dashed)", knots.size()) : "");
    plot.x_label = "t (s)";
    plot.x = fine;
    plot.markers = knots;
    const char* labels[3] = {"position q (rad or m)", "velocity dq/dt (per s)", "acceleration (per s^2)"};
    for (int d = 0; d < 3; ++d) {
      PlotPanel panel{labels[d], {}, ""};
      for (std::size_t j = 0; j < joints.size(); ++j) panel.series.push_back(PlotSeries{names[j], sampled(joints[j], d, fine), {}});
      plot.panels.push_back(panel);
    }
    write_output(o.plot, svg_plot(plot));
  }

  nlohmann::json coefficients = nlohmann::json::array();
  for (const Trajectory& tr : joints) {
    nlohmann::json segments = nlohmann::json::array();
    for (const PolynomialSegment& s : tr.segments) segments.push_back({{"t0", s.t0}, {"t1", s.t1}, {"a", s.a}});
    coefficients.push_back(segments);
  }
  if (o.format == "json") {
    nlohmann::json j;
    j["kind"] = kind;
    j["segments"] = coefficients;
    if (o.samples > 1) {
      j["t"] = ts;
      j["names"] = names;
      for (const char* key : {"q", "qd", "qdd"}) j[key] = nlohmann::json::array();
      for (const Trajectory& tr : joints) {
        j["q"].push_back(sampled(tr, 0, ts));
        j["qd"].push_back(sampled(tr, 1, ts));
        j["qdd"].push_back(sampled(tr, 2, ts));
      }
    }
    write_output(o.output, j.dump(2) + "\n");
    return;
  }
  // the samples as columns: t, then q, qd, qdd of each joint
  std::vector<std::vector<double>> columns;
  for (const Trajectory& tr : joints) {
    for (int d = 0; d < 3; ++d) columns.push_back(sampled(tr, d, ts));
  }
  if (o.format == "csv") {
    std::string csv = "t";
    for (const std::string& name : names) csv += fmt::format(",{0},{0}dot,{0}ddot", name);
    csv += "\n";
    for (std::size_t i = 0; i < ts.size(); ++i) {
      csv += fmt::format("{:.9g}", ts[i]);
      for (const auto& c : columns) csv += fmt::format(",{:.9g}", c[i]);
      csv += "\n";
    }
    write_output(o.output, csv);
    return;
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    text += fmt::format("\njoint {}: q(t) = a0 + a1 (t - t0) + a2 (t - t0)^2 + ... on each segment\n", j + 1);
    for (const PolynomialSegment& s : joints[j].segments) {
      std::string a;
      for (std::size_t k = 0; k < s.a.size(); ++k) a += fmt::format("  a{} = {:.6g}", k, s.a[k]);
      text += fmt::format("  [{:g}, {:g}]{}\n", s.t0, s.t1, a);
    }
  }
  if (o.samples > 1) {
    text += "\n      t";
    for (const std::string& name : names) text += fmt::format("  {:>10}  {:>10}  {:>10}", name, name + "dot", name + "ddot");
    text += "\n";
    for (std::size_t i = 0; i < ts.size(); ++i) {
      text += fmt::format("{:7.4f}", ts[i]);
      for (const auto& c : columns) text += fmt::format("  {:10.5f}", c[i]);
      text += "\n";
    }
  }
  if (!o.plot.empty()) report_after_commit("plot written to " + o.plot);
  write_output(o.output, text);
}

void run_segment(const TrajectoryOptions& o, bool quintic) {
  std::vector<std::string> q0_words = split_values(o.q0);
  const std::size_t joints = q0_words.size();
  const std::vector<double> q0 = parse_joint_values("--q0", o.q0, joints, 0), qf = parse_joint_values("--qf", o.qf, joints, 0);
  const std::vector<double> v0 = parse_joint_values("--qd0", o.qd0, joints, 0), vf = parse_joint_values("--qdf", o.qdf, joints, 0);
  const std::vector<double> a0 = parse_joint_values("--qdd0", o.qdd0, joints, 0), af = parse_joint_values("--qddf", o.qddf, joints, 0);
  const double tf = parse_scalar("--tf", o.tf);
  if (!(tf > 0)) throw InputError({"--tf", 0}, fmt::format("the final time must be positive, got {}", tf));
  std::vector<Trajectory> out;
  for (std::size_t j = 0; j < joints; ++j) {
    out.push_back({{quintic ? quintic_segment(0, tf, q0[j], qf[j], v0[j], vf[j], a0[j], af[j])
                            : cubic_segment(0, tf, q0[j], qf[j], v0[j], vf[j])}});
  }
  emit(o, out, {0, tf}, quintic ? "quintic" : "cubic", quintic ? "" : hermite_report());
}

void run_spline(const TrajectoryOptions& o) {
  const std::vector<std::vector<double>> times_rows = parse_rows("--times", o.times);
  if (times_rows.size() != 1) throw InputError({"--times", 0}, "give one row of times, shared by all joints");
  const std::vector<double>& times = times_rows[0];
  const std::vector<std::vector<double>> points = parse_rows("--points", o.points);
  const int modes = (!o.velocities.empty()) + o.heuristic + o.natural + o.clamped;
  if (modes != 1) {
    throw InputError({"--velocities", 0}, "choose one way to get the knot velocities: --velocities, --heuristic, --natural or --clamped");
  }
  std::vector<std::vector<double>> velocities;
  if (!o.velocities.empty()) velocities = parse_rows("--velocities", o.velocities);
  const std::vector<double> v0 = parse_joint_values("--qd0", o.qd0, points.size(), 0), vf = parse_joint_values("--qdf", o.qdf, points.size(), 0);
  std::vector<Trajectory> out;
  for (std::size_t j = 0; j < points.size(); ++j) {
    try {
      std::vector<double> v;
      if (!o.velocities.empty()) {
        if (velocities.size() != points.size()) throw InputError({"--velocities", 0}, "one row of velocities per row of points");
        v = velocities[j];
      } else if (o.heuristic) {
        v = heuristic_velocities(times, points[j], v0[j], vf[j]);
      } else {
        v = c2_velocities(times, points[j], o.natural, v0[j], vf[j]);
      }
      out.push_back(cubic_spline(times, points[j], v));
    } catch (const std::invalid_argument& e) {
      throw InputError({"--times", 0}, e.what());
    }
  }
  const char* kind = o.heuristic ? "cubic spline (Craig's heuristic velocities)"
                     : o.natural ? "natural C2 cubic spline"
                     : o.clamped ? "clamped C2 cubic spline"
                                 : "cubic spline (given velocities)";
  emit(o, out, times, kind, "");
}

void add_output_options(CLI::App* s, TrajectoryOptions& o) {
  s->add_option("--samples", o.samples, "Also print this many samples of (t, q, qd, qdd)")->check(CLI::Range(2, 1000000));
  s->add_option("--format", o.format, "text, json or csv (csv: samples, 201 unless --samples)")->check(CLI::IsMember({"text", "json", "csv"}));
  s->add_option("--plot", o.plot, "Write an SVG plot of position, velocity and acceleration against time (its own resolution)");
  s->add_option("--names", o.names, "Names of the joints, for legends and columns: shoulder,elbow (default q1, q2, ...)");
  s->add_option("-o,--output", o.output, "Write the printout to this file");
}

}  // namespace

Run add_trajectory(CLI::App& app) {
  auto o = std::make_shared<TrajectoryOptions>();
  CLI::App* sub = app.add_subcommand("trajectory", "Joint trajectories: cubic and quintic segments, cubic splines; samples and plots");
  sub->require_subcommand(1);
  CLI::App* cubic = sub->add_subcommand("cubic", "Cubic from (q0, qd0) at 0 to (qf, qdf) at tf, with the Hermite basis");
  CLI::App* quintic = sub->add_subcommand("quintic", "Quintic that also meets accelerations qdd0, qddf");
  for (CLI::App* s : {cubic, quintic}) {
    s->add_option("--q0", o->q0, "Start positions, one per joint")->required();
    s->add_option("--qf", o->qf, "Final positions")->required();
    s->add_option("--qd0", o->qd0, "Start velocities (default 0)");
    s->add_option("--qdf", o->qdf, "Final velocities (default 0)");
    s->add_option("--tf", o->tf, "Duration, s")->required();
    add_output_options(s, *o);
  }
  quintic->add_option("--qdd0", o->qdd0, "Start accelerations (default 0)");
  quintic->add_option("--qddf", o->qddf, "Final accelerations (default 0)");
  CLI::App* spline = sub->add_subcommand("spline", "Cubic spline through via points");
  spline->add_option("--times", o->times, "Knot times, increasing")->required();
  spline->add_option("--points", o->points, "Knot positions; one row per joint, rows separated by ';'")->required();
  spline->add_option("--velocities", o->velocities, "Knot velocities, as --points");
  spline->add_flag("--heuristic", o->heuristic, "Craig's heuristic knot velocities (ends from --qd0, --qdf)");
  spline->add_flag("--natural", o->natural, "C2 spline with zero end accelerations");
  spline->add_flag("--clamped", o->clamped, "C2 spline with end velocities --qd0, --qdf");
  spline->add_option("--qd0", o->qd0, "Start velocity per joint (heuristic, clamped; default 0)");
  spline->add_option("--qdf", o->qdf, "End velocity per joint (heuristic, clamped; default 0)");
  add_output_options(spline, *o);
  return [o, cubic, quintic, spline] {
    if (cubic->parsed()) run_segment(*o, false);
    if (quintic->parsed()) run_segment(*o, true);
    if (spline->parsed()) run_spline(*o);
  };
}

}  // namespace eom::cli
