// Command-line options shared by the subcommands: the problem (example and controller with its
// hysteresis parameters), the noise, the simulation limits and the integrator. Parsed into the
// library's own structs; strings are converted and checked by parse*() after CLI11 has run.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "contenders/contender_errors.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/problem.hpp"
#include "experiment/trial.hpp"

namespace hb {

struct CommonOptions {
  std::string example = "5.1";
  std::string env;                  // environment file; overrides --example
  ControllerSpec controller;        // --controller and, after contenderSpec(), the parameters set
  HysteresisParameters hysteresis;  // --mu, --lambda, --gamma (hybrid)
  PlannerSpec planner;              // --plan-time ... --track-gain (ompl:*)
  std::vector<std::string> params;  // --param NAME=VALUE, any contender's parameter
  // --plant, --max-speed, --max-turn-rate, ... (addVehicleOptions); the flags given override the
  // map's vehicle (resolveVehicle).
  VehicleSpec vehicle;
  // --NAME for every setting a registered plant declares (--max-turn-rate, --look-ahead, ...):
  // reals and bools (as 0/1) by name, read when given.
  std::map<std::string, double> vehicleSettings;
  std::map<std::string, bool> vehicleFlags;
  bool forwardOnly = false;  // --forward-only: --reverse false
  // --NAME-eps for every noise channel of a registered plant (heading, velocity), when given.
  std::map<std::string, std::optional<double>> channelEps;
  std::string start = "0.0005,1";
  std::optional<Vec> resolvedStart;  // set when --start named a start of the map
  int mode = 0;                      // 1-based on the command line; 0 = the controller's choice
  bool modeGiven = false;
  NoiseSpec noise;
  std::optional<double> sigma;  // --sigma when given (> 0); else gaussian uses eps / 2
  std::string seed = "1";       // --seed, checked by parseSeed
  std::string direction;
  std::string integrator = "rk4";
  std::string priority = "jumps";
  std::string jumpPolicy = "least";
  TrialSpec trial;
};

void addProblemOptions(CLI::App& app, CommonOptions& o);
// The vehicle flags, one per `vehicle:` key (plants/vehicle_spec.hpp): --plant, --max-speed,
// --max-turn-rate, --forward-only, --max-accel, --realiser, --look-ahead, --heading-gain,
// --velocity-gain, --initial-heading.
void addVehicleOptions(CLI::App& app, CommonOptions& o);
// `base` (the map's vehicle, or the default single integrator) with every vehicle flag given on
// `cmd` applied; nullopt when none is given.
std::optional<VehicleSpec> resolveVehicle(const CLI::App& cmd, const CommonOptions& o,
                                          const VehicleSpec& base);
void addTrialOptions(CLI::App& app, CommonOptions& o);
// --plan-time, --plan-iterations, --objective, --[no-]simplify, --clearance-margin,
// --plan-resolution, --path-spacing, --replan-period, --lookahead, --track-speed, --track-gain.
void addPlannerOptions(CLI::App& app, PlannerSpec& p);

// Vector from "a,b,..."; throws UsageError naming `option` when malformed or not finite.
Vec parseVector(const std::string& option, const std::string& text);
// Adds to every option of `app` and its subcommands that takes a value a check that refuses an
// empty value, one that is not UTF-8 and one with a control character ("--eps: empty value"),
// before any command runs.
void refuseUnusableValues(CLI::App& app);

// A seed: an integer in [0, 2^64 - 1] written in decimal digits (no sign, no exponent);
// throws UsageError naming `option` otherwise. CLI11 would wrap "-1" to 2^64 - 1 silently.
std::uint64_t parseSeed(const std::string& option, const std::string& text);

// The work limits of core/limits.hpp on a planner: --plan-time, --plan-iterations,
// --plan-resolution and, for a space of the given extent (m; 0 = not checked), --path-spacing.
// Throws UsageError naming the option.
void checkPlannerLimits(const PlannerSpec& p, double extent);

// The problem options' values on their own (whatever the problem): finite hysteresis
// parameters, --max-speed >= 0, and the planner options valid and within core/limits.hpp
// even where no planner uses them. Throws UsageError naming the option.
void checkProblemOptions(const CommonOptions& o);

// The contender's parameters that the command line set: the named flags given (--mu, ...,
// --track-gain) and every --param NAME=VALUE, into o.controller.params. Throws UsageError
// naming --param for a malformed entry.
void contenderSpec(const CLI::App& cmd, CommonOptions& o);

// The option that sets a contender parameter (--mu for mu, --param for the rest), for errors.
std::string optionFor(const std::string& parameter);

// Rethrows a contender's ParameterError or NotApplicable as a UsageError naming the option
// (--controller for NotApplicable); other exceptions pass through.
[[noreturn]] void rethrowForCommandLine(const std::exception_ptr& e);

// Completes o.trial from the string options and checks every value against the problem.
void finishTrialOptions(CommonOptions& o, const Problem& problem);

// The items of a comma-separated option value; an empty item ("a,,b", "a,") is refused with a
// UsageError naming `option`, not skipped.
std::vector<std::string> splitList(const std::string& option, const std::string& s);

// The map file at `path`; a map the loader refuses is a UsageError with the loader's line.
EnvironmentSpec loadEnvOrThrow(const std::string& path);

}  // namespace hb
