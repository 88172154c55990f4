// A hybrid system as numbers and compiled programs: what `eom compile` writes
// from a hybrid file, so that a program linked to eom::simulation alone (no
// computer algebra, no YAML) can simulate it and find its gaits. MuJoCo's MJB
// is the precedent. The file is JSON (docs/hybrid-format.md, "Compiled
// systems"): {"format": "eom compiled system", "version": 1, ...}, every
// number to full precision (non-finite ones as "inf", "-inf", "nan").
#pragma once

#include <string>

#include "eom/simulation/hybrid_system.hpp"

namespace eom {

/// The format version this eom writes and reads.
inline constexpr int kCompiledSystemVersion = 1;

struct CompiledSystem {
  std::string source;       // the hybrid file it was compiled from, as given
  HybridSystem system;
  int initial_domain = 0;
  Eigen::VectorXd q0, qd0;  // the file's start; empty when it gives none
  SimulationOptions options;  // t_final, sample_dt, max_events, integrator, budgets (not progress)
};

/// The system as the file's text.
std::string compiled_system_text(const CompiledSystem& compiled);

/// Reads a compiled system from its text; `file` names it in messages.
/// Throws InputError "file:line: ..." for text that is not JSON, and
/// "file: ..." naming the field (model.link_parent[3]) for anything that does
/// not fit: another format or version, a missing or mistyped field, sizes
/// that disagree, an index out of range, a program that reads a slot it has
/// not computed. What it returns is safe to simulate.
CompiledSystem parse_compiled_system(const std::string& text, const std::string& file);

/// read_text_file, then parse_compiled_system.
CompiledSystem read_compiled_system(const std::string& path);

}  // namespace eom
