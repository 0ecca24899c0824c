// `hybridbench tolerance`: noise tolerance by simulation over an eps grid (Example 5.1 and maps).
#include "bench/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/cli/contenders_command.hpp"
#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/output_path.hpp"
#include "experiment/result_writer.hpp"
#include "experiment/tolerance_sweep.hpp"

namespace hb {
namespace fs = std::filesystem;

Command addTolerance(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("tolerance", "Measure noise tolerance by simulation over an eps grid");
  auto o = std::make_shared<CommonOptions>();
  auto controllers = std::make_shared<std::string>("hybrid");
  auto noises = std::make_shared<std::string>("mode-aware");
  auto sweep = std::make_shared<ToleranceSweepOptions>();
  auto randomStarts = std::make_shared<int>(16);
  auto out = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  addTrialOptions(*cmd, *o);
  cmd->footer(contendersHelp());
  o->trial.goalRadius = 0.25;
  o->trial.simulation.recordArc = false;  // the sweep keeps outcomes only
  sweep->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->get_option("--goal-radius")->default_val(0.25);
  cmd->get_option("--controller")->description("Comma-separated list: hybrid,switching");
  cmd->get_option("--noise")->description("Comma-separated list of noise models");
  cmd->remove_option(cmd->get_option("--controller"));
  cmd->remove_option(cmd->get_option("--noise"));
  cmd->add_option("--controller", *controllers, "Comma-separated: hybrid,switching")
      ->capture_default_str();
  cmd->add_option("--noise", *noises, "Comma-separated noise models")->capture_default_str();
  cmd->add_option("--eps-max", sweep->epsMax, "Largest eps of the grid")->capture_default_str();
  cmd->add_option("--eps-step", sweep->epsStep, "Grid step")->capture_default_str();
  cmd->add_option("--refine", sweep->refine, "Bisection accuracy")->capture_default_str();
  cmd->add_option("--seeds-per-start", sweep->seedsPerStart, "Trials per start")
      ->capture_default_str();
  cmd->add_option("--random-starts", *randomStarts, "Random starts in [-2,2]^2 (at most 100000)")
      ->capture_default_str();
  cmd->add_option("--threads", sweep->threads, "Worker threads")->capture_default_str();
  cmd->add_option("--out", *out, "Output directory (tolerance.csv, tolerance.json)")->required();
  return [cmd, o, controllers, noises, sweep, randomStarts, out] {
    if (*randomStarts < 0 || *randomStarts > limits::kMaxRandomStarts)
      throw UsageError("--random-starts: must be in [0, " +
                       std::to_string(limits::kMaxRandomStarts) + "] (got " +
                       std::to_string(*randomStarts) + ")");
    o->trial.seed = parseSeed("--seed", o->seed);
    checkProblemOptions(*o);
    validate(*sweep, o->trial.goalRadius);
    const auto controllerList = splitList("--controller", *controllers);
    const auto noiseList = splitList("--noise", *noises);
    if (controllerList.empty()) throw UsageError("--controller: empty list");
    if (noiseList.empty()) throw UsageError("--noise: empty list");
    // Validate everything before running anything.
    std::vector<Problem> problems;
    contenderSpec(*cmd, *o);
    for (const std::string& c : controllerList) {
      ControllerSpec spec = o->controller;
      spec.kind = c;
      try {
        problems.push_back(makeExample(o->example, spec));
      } catch (const UsageError&) {
        rethrowForCommandLine(std::current_exception());
      }
      for (const std::string& n : noiseList) {
        CommonOptions check = *o;
        check.noise.kind = n;
        check.noise.eps = sweep->epsStep;  // the smallest eps > 0 swept sizes the adversary's work
        finishTrialOptions(check, problems.back());
      }
    }
    // Every start in both modes, every seed, every grid eps and at most 60 bisection probes.
    const double trials = static_cast<double>(controllerList.size() * noiseList.size()) *
                          (21.0 * 2 + *randomStarts) * sweep->seedsPerStart *
                          (toleranceGridPoints(*sweep) + 60);
    if (trials > limits::kMaxSweepTrials)
      throw UsageError(
          "--eps-max / --eps-step / --seeds-per-start / --random-starts: the sweep "
          "may run " +
          formatNumber(trials) + " trials, more than the limit " +
          limits::text(limits::kMaxSweepTrials));
    checkOutputDir(*out);
    inputsValidated();
    createOutputDir(*out);
    std::string csv = toleranceCsvHeader();
    nlohmann::json list = nlohmann::json::array();
    for (const Problem& p : problems) {
      CommonOptions finished = *o;
      finishTrialOptions(finished, p);
      const auto starts =
          example51ToleranceStarts(p.controller->numModes(), *randomStarts, o->trial.seed);
      const ToleranceSweep s(p, finished.trial, starts, *sweep);
      for (const std::string& n : noiseList) {
        if (NoiseRegistry::global().get(n).needsJumpSet() && p.controller->numModes() < 2) {
          // Without a jump set the mode-aware adversary is zero noise: a sweep would say nothing.
          std::printf("%-10s %-11s skipped: the controller has no jump set\n",
                      p.controller->name().c_str(), n.c_str());
          continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const ToleranceResult r = s.run(n);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        csv += toleranceCsvRows(r);
        nlohmann::json j = toleranceJson(r);
        j["starts"] = static_cast<int>(starts.size());
        j["seed"] = o->trial.seed;
        j["goal_radius"] = o->trial.goalRadius;
        j["priority"] = o->priority;
        list.push_back(j);
        if (r.nominalTrials == 0)
          std::printf("%-10s %-11s no trial reaches the goal without noise: nothing to score\n",
                      r.controller.c_str(), n.c_str());
        else
          std::printf(
              "%-10s %-11s tau=%-6g tolerance=%.5f (grid %.4f, first failure %.4f; %d of %d "
              "trials nominal)  %.1fs\n",
              r.controller.c_str(), n.c_str(), r.tau, r.tolerance, r.gridTolerance, r.firstFailure,
              r.nominalTrials, r.trials, wall);
        std::fflush(stdout);
      }
    }
    const fs::path dir(*out);
    writeFileAtomically(dir / "tolerance.csv", csv);
    writeFileAtomically(dir / "tolerance.json", list.dump(2) + "\n");
    return 0;
  };
}

}  // namespace hb
