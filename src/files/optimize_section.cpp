// A hybrid file's `optimize:` section (docs/optimization.md) to a GaitDesign.
#include "optimize_section.hpp"

#include <limits>

#include "eom/core/error.hpp"

namespace eom {
namespace {

using namespace hybrid_reader;

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<std::string> kOptimizeKeys = {"phases", "bounds", "speed", "contacts", "constraints", "cost", "periodic_except",
                                                "guess", "solver"};
const std::vector<std::string> kPhaseKeys = {"domain", "intervals", "transcription", "duration", "step", "clearance", "hzd"};
const std::vector<std::string> kHzdKeys = {"phase", "degree", "as"};
const std::vector<std::string> kClearanceKeys = {"contact", "height", "at"};
const std::vector<std::string> kBoundsKeys = {"q", "qd", "u"};
const std::vector<std::string> kContactKeys = {"min_normal_force", "friction"};
const std::vector<std::string> kConstraintKeys = {"name", "expression", "bounds", "phase"};
const std::vector<std::string> kCostKeys = {"input", "integrand", "integrand_weight", "transport"};
const std::vector<std::string> kGuessKeys = {"start", "end"};
const std::vector<std::string> kSolverKeys = {"tolerance", "max_iterations", "max_seconds"};

// a value, or [lower, upper]: a range (a single value v: [v, v], or with `symmetric` [-v, v])
std::pair<double, double> range(const Reader& r, const YAML::Node& node, const std::string& what, bool symmetric) {
  std::pair<double, double> out;
  if (node.IsSequence()) {
    if (node.size() != 2) r.fail(node, what + " must be a value or [lower, upper]");
    out = {number(r, node[0], what), number(r, node[1], what)};
  } else {
    const double v = number(r, node, what);
    out = symmetric ? std::pair{-std::abs(v), std::abs(v)} : std::pair{v, v};
  }
  if (out.first > out.second) r.fail(node, fmt::format("{}: the lower bound {:.6g} is above the upper {:.6g}", what, out.first, out.second));
  return out;
}

// {name: [lo, hi], ...} (or `all`) into per-entry bounds
void named_bounds(const Reader& r, const YAML::Node& node, const std::string& what, const std::vector<std::string>& names,
                  Eigen::VectorXd& lo, Eigen::VectorXd& up) {
  const int n = static_cast<int>(names.size());
  lo = Eigen::VectorXd::Constant(n, -kInf), up = Eigen::VectorXd::Constant(n, kInf);
  if (!node.IsMap()) {
    const auto [a, b] = range(r, node, what, true);
    lo.setConstant(a), up.setConstant(b);
    return;
  }
  for (const auto& item : node) {
    const std::string key = r.text(item.first, what + " name");
    const auto [a, b] = range(r, item.second, what + " of " + key, true);
    if (key == "all") {
      lo = lo.cwiseMax(a), up = up.cwiseMin(b);
      continue;
    }
    const auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) r.fail(item.first, "no " + what + " '" + key + "'" + did_you_mean(key, names));
    const auto k = it - names.begin();
    lo[k] = a, up[k] = b;
  }
}

Eigen::VectorXd state(const Reader& r, const YAML::Node& node, const std::string& what, int size) { return numbers(r, node, what, size); }

}  // namespace

GaitDesign read_optimize_section(const Reader& r, const YAML::Node& node, const HybridFile& file, const SymbolTable& table) {
  const HybridSystem& s = file.system;
  const Model& m = s.model;
  r.expect_map(node, "the optimize section", kOptimizeKeys);
  GaitDesign design;
  GaitProblem& p = design.problem;
  p.system = s;

  // the symbols of expressions: t, q, qd (NAMEdot), u1..u<nu>, and the file's parameters
  SymbolTable symbols = table;
  std::vector<GiNaC::symbol> inputs{GiNaC::symbol("t")};
  symbols["t"] = inputs[0];
  for (const std::string& c : m.coordinate_name) inputs.push_back(GiNaC::ex_to<GiNaC::symbol>(symbols.at(c)));
  for (const std::string& c : m.coordinate_name) inputs.push_back(GiNaC::ex_to<GiNaC::symbol>(symbols.at(c + "dot")));
  for (int k = 0; k < m.nu; ++k) {
    inputs.emplace_back("u" + std::to_string(k + 1));
    symbols["u" + std::to_string(k + 1)] = inputs.back();
  }
  const auto compiled = [&](const YAML::Node& n, const std::string& what) {
    const GiNaC::ex e = r.expression(n, what, symbols);
    try {
      return compile_with_gradient(e, inputs);
    } catch (const ArgumentError& err) {
      r.fail(n, what + ": " + err.what());
    }
  };

  // phases: by default the initial domain, then wherever its transitions lead, back to it
  std::vector<YAML::Node> phase_nodes;
  if (node["phases"]) {
    if (!node["phases"].IsSequence() || node["phases"].size() == 0) r.fail(node["phases"], "phases must be a list of domains' phases");
    for (const auto& n : node["phases"]) phase_nodes.push_back(n);
  }
  const auto transition_from = [&](int domain, const YAML::Node& where) {
    for (std::size_t t = 0; t < s.transitions.size(); ++t) {
      if (s.transitions[t].from == domain) return static_cast<int>(t);
    }
    r.fail(where, "domain '" + s.domains[static_cast<std::size_t>(domain)].name + "' has no transition out of it to end its phase");
  };
  if (phase_nodes.empty()) {
    GaitPhase ph;
    ph.domain = file.initial_domain;
    ph.transition = transition_from(ph.domain, node);
    p.phases.push_back(ph);
  }
  for (const YAML::Node& n : phase_nodes) {
    r.expect_map(n, "a phase", kPhaseKeys);
    GaitPhase ph;
    ph.domain = n["domain"] ? domain_index(r, n["domain"], s.domains) : file.initial_domain;
    ph.transition = transition_from(ph.domain, n);
    if (n["intervals"]) ph.intervals = whole_number(r, n["intervals"], "intervals", 1, 10000);
    if (n["transcription"]) {
      const std::string t = r.text(n["transcription"], "transcription");
      if (!transcription_from_name(t, ph.transcription))
        r.fail(n["transcription"], "unknown transcription '" + t + "'" + did_you_mean(t, {"hermite_simpson", "trapezoidal"}) +
                                       "; the transcriptions are hermite_simpson and trapezoidal");
    }
    if (!n["duration"]) r.fail(n, "a phase needs its duration: a value (fixed) or [min, max] (free within them)");
    std::tie(ph.duration_min, ph.duration_max) = range(r, n["duration"], "duration", false);
    if (!(ph.duration_min > 0)) r.fail(n["duration"], "a duration must be positive");
    if (n["step"]) std::tie(ph.step_min, ph.step_max) = range(r, n["step"], "step", false);
    if (n["clearance"]) {
      std::vector<YAML::Node> items;
      if (n["clearance"].IsSequence()) {
        for (const auto& c : n["clearance"]) items.push_back(c);
      } else {
        items.push_back(n["clearance"]);
      }
      for (const YAML::Node& c : items) {
        r.expect_map(c, "a clearance", kClearanceKeys);
        if (!c["contact"] || !c["height"]) r.fail(c, "a clearance needs a contact and a height");
        Clearance cl;
        const std::string name = r.text(c["contact"], "clearance contact");
        cl.contact = m.contact_index(name);
        if (cl.contact < 0) r.fail(c["contact"], "no contact '" + name + "'" + did_you_mean(name, m.contact_name));
        cl.height = number(r, c["height"], "clearance height");
        if (c["at"] && c["at"].IsScalar() && c["at"].Scalar() == "all") {
          cl.at = -1;  // every node
        } else if (c["at"]) {
          cl.at = number(r, c["at"], "clearance 'at'");
          if (!(cl.at >= 0 && cl.at <= 1)) r.fail(c["at"], "'at' is a fraction of the phase, from 0 to 1, or all");
        }
        ph.clearance.push_back(cl);
      }
    }
    if (n["hzd"]) {
      const YAML::Node hz = n["hzd"];
      r.expect_map(hz, "the phase's virtual constraints", kHzdKeys);
      if (!hz["phase"]) r.fail(hz, "hzd needs 'phase': theta(q), growing over the step");
      const std::vector<GiNaC::symbol> q(inputs.begin() + 1, inputs.begin() + 1 + m.nq);
      SymbolTable q_only = table;
      for (const std::string& c : m.coordinate_name) q_only.erase(c + "dot");
      const GiNaC::ex theta = r.expression(hz["phase"], "hzd phase", q_only);
      try {
        ph.hzd_phase = compile_with_gradient(theta, q);
      } catch (const ArgumentError& e) {
        r.fail(hz["phase"], std::string("hzd phase: ") + e.what());
      }
      ph.hzd_phase_text = r.text(hz["phase"], "hzd phase");
      int degree = 5;
      if (hz["degree"]) {
        const double v = number(r, hz["degree"], "Bezier degree");
        if (v != std::floor(v) || v < 1 || v > 20) r.fail(hz["degree"], fmt::format("the Bezier degree must be a whole number from 1 to 20, not {:.6g}", v));
        degree = static_cast<int>(v);
      }
      const std::string as = hz["as"] ? r.text(hz["as"], "hzd 'as'") : "variables";
      if (as == "variables") {
        ph.hzd_degree = degree;
      } else if (as == "fit") {
        ph.hzd_fit_degree = degree;
      } else {
        r.fail(hz["as"], "unknown 'as: " + as + "'" + did_you_mean(as, {"variables", "fit"}) +
                             "; variables (the coefficients are optimised, FROST's formulation) or fit (a controller fitted to the free optimum)");
      }
    }
    p.phases.push_back(ph);
  }
  // the phases must follow the transitions round the cycle
  for (std::size_t k = 0; k < p.phases.size(); ++k) {
    const Transition& tr = s.transitions[static_cast<std::size_t>(p.phases[k].transition)];
    const int next = p.phases[(k + 1) % p.phases.size()].domain;
    if (tr.to != next) {
      r.fail(phase_nodes.empty() ? node : phase_nodes[k],
             "the transition out of '" + s.domains[static_cast<std::size_t>(p.phases[k].domain)].name + "' leads to '" +
                 s.domains[static_cast<std::size_t>(tr.to)].name + "', not to the next phase's domain '" +
                 s.domains[static_cast<std::size_t>(next)].name + "'");
    }
  }

  if (node["bounds"]) {
    const YAML::Node b = node["bounds"];
    r.expect_map(b, "the bounds", kBoundsKeys);
    if (b["q"]) {
      named_bounds(r, b["q"], "coordinate", m.coordinate_name, p.q_lower, p.q_upper);
      p.q_lower = p.q_lower.cwiseMax(m.position_lower), p.q_upper = p.q_upper.cwiseMin(m.position_upper);
    }
    std::vector<std::string> rates;
    for (const std::string& c : m.coordinate_name) rates.push_back(c + "dot");
    if (b["qd"]) named_bounds(r, b["qd"], "velocity", rates, p.qd_lower, p.qd_upper);
    std::vector<std::string> us;
    for (int k = 0; k < m.nu; ++k) us.push_back("u" + std::to_string(k + 1));
    if (b["u"]) named_bounds(r, b["u"], "input", us, p.u_lower, p.u_upper);
  }
  if (node["speed"]) std::tie(p.speed_min, p.speed_max) = range(r, node["speed"], "speed", false);
  if (node["contacts"]) {
    const YAML::Node c = node["contacts"];
    r.expect_map(c, "the contacts' conditions", kContactKeys);
    if (c["min_normal_force"]) {
      const std::string v = c["min_normal_force"].IsScalar() ? c["min_normal_force"].Scalar() : "";
      p.min_normal_force = v == "none" ? -kInf : number(r, c["min_normal_force"], "min_normal_force");
    }
    if (c["friction"]) p.friction_cone = boolean(r, c["friction"], "friction");
  }
  if (node["constraints"]) {
    if (!node["constraints"].IsSequence()) r.fail(node["constraints"], "constraints must be a list");
    for (const auto& c : node["constraints"]) {
      r.expect_map(c, "a constraint", kConstraintKeys);
      if (!c["expression"] || !c["bounds"]) r.fail(c, "a constraint needs an expression and its bounds");
      PathConstraint pc;
      pc.name = c["name"] ? r.text(c["name"], "constraint name") : r.text(c["expression"], "constraint expression");
      pc.program = compiled(c["expression"], "constraint '" + pc.name + "'");
      std::tie(pc.lower, pc.upper) = range(r, c["bounds"], "bounds of '" + pc.name + "'", true);
      if (c["phase"]) {
        const int d = domain_index(r, c["phase"], s.domains);
        pc.phase = -1;
        for (std::size_t k = 0; k < p.phases.size(); ++k) {
          if (p.phases[k].domain == d) pc.phase = static_cast<int>(k);
        }
        if (pc.phase < 0) r.fail(c["phase"], "no phase of the gait is in that domain");
      }
      p.constraints.push_back(pc);
    }
  }
  if (node["cost"]) {
    const YAML::Node c = node["cost"];
    r.expect_map(c, "the cost", kCostKeys);
    if (c["input"]) p.objective.input_weight = bounded(r, c["input"], "the weight of |u|^2", 0, false);
    if (c["integrand_weight"] && !c["integrand"]) r.fail(c["integrand_weight"], "integrand_weight weighs an 'integrand', which the cost has not");
    if (!c["transport"]) {
      if (c["integrand"]) p.objective.integrand = compiled(c["integrand"], "the cost's integrand");
      if (c["integrand_weight"]) p.objective.integrand_weight = number(r, c["integrand_weight"], "integrand_weight");
    } else {
      // the actuators' positive and negative work per weight, sum_i |u_i (B^T qd)_i| / (m g), smoothed
      // as sqrt(x^2 + eps^2) with eps = 1e-3 W: the cost of transport times the distance, the same
      // minimiser where the problem fixes the distance (a step, or a speed and a duration)
      const double w = bounded(r, c["transport"], "the weight of the actuators' work", 0, false);
      const double weight = m.total_mass() * m.gravity.norm();
      if (m.nu == 0) r.fail(c["transport"], "the cost of transport needs inputs; the model has none ('actuated:')");
      if (!(weight > 0)) r.fail(c["transport"], "the cost of transport needs a robot with weight (mass and gravity)");
      GiNaC::ex work = 0;
      const GiNaC::ex eps2 = GiNaC::numeric(1, 1000000);
      for (int k = 0; k < m.nu; ++k) {
        GiNaC::ex rate = 0;
        for (int j = 0; j < m.nv; ++j) {
          const double b = m.input_matrix(j, k);
          if (b != 0) rate += GiNaC::numeric(b) * inputs[static_cast<std::size_t>(1 + m.nq + j)];
        }
        const GiNaC::ex power = inputs[static_cast<std::size_t>(1 + m.nq + m.nv + k)] * rate;
        work += GiNaC::sqrt(GiNaC::pow(power, 2) + eps2);
      }
      GiNaC::ex integrand = GiNaC::numeric(w / weight) * work;
      if (c["integrand"]) {
        const double w2 = c["integrand_weight"] ? number(r, c["integrand_weight"], "integrand_weight") : 1.0;
        integrand += GiNaC::numeric(w2) * r.expression(c["integrand"], "the cost's integrand", symbols);
      }
      try {
        p.objective.integrand = compile_with_gradient(integrand, inputs);
      } catch (const ArgumentError& err) {
        r.fail(c, std::string("the cost: ") + err.what());
      }
      p.objective.integrand_weight = 1;
    }
  }
  if (node["periodic_except"]) {
    p.periodic_except_given = true;
    const YAML::Node e = node["periodic_except"];
    if (!e.IsSequence()) r.fail(e, "periodic_except must be a list of coordinates");
    for (const auto& item : e) {
      const std::string name = r.text(item, "coordinate");
      const int j = m.coordinate_index(name);
      if (j < 0) r.fail(item, "no coordinate '" + name + "'" + did_you_mean(name, m.coordinate_name));
      p.periodic_except.push_back(j);
    }
  }
  if (node["guess"]) {
    const YAML::Node g = node["guess"];
    if (g.IsScalar()) {
      // the file's own motion: its controllers from its initial state, one cycle
      const std::string how = r.text(g, "guess");
      if (how != "simulation") {
        r.fail(g, "the guess is {start: q, end: q} (a straight line) or 'simulation' (one cycle of the file's own motion), not '" + how + "'");
      }
      if (file.q0.size() == 0) r.fail(g, "a guess from simulation starts from the file's initial state: give 'initial: {q, qd}'");
      try {
        design.guess = simulation_guess(p, file.q0, file.qd0, file.options);
      } catch (const ArgumentError& e) {
        r.fail(g, e.what());
      } catch (const std::exception& e) {  // the run broke a physical check or the integrator failed
        r.fail(g, std::string("optimize: guess simulation: ") + e.what() + "; give a guess: {start, end}");
      }
    } else {
      r.expect_map(g, "the guess", kGuessKeys);
      if (!g["start"] || !g["end"]) r.fail(g, "the guess needs a start and an end configuration");
      design.guess = straight_line_guess(p, state(r, g["start"], "guess start", m.nq), state(r, g["end"], "guess end", m.nq));
    }
    design.has_guess = true;
  }
  if (node["solver"]) {
    const YAML::Node sv = node["solver"];
    r.expect_map(sv, "the solver settings", kSolverKeys);
    if (sv["tolerance"]) design.solver.tolerance = bounded(r, sv["tolerance"], "tolerance", 0, true);
    if (sv["max_iterations"]) {
      const double v = bounded(r, sv["max_iterations"], "max_iterations", 0, false);
      if (v != std::floor(v) || v > 1e6) r.fail(sv["max_iterations"], "max_iterations must be a whole number up to 1000000");
      design.solver.max_iterations = static_cast<int>(v);
    }
    if (sv["max_seconds"]) design.solver.max_seconds = bounded(r, sv["max_seconds"], "max_seconds", 0, true);
  }
  try {
    GaitProgram check(p);  // what the program refuses, at the section's line
  } catch (const ArgumentError& e) {
    r.fail(node, e.what());
  }
  return design;
}

}  // namespace eom
