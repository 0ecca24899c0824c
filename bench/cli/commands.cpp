#include "bench/cli/commands.hpp"

#include "bench/cli/contender_applicability.hpp"
#include "bench/cli/map3d_commands.hpp"
#include "bench/cli/map_summary_text.hpp"
#include "experiment/env_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "analysis/equilibria.hpp"
#include "analysis/robustness_margins.hpp"
#include "bench/cli/contenders_command.hpp"
#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "contenders/contender_registry.hpp"
#include "controllers/blade_hybrid_controller.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/output_path.hpp"
#include "experiment/result_writer.hpp"
#include "experiment/tolerance_sweep.hpp"
#include "planners/ompl_benchmark.hpp"

#include <Eigen/Geometry>

namespace hb {
namespace fs = std::filesystem;

namespace {

// A comma-separated list of an option; an empty item ("a,,b", "a,") is refused, not skipped.
std::vector<std::string> splitList(const std::string& option, const std::string& s) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = s.find(',', from);
    out.push_back(s.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (out.back().empty()) throw UsageError(option + ": an empty item in '" + s + "'");
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

EnvironmentSpec loadEnvOrThrow(const std::string& path);

MarginOptions marginOptionsFor(const Problem& p, double resolution) {
  MarginOptions m;
  m.region = p.environment.region;
  m.resolution = resolution;
  return m;
}

nlohmann::json distanceJson(const BoundaryDistance& d) {
  return {{"distance", d.distance},
          {"a", vecJson(d.a)},
          {"b", vecJson(d.b)},
          {"mode_a", d.modeA + 1},
          {"mode_b", d.modeB + 1}};
}

}  // namespace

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
    if (o->controller.kind == "hybrid")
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

Command addMargins(CLI::App& app) {
  auto* cmd = app.add_subcommand("margins", "Existence and jump margins of the hybrid controller");
  auto o = std::make_shared<CommonOptions>();
  auto json = std::make_shared<bool>(false);
  auto resolution = std::make_shared<double>(2e-3);
  auto out = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->add_option("--resolution", *resolution, "Contour grid spacing")->capture_default_str();
  cmd->add_option("--out", *out, "Also write the JSON to this file");
  return [cmd, o, json, resolution, out] {
    requirePositive("--resolution", *resolution);
    checkProblemOptions(*o);
    if (cmd->count("--env") > 0)
      throw UsageError("--env: margins computes the paper examples' margins only (--example)");
    o->controller.kind = "hybrid";
    contenderSpec(*cmd, *o);
    Problem problem;
    try {
      problem = makeExample(o->example, o->controller);
    } catch (const UsageError&) {
      rethrowForCommandLine(std::current_exception());
    }
    const Box& region = problem.environment.region;
    double nodes = 1;
    for (int i = 0; i < region.lo.size(); ++i)
      nodes *= std::ceil((region.hi[i] - region.lo[i]) / *resolution) + 1;
    if (nodes > limits::kMaxMarginNodes)
      throw UsageError("--resolution: " + formatNumber(nodes) +
                       " contour grid nodes, more than the limit " +
                       limits::text(limits::kMaxMarginNodes));
    if (!out->empty()) checkOutputFile(*out);
    inputsValidated();
    const RobustnessMargins m =
        computeMargins(*problem.workspaceController, marginOptionsFor(problem, *resolution));
    const HysteresisParameters& h = o->hysteresis;
    nlohmann::json j = {{"example", o->example},
                        {"mu", h.mu},
                        {"lambda", h.lambda},
                        {"gamma", h.gamma},
                        {"existence", distanceJson(m.existence)},
                        {"jump", distanceJson(m.jump)}};
    if (o->example == "5.1") j["paper"] = {{"existence", 0.1}, {"jump", 0.12}};
    if (!out->empty()) writeFileAtomically(*out, j.dump(2) + "\n");
    if (*json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("existence margin %.6f  (between the boundaries of C_c^%d and D_c^%d)\n",
                  m.existence.distance, m.existence.modeA + 1, m.existence.modeB + 1);
      std::printf("jump margin      %.6f  (between the boundaries of D_c^%d and D_c^%d)\n",
                  m.jump.distance, m.jump.modeA + 1, m.jump.modeB + 1);
    }
    return 0;
  };
}

Command addSets(CLI::App& app) {
  auto* cmd = app.add_subcommand("sets", "Write V_q, h_C and h_D on a grid (sets.csv) for plots");
  auto o = std::make_shared<CommonOptions>();
  auto spacing = std::make_shared<double>(0.02);
  auto out = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  cmd->add_option("--spacing", *spacing, "Grid spacing (at most 1e6 grid points)")
      ->capture_default_str();
  cmd->add_option("--out", *out, "Output CSV file")->required();
  return [cmd, o, spacing, out] {
    requirePositive("--spacing", *spacing);
    checkProblemOptions(*o);
    checkOutputFile(*out);
    o->controller.kind = "hybrid";
    const LoadedProblem lp = loadProblem(*cmd, *o);
    if (lp.env && lp.env->dimension() == 3)
      throw UsageError(
          "--env: sets samples planar maps; for a 3-D map `check-env --json` "
          "reports V, V_1, V_2 on its section through the target and the saddle");
    const Box& b = lp.problem.environment.region;
    // Grid points per axis, counted in floating point: the cast to int comes after the check.
    const double c1 = std::round((b.hi[0] - b.lo[0]) / *spacing);
    const double c2 = std::round((b.hi[1] - b.lo[1]) / *spacing);
    if ((c1 + 1) * (c2 + 1) > limits::kMaxSetsCells)
      throw UsageError("--spacing: " + formatNumber((c1 + 1) * (c2 + 1)) +
                       " grid points, more than the limit " + limits::text(limits::kMaxSetsCells));
    const Controller& c = *lp.problem.workspaceController;
    // V_q by controller type; on maps with K blade pairs, columns 1 and 2 are the two extreme
    // modes (every pair excluding its first blade, and every pair its second).
    if (!c.hasModeLyapunov())
      throw UsageError("--controller: " + c.name() + " has no Lyapunov function V_q per mode");
    auto lyapunov = [&c](const Vec& y, int q) { return c.modeLyapunov(y, q); };
    const int modes[2] = {0, c.numModes() - 1};
    // On maps, also the clearance d and the single-barrier V of eq. (11).
    std::shared_ptr<const LyapunovFunction> single;
    std::shared_ptr<const DistanceField> clearance;
    if (lp.env) {
      const MapFields fields = buildMapFields(*lp.env);
      clearance = fields.obstacles;
      single = std::make_shared<BarrierLyapunov>(lp.env->target, fields.barrierClearance,
                                                 fields.barrier);
    }
    std::string s = single ? "x1,x2,d,V" : "x1,x2";
    for (const char* col : {"V", "hC", "hD"})
      for (int q = 1; q <= 2; ++q) s += "," + std::string(col) + std::to_string(q);
    s += "\n";
    const int n1 = static_cast<int>(c1);
    const int n2 = static_cast<int>(c2);
    char buf[64];
    Vec y(2);
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.8g", v);
      s += buf;
    };
    inputsValidated();
    for (int i2 = 0; i2 <= n2; ++i2)
      for (int i1 = 0; i1 <= n1; ++i1) {
        y << b.lo[0] + i1 * *spacing, b.lo[1] + i2 * *spacing;
        std::snprintf(buf, sizeof buf, "%.6g,%.6g", y[0], y[1]);
        s += buf;
        if (single) {
          put(clearance->clearance(Eigen::Vector2d(y[0], y[1])).distance);
          put(single->value(y));
        }
        for (int q : modes) put(lyapunov(y, q));
        for (int q : modes) put(c.flowSetValue(y, q));
        for (int q : modes) put(c.jumpSetValue(y, q));
        s += "\n";
      }
    const fs::path path(*out);
    if (path.has_parent_path()) createOutputDir(path.parent_path());
    writeFileAtomically(path, s);
    return 0;
  };
}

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
        if (n == "mode-aware" && p.controller->numModes() < 2) {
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
        std::printf("%-10s %-11s tau=%-6g tolerance=%.5f (grid %.4f, first failure %.4f)  %.1fs\n",
                    r.controller.c_str(), n.c_str(), r.tau, r.tolerance, r.gridTolerance,
                    r.firstFailure, wall);
        std::fflush(stdout);
      }
    }
    const fs::path dir(*out);
    writeFileAtomically(dir / "tolerance.csv", csv);
    writeFileAtomically(dir / "tolerance.json", list.dump(2) + "\n");
    return 0;
  };
}

namespace {

void printCritical(const char* label, const std::vector<CriticalPoint>& points) {
  std::printf("%s: %zu critical point(s)\n", label, points.size());
  for (const CriticalPoint& c : points)
    std::printf(
        "  %-10s (%.8f, %.8f)  V=%.6g  eig=(%.5g, %.5g)  stable=(%.4f, %.4f)  "
        "unstable=(%.4f, %.4f)\n",
        toString(c.kind), c.position.x(), c.position.y(), c.value, c.eigenvalues.x(),
        c.eigenvalues.y(), c.stableDirection.x(), c.stableDirection.y(), c.unstableDirection.x(),
        c.unstableDirection.y());
}

EnvironmentSpec loadEnvOrThrow(const std::string& path) {
  try {
    return loadEnvironment(path);
  } catch (const EnvironmentError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

namespace {

// The equilibria of the problem's closed-loop field u(y) on its map, in every mode (at most 8),
// as JSON: position, kind, eigenvalues (real, imaginary), whether the mode jumps there.
nlohmann::json contenderEquilibria(const LoadedProblem& lp) {
  const Controller& c = *lp.problem.workspaceController;
  const auto& hazards = lp.problem.hazards;
  auto free = [&hazards](const Eigen::Vector2d& y) {
    Vec v(2);
    v << y.x(), y.y();
    for (const auto& h : hazards)
      if (h->value(v) <= 0) return false;
    return true;
  };
  EquilibriumOptions eo;
  eo.lo = lp.env->boundsLo;
  eo.hi = lp.env->boundsHi;
  if (criticalSearchSeeds()) std::tie(eo.gridPerAxis, eo.randomSeeds) = *criticalSearchSeeds();
  nlohmann::json out = nlohmann::json::array();
  for (int q = 0; q < std::min(c.numModes(), 8); ++q)
    for (const Equilibrium& e : equilibriaOfController(c, q, free, eo))
      out.push_back({{"mode", q + 1},
                     {"position", {e.position.x(), e.position.y()}},
                     {"kind", toString(e.kind)},
                     {"eigenvalues_real", {e.eigenvaluesReal.x(), e.eigenvaluesReal.y()}},
                     {"eigenvalues_imag", {e.eigenvaluesImag.x(), e.eigenvaluesImag.y()}},
                     {"in_jump_set", e.inJumpSet}});
  return out;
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
    if (spec.dimension() == 3) {
      if (!contender->empty() || *modes)
        throw UsageError(std::string(contender->empty() ? "--modes" : "--contender") +
                         ": 2-D maps only (this map is 3-D)");
      const MapFields fields = buildMapFields(spec);
      inputsValidated();
      return saddles3d(fields, *json);
    }
    if (!contender->empty()) {
      o->controller.kind = *contender;
      const LoadedProblem lp = loadProblem(*cmd, *o);
      inputsValidated();
      const nlohmann::json e = contenderEquilibria(lp);
      if (*json) {
        std::cout << e.dump(2) << "\n";
        return 0;
      }
      std::printf("equilibria of %s (%zu):\n", contender->c_str(), e.size());
      for (const auto& p : e)
        std::printf("  mode %d  %-14s (%.6f, %.6f)  eigenvalues %.4g%+.4gi, %.4g%+.4gi%s\n",
                    p["mode"].get<int>(), p["kind"].get<std::string>().c_str(),
                    p["position"][0].get<double>(), p["position"][1].get<double>(),
                    p["eigenvalues_real"][0].get<double>(), p["eigenvalues_imag"][0].get<double>(),
                    p["eigenvalues_real"][1].get<double>(), p["eigenvalues_imag"][1].get<double>(),
                    p["in_jump_set"].get<bool>() ? "  (in the jump set: not a trap)" : "");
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

namespace {
bool validateOnly = false;
}  // namespace

void setValidateOnly(bool on) {
  validateOnly = on;
}

void inputsValidated() {
  if (validateOnly) throw ValidationDone{};
}

namespace {

// Prints one error line (see printableLine) to stderr.
void printError(const std::string& command, const std::string& message) {
  const std::string head =
      command.empty() ? "hybridbench: error: " : "hybridbench " + command + ": error: ";
  std::fprintf(stderr, "%s\n", printableLine(head + message).c_str());
}

// CLI11 would say "A subcommand is required" for a typo'd command: name it and list the valid
// ones instead. Returns the message, or "" when argv names a known command (or only options).
std::string commandProblem(int argc, char** argv,
                           const std::vector<std::pair<std::string, Command>>& commands) {
  std::string list;
  for (const auto& [n, run] : commands) list += (list.empty() ? "" : ", ") + n;
  if (argc < 2) return "a command is required; commands: " + list;
  const std::string first = argv[1];
  if (!first.empty() && first[0] == '-') return "";
  for (const auto& [n, run] : commands)
    if (n == first) return "";
  return "unknown command '" + first + "'; commands: " + list;
}

}  // namespace

int runCli(int argc, char** argv, const ExtraCommands& extra) {
  CLI::App app{
      "hybridbench: obstacle avoidance and multi-target regulation under measurement noise\n"
      "(reproduces Sanfelice, Messina, Tuna, Teel: robust hybrid controllers)"};
  app.require_subcommand(1);
  std::vector<std::pair<std::string, Command>> commands = {{"simulate", addSimulate(app)},
                                                           {"margins", addMargins(app)},
                                                           {"sets", addSets(app)},
                                                           {"tolerance", addTolerance(app)},
                                                           {"saddles", addSaddles(app)},
                                                           {"check-env", addCheckEnv(app)},
                                                           {"plan-bench", addPlanBench(app)},
                                                           {"contenders", addContenders(app)}};
  for (const auto& [n, add] : extra) commands.emplace_back(n, add(app));
  refuseUnusableValues(app);
  if (const std::string problem = commandProblem(argc, argv, commands); !problem.empty()) {
    printError("", problem);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError("", e.what());
    return 2;
  }
  std::string name;
  try {
    for (const auto& [n, run] : commands) {
      if (!app.get_subcommand(n)->parsed()) continue;
      name = n;
      return run();
    }
  } catch (const ValidationDone&) {
    return 0;
  } catch (const UsageError& e) {
    printError(name, e.what());
    return 2;
  } catch (const std::exception& e) {
    printError("", e.what());
    return 1;
  }
  return 2;
}

}  // namespace hb
