// The physical checks on the command line: --checks POLICY for simulate and
// gait, and the failed checks as JSON.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "eom/simulation/hybrid_system.hpp"

namespace eom::cli {

/// Adds --checks (error, warn or off for every check) writing into `policy`.
void add_checks_option(CLI::App* sub, std::string& policy, const std::string& what);

/// Sets every check of `system` to `policy` ("" keeps the file's).
void apply_checks_option(HybridSystem& system, const std::string& policy);

/// The checks that failed, one object each (check, subject, t, worst, t_worst, message).
nlohmann::ordered_json violations_json(const std::vector<CheckViolation>& violations);

}  // namespace eom::cli
