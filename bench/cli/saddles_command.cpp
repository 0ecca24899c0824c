// `hybridbench saddles`: the critical points of the single-barrier V and the V_q, or a contender's
// closed-loop equilibria.
#include "bench/cli/commands.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "bench/cli/contenders_command.hpp"
#include "bench/cli/map3d_commands.hpp"
#include "bench/cli/map_summary_text.hpp"
#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/contender_equilibria.hpp"
#include "experiment/env_report.hpp"

namespace hb {
namespace {

// One equilibrium of contenderEquilibria as a line: mode, kind, position, eigenvalues.
void printEquilibrium(const nlohmann::json& p) {
  std::string at, lambda;
  char buf[64];
  for (const auto& x : p["position"]) {
    std::snprintf(buf, sizeof buf, "%s%.6f", at.empty() ? "" : ", ", x.get<double>());
    at += buf;
  }
  for (std::size_t i = 0; i < p["eigenvalues_real"].size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.4g%+.4gi", i ? ", " : "",
                  p["eigenvalues_real"][i].get<double>(), p["eigenvalues_imag"][i].get<double>());
    lambda += buf;
  }
  std::printf("  mode %d  %-14s (%s)  eigenvalues %s%s\n", p["mode"].get<int>(),
              p["kind"].get<std::string>().c_str(), at.c_str(), lambda.c_str(),
              p["in_jump_set"].get<bool>() ? "  (in the jump set: not a trap)" : "");
}

}  // namespace

Command addSaddles(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "saddles", "Critical points of the single-barrier V (and V_q), or a contender's equilibria");
  auto o = std::make_shared<CommonOptions>();
  auto json = std::make_shared<bool>(false);
  auto modes = std::make_shared<bool>(false);
  auto contender = std::make_shared<std::string>();
  cmd->add_option("--env", o->env, "Environment file")->required();
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->add_flag("--modes", *modes, "Also the critical points of each V_q of the hybrid controller");
  cmd->add_option("--contender", *contender,
                  "Instead: the equilibria of this contender's closed-loop field u(y) in each "
                  "mode, classified by the Jacobian (CBF-QP deadlocks, potential-field minima)");
  cmd->add_option("--param", o->params, "The contender's parameter NAME=VALUE (repeatable)");
  cmd->add_option("--max-speed", o->vehicle.maxSpeed,
                  "Vehicle speed bound (m/s) the contender is built for; default the map's");
  cmd->footer(contendersHelp());
  return [cmd, o, json, modes, contender] {
    const EnvironmentSpec spec = loadEnvOrThrow(o->env);
    if (spec.dimension() == 3 && contender->empty()) {
      if (*modes) throw UsageError("--modes: 2-D maps only (this map is 3-D)");
      const MapFields fields = buildMapFields(spec);
      inputsValidated();
      return saddles3d(fields, *json);
    }
    if (!contender->empty()) {
      o->controller.kind = *contender;
      const LoadedProblem lp = loadProblem(*cmd, *o);
      inputsValidated();
      const nlohmann::json e = contenderEquilibria(lp.problem, *lp.env);
      if (*json) {
        std::cout << e.dump(2) << "\n";
        return 0;
      }
      std::printf("equilibria of %s (%zu):\n", contender->c_str(), e.size());
      for (const auto& p : e) printEquilibrium(p);
      return 0;
    }
    const MapFields fields = buildMapFields(spec);
    inputsValidated();
    const auto single = criticalPoints(spec, fields);
    if (!*json) {
      printCritical("single-barrier V", single);
      if (*modes)
        for (int q = 0; q < 2; ++q)
          printCritical(q == 0 ? "V_1" : "V_2", criticalPoints(spec, fields, q));
      return 0;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const CriticalPoint& c : single) out.push_back(criticalJson(c));
    if (!*modes) {
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    nlohmann::json all = {{"single_barrier", out}};
    for (int q = 0; q < 2; ++q) {
      nlohmann::json m = nlohmann::json::array();
      for (const CriticalPoint& c : criticalPoints(spec, fields, q)) m.push_back(criticalJson(c));
      all["V_" + std::to_string(q + 1)] = m;
    }
    std::cout << all.dump(2) << "\n";
    return 0;
  };
}

}  // namespace hb
