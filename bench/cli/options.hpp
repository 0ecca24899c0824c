// Command-line options shared by the subcommands: the problem (example and controller with its
// hysteresis parameters), the noise, the simulation limits and the integrator. Parsed into the
// library's own structs; strings are converted and checked by parse*() after CLI11 has run.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/cli/problem.hpp"
#include "bench/cli/trial.hpp"

namespace hb {

struct CommonOptions {
  std::string example = "5.1";
  std::string env;  // environment file; overrides --example
  ControllerSpec controller;
  std::string start = "0.0005,1";
  std::optional<Vec> resolvedStart;  // set when --start named a start of the map
  int mode = 0;                      // 1-based on the command line; 0 = the controller's choice
  bool modeGiven = false;
  NoiseSpec noise;
  std::string direction;
  std::string integrator = "rk4";
  std::string priority = "jumps";
  std::string jumpPolicy = "least";
  TrialSpec trial;
};

void addProblemOptions(CLI::App& app, CommonOptions& o);
void addTrialOptions(CLI::App& app, CommonOptions& o);
// --plan-time, --plan-iterations, --objective, --[no-]simplify, --clearance-margin,
// --plan-resolution, --path-spacing, --replan-period, --lookahead, --track-speed, --track-gain.
void addPlannerOptions(CLI::App& app, PlannerSpec& p);

// Vector from "a,b,..."; throws UsageError naming `option` when malformed or not finite.
Vec parseVector(const std::string& option, const std::string& text);

// Completes o.trial from the string options and checks every value against the problem.
void finishTrialOptions(CommonOptions& o, const Problem& problem);

}  // namespace hb
