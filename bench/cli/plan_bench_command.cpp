// `hybridbench plan-bench`: planning alone, with OMPL's own benchmark tool.
#include "bench/cli/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "construction/map_fields.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/output_path.hpp"
#include "planners/ompl_benchmark.hpp"

namespace hb {
namespace fs = std::filesystem;

Command addPlanBench(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan-bench", "Pure planning benchmark with OMPL's ompl::tools::Benchmark (DIR/<map>.log)");
  auto envs = std::make_shared<std::string>();
  auto planners = std::make_shared<std::string>("RRTConnect,RRTstar,PRMstar,BITstar");
  auto runs = std::make_shared<int>(10);
  auto start = std::make_shared<std::string>();
  auto seed = std::make_shared<std::string>("1");
  auto out = std::make_shared<std::string>();
  auto spec = std::make_shared<PlannerSpec>();
  cmd->add_option("--env", *envs, "Comma-separated environment files")->required();
  cmd->add_option("--planners", *planners, "Comma-separated planner names")->capture_default_str();
  cmd->add_option("--runs", *runs, "Runs per planner (1..10000)")->capture_default_str();
  cmd->add_option("--time", spec->timeBudget, "Time limit per run (s), at most 3600")
      ->capture_default_str();
  cmd->add_option("--start", *start, "Start X1,X2 or a start name (default: the map's first)");
  cmd->add_option("--seed", *seed, "Seed of the planners' RNGs, an integer in [0, 2^64-1]")
      ->capture_default_str();
  cmd->add_option("--objective", spec->objective, "length | clearance")->capture_default_str();
  cmd->add_option("--clearance-margin", spec->clearanceMargin, "Clearance beyond the radius (m)")
      ->capture_default_str();
  cmd->add_option("--plan-resolution", spec->resolution, "Motion-check resolution (fraction)")
      ->capture_default_str();
  cmd->add_flag("--simplify,!--no-simplify", spec->simplify, "Simplify solutions")
      ->capture_default_str();
  cmd->add_option("--out", *out, "Output directory")->required();
  return [envs, planners, runs, start, seed, out, spec] {
    if (*runs < 1 || *runs > limits::kMaxBenchRuns)
      throw UsageError("--runs: must be in [1, " + std::to_string(limits::kMaxBenchRuns) +
                       "] (got " + std::to_string(*runs) + ")");
    const std::uint64_t seedValue = parseSeed("--seed", *seed);
    // plan-bench calls the plan's time budget --time and the planner list --planners.
    auto renamed = [](std::string m) {
      for (const auto& [from, to] :
           {std::pair<std::string, std::string>{"--controller", "--planners"},
            {"--plan-time", "--time"}})
        if (m.rfind(from, 0) == 0) m.replace(0, from.size(), to);
      return m;
    };
    std::vector<std::string> names;
    for (std::string n : splitList("--planners", *planners)) {
      if (n.rfind("ompl:", 0) == 0) n.erase(0, 5);
      PlannerSpec check = *spec;
      check.name = n;
      try {
        validate(check);
        checkPlannerLimits(check, 0.0);
      } catch (const std::invalid_argument& e) {
        throw UsageError(renamed(e.what()));
      } catch (const UsageError& e) {
        throw UsageError(renamed(e.what()));
      }
      names.push_back(n);
    }
    if (names.empty()) throw UsageError("--planners: empty list");
    const double worst = static_cast<double>(*runs) * static_cast<double>(names.size()) *
                         static_cast<double>(splitList("--env", *envs).size()) * spec->timeBudget;
    if (worst > limits::kMaxBenchSeconds)
      throw UsageError("--runs / --time: runs x planners x maps x time = " + formatNumber(worst) +
                       " s, more than the limit " + limits::text(limits::kMaxBenchSeconds) + " s");
    std::vector<BenchmarkProblem> problems;
    for (const std::string& file : splitList("--env", *envs)) {
      const EnvironmentSpec env = loadEnvOrThrow(file);
      const MapFields fields = buildMapFields(env);
      checkFreeSpace(env, fields);
      BenchmarkProblem b{env.name, makePlanningContext(env, fields.obstacles), Vec()};
      if (start->empty() && env.starts.empty())
        throw UsageError(file + ": no starts in the map; give --start");
      if (start->empty()) {
        b.start = env.starts.front().position;
      } else {
        LoadedProblem lp;
        lp.env = env;
        b.start = resolveStart(lp, *start).head(2);
      }
      if (!isValidPoint(b.context, *spec, b.start) || !isValidPoint(b.context, *spec, env.target))
        throw UsageError(file + ": start or target in collision for --clearance-margin");
      problems.push_back(std::move(b));
    }
    checkOutputDir(*out);
    inputsValidated();
    createOutputDir(*out);
    for (const BenchmarkProblem& b : problems) {
      const fs::path log = fs::path(*out) / (b.name + ".log");
      runOmplBenchmark(b, names, *spec, *runs, seedValue, log.string());
      std::printf("%s: %zu planner(s) x %d run(s) -> %s\n", b.name.c_str(), names.size(), *runs,
                  log.string().c_str());
    }
    return 0;
  };
}

}  // namespace hb
