#include "physical_checks_cli.hpp"

namespace eom::cli {

void add_checks_option(CLI::App* sub, std::string& policy, const std::string& what) {
  sub->add_option("--checks", policy, "Every physical check's policy" + what + ": error (stop), warn or off (default: the file's, else error)")
      ->check(CLI::IsMember({"error", "warn", "off"}));
}

void apply_checks_option(HybridSystem& system, const std::string& policy) {
  if (policy.empty()) return;
  if (const auto parsed = parse_check_policy(policy)) system.checks.set_all(*parsed);  // --checks allows the three names only
}

nlohmann::ordered_json violations_json(const std::vector<CheckViolation>& violations) {
  nlohmann::ordered_json out = nlohmann::json::array();
  for (const CheckViolation& v : violations) {
    out.push_back({{"check", v.check}, {"subject", v.subject}, {"t", v.t}, {"worst", v.worst}, {"t_worst", v.t_worst}, {"message", v.message}});
  }
  return out;
}

}  // namespace eom::cli
