// `hybridbench simulate`: one closed loop from one start, its arc and summary.
#include "bench/cli/commands.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/cli/contenders_command.hpp"
#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "experiment/output_path.hpp"
#include "experiment/result_writer.hpp"

namespace hb {
namespace fs = std::filesystem;

Command addSimulate(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("simulate", "Simulate one closed loop; writes arc.csv and summary.json");
  auto o = std::make_shared<CommonOptions>();
  auto out = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  addTrialOptions(*cmd, *o);
  cmd->footer(contendersHelp());
  cmd->add_option("--start", o->start, "Initial state X1,X2")->capture_default_str();
  cmd->add_option("--mode", o->mode, "Initial mode q0 (1-based; default: least V_q)");
  cmd->add_option("--record-every", o->trial.simulation.recordEvery,
                  "Record every k-th step (the arc: at most 1e6 samples)")
      ->capture_default_str();
  cmd->add_option("--name", *name, "Run name recorded in summary.json");
  cmd->add_option("--out", *out, "Output directory")->required();
  return [cmd, o, out, name] {
    o->modeGiven = cmd->count("--mode") > 0;
    checkProblemOptions(*o);
    const LoadedProblem lp = loadProblem(*cmd, *o);
    const Problem& problem = lp.problem;
    o->resolvedStart = resolveStart(lp, o->start);
    finishTrialOptions(*o, problem);
    for (const auto& h : problem.hazards)
      if (h->value(o->trial.start) <= 0)
        throw UsageError(
            "--start: " + vecJson(o->trial.start).dump() + " is " +
            (h->outcome() == Outcome::kCollision ? "inside an obstacle" : "outside the workspace") +
            " (value " + formatNumber(h->value(o->trial.start)) + ")");
    checkOutputDir(*out);
    inputsValidated();
    createOutputDir(*out);
    const auto t0 = std::chrono::steady_clock::now();
    const TrialResult r = runTrial(problem, o->trial);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const fs::path dir(*out);
    writeFileAtomically(dir / "arc.csv", arcCsv(r.sim.arc, *problem.plant));
    nlohmann::json s = summaryJson(name->empty() ? dir.filename().string() : *name,
                                   o->controller.kind, o->trial, r);
    if (lp.env)
      s["env"] = o->env;
    else
      s["example"] = o->example;
    if (lp.env && lp.env->dimension() == 2)
      s["barrier_width"] = lp.env->controller.barrierWidth.value_or(1.0);
    // The contender's parameters as used (defaults and the map's values resolved).
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : problem.parameters) params[k] = v;
    if (!problem.parameters.empty()) s["parameters"] = params;
    // A contender with the paper's hysteresis parameters (the hybrid) gets them as numbers, for
    // the plot scripts that draw its sets.
    if (params.contains("mu") && params.contains("lambda") && params.contains("gamma"))
      s["hysteresis"] = {{"mu", std::stod(params["mu"].get<std::string>())},
                         {"lambda", std::stod(params["lambda"].get<std::string>())},
                         {"gamma", std::stod(params["gamma"].get<std::string>())}};
    writeFileAtomically(dir / "summary.json", s.dump(2) + "\n");
    // Wall time goes to the terminal only: result files must not depend on the machine.
    std::printf("%s: outcome=%s t=%.6g jumps=%d final=%s q=%d (%.3g ms)\n", dir.string().c_str(),
                std::string(toString(r.sim.outcome)).c_str(), r.sim.t, r.sim.j,
                vecJson(r.sim.x).dump().c_str(), r.sim.q + 1, 1e3 * wall);
    return 0;
  };
}

}  // namespace hb
