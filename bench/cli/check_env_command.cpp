// `hybridbench check-env`: validate a map and report what it holds and which contenders apply.
#include "bench/cli/commands.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "bench/cli/map3d_commands.hpp"
#include "bench/cli/map_summary_text.hpp"
#include "bench/cli/options.hpp"
#include "contenders/contender_applicability.hpp"
#include "experiment/env_report.hpp"

namespace hb {

namespace {

void printEnvReport(const EnvironmentSpec& env, const MapFields& f, const HybridValidity& h) {
  printMapSummary(env, f);
  printCritical("  single-barrier V", f.singleBarrierCritical);
  std::printf("  regions: %zu blocking blade pair(s), one per saddle of V\n", f.wedges[0].size());
  printCritical("  V_1", h.critical[0]);
  printCritical("  V_2", h.critical[1]);
  if (h.valid) {
    std::printf("  hybrid two-region construction: valid\n");
  } else {
    std::printf("  hybrid two-region construction: REFUSED\n");
    for (const std::string& r : h.reasons) std::printf("    - %s\n", r.c_str());
  }
  // No margins for a construction refused before the trap search (see envJson).
  printTrapsAndMargins(h, h.valid || h.traps ? mapMargins(env, f) : std::vector<SiteMargins>{});
}

}  // namespace

Command addCheckEnv(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("check-env", "Validate an environment file and report what it holds");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "Environment file (YAML)")->required();
  cmd->add_flag("--json", *json, "Print the report as JSON (geometry, regions, critical points)");
  return [file, json] {
    const EnvironmentSpec env = loadEnvOrThrow(*file);
    const MapFields fields = buildMapFields(env);
    if (env.dimension() == 3) {  // its loader checked the free space
      inputsValidated();
      return checkEnv3d(env, fields, *json);
    }
    checkFreeSpace(env, fields);
    inputsValidated();
    const HybridValidity h = checkHybridConstruction(env, fields);
    const auto applicability =
        contenderApplicability(env, fields, h.valid ? "" : h.reasons.front());
    if (*json) {
      nlohmann::json j = envJson(env, fields, h);
      for (const auto& [name, reason] : applicability)
        j["contenders"][name] = reason.empty() ? "applies" : reason;
      std::cout << j.dump(2) << "\n";
    } else {
      printEnvReport(env, fields, h);
      std::printf("  contenders:\n");
      for (const auto& [name, reason] : applicability)
        std::printf("    %-20s %s\n", name.c_str(),
                    reason.empty() ? "applies" : ("does not apply: " + reason).c_str());
    }
    return h.valid ? 0 : 3;
  };
}

}  // namespace hb
