#include "bench/cli/options.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/errors.hpp"
#include "core/limits.hpp"
#include "core/utf8.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/noise_registry.hpp"
#include "plants/plant_registry.hpp"

namespace hb {

void addProblemOptions(CLI::App& app, CommonOptions& o) {
  app.add_option("--example", o.example, "Paper example to run (5.1)")->capture_default_str();
  app.add_option("--env", o.env, "Environment file (YAML); overrides --example");
  app.add_option("--mu", o.hysteresis.mu, "Hysteresis mu > 1")->capture_default_str();
  app.add_option("--lambda", o.hysteresis.lambda, "Hysteresis lambda > 0, mu - lambda > 1")
      ->capture_default_str();
  app.add_option("--gamma", o.hysteresis.gamma, "Flow-set level gamma > 0 (Assumption 4.2)")
      ->capture_default_str();
  addVehicleOptions(app, o);
  addPlannerOptions(app, o.planner);
  app.add_option("--param", o.params,
                 "A contender parameter NAME=VALUE (repeatable; `hybridbench contenders` lists "
                 "them)");
}

void addVehicleOptions(CLI::App& app, CommonOptions& o) {
  VehicleSpec& v = o.vehicle;
  app.add_option("--plant", v.plant,
                 "Vehicle dynamics: " + PlantRegistry::global().namesText() +
                     " (default: the map's, else single_integrator)");
  app.add_option("--max-speed", v.maxSpeed,
                 "Vehicle speed bound |x'| <= V (m/s) for every contender; 0 = unbounded "
                 "(default: the map's vehicle, else unbounded)");
  app.add_option("--realiser", v.realiser,
                 "How a contender drives the plant: unicycle look_ahead | heading; "
                 "double_integrator velocity_tracking");
  // One flag per plant setting, as the plants declare them (the first declaration of a name).
  for (const std::string& plant : PlantRegistry::global().names())
    for (const ParameterSpec& p : PlantRegistry::global().find(plant)->parameters()) {
      const std::string flag = vehicleFlag(p.name);
      if (app.get_option_no_throw(flag)) continue;
      const std::string help = plant + ": " + p.doc + (p.unit.empty() ? "" : " (" + p.unit + ")");
      if (p.type == ParameterType::kBool)
        app.add_option(flag, o.vehicleFlags[p.name], help);
      else
        app.add_option(flag, o.vehicleSettings[p.name], help);
    }
  app.add_flag("--forward-only", o.forwardOnly, "unicycle: v >= 0 (no reversing): --reverse false");
}

std::optional<VehicleSpec> resolveVehicle(const CLI::App& cmd, const CommonOptions& o,
                                          const VehicleSpec& base) {
  VehicleSpec v = base;
  bool any = false;
  const auto given = [&](const char* flag) {
    const bool g = cmd.get_option_no_throw(flag) != nullptr && cmd.count(flag) > 0;
    any = any || g;
    return g;
  };
  if (given("--plant")) {
    // Another plant: its own defaults, not the map plant's settings.
    if (o.vehicle.plant != base.plant) v = VehicleSpec{}, v.maxSpeed = base.maxSpeed;
    v.plant = o.vehicle.plant;
  }
  if (given("--max-speed")) v.maxSpeed = o.vehicle.maxSpeed;
  // A flag the plant does not read (--max-accel on a unicycle) is refused, not ignored. A
  // command may register only some of the flags (saddles has --max-speed alone).
  std::vector<std::string> keys;
  if (given("--realiser")) {
    v.realiser = o.vehicle.realiser;
    keys.push_back("realiser");
  }
  for (const auto& [name, value] : o.vehicleSettings)
    if (given(vehicleFlag(name).c_str())) v.settings.set(name, value), keys.push_back(name);
  for (const auto& [name, value] : o.vehicleFlags)
    if (given(vehicleFlag(name).c_str())) v.settings.set(name, value), keys.push_back(name);
  const bool forwardOnly = given("--forward-only");
  if (forwardOnly) v.settings.set("reverse", 0.0), keys.push_back("reverse");
  if (!any) return std::nullopt;
  if (const auto why = checkVehicle(v, keys))
    throw UsageError((why->first == "reverse" && forwardOnly ? std::string("--forward-only")
                                                             : vehicleFlag(why->first)) +
                     ": " + why->second);
  return v;
}

void addPlannerOptions(CLI::App& app, PlannerSpec& p) {
  app.add_option("--plan-time", p.timeBudget,
                 "ompl:*: wall-clock cap of one plan (s), in (0, 3600]")
      ->capture_default_str();
  app.add_option("--plan-iterations", p.iterationBudget,
                 "ompl:*: stop planning after N <= 1e6 iterations (0 = time only)")
      ->capture_default_str();
  app.add_option("--objective", p.objective, "ompl:*: length | clearance")->capture_default_str();
  app.add_flag("--simplify,!--no-simplify", p.simplify, "ompl:*: simplify the planned path")
      ->capture_default_str();
  app.add_option("--clearance-margin", p.clearanceMargin,
                 "ompl:*: clearance (m) beyond the vehicle radius for valid states")
      ->capture_default_str();
  app.add_option("--start-repair", p.startRepair,
                 "ompl:*: largest move of an invalid measured start, fraction of the extent "
                 "(0 = refuse it)")
      ->capture_default_str();
  app.add_option("--plan-resolution", p.resolution,
                 "ompl:*: motion-check resolution, fraction of the space extent")
      ->capture_default_str();
  app.add_option("--path-spacing", p.pathSpacing,
                 "ompl:*: largest gap between tracked path states (m); 0 = 1% of the extent")
      ->capture_default_str();
  app.add_option("--replan-period", p.replanPeriod, "ompl:*: replan every T s (0 = plan once)")
      ->capture_default_str();
  app.add_option("--lookahead", p.tracker.lookahead, "ompl:*: tracker carrot distance (m)")
      ->capture_default_str();
  app.add_option("--track-speed", p.tracker.maxSpeed,
                 "ompl:*: tracker speed limit (m/s) on an unbounded vehicle (else the vehicle's)")
      ->capture_default_str();
  app.add_option("--track-gain", p.tracker.gain, "ompl:*: tracker gain (1/s)")
      ->capture_default_str();
}

void addTrialOptions(CLI::App& app, CommonOptions& o) {
  SimulationOptions& s = o.trial.simulation;
  app.add_option("--controller", o.controller.kind,
                 "A registered contender (`hybridbench contenders`): hybrid, single-barrier, ...")
      ->capture_default_str();
  app.add_option("--noise", o.noise.kind, "A noise model: " + NoiseRegistry::global().nameList())
      ->capture_default_str();
  app.add_option("--eps", o.noise.eps, "Noise bound |e| <= eps")->capture_default_str();
  app.add_option("--tau", o.noise.tau, "Noise hold time (s); horizon / tau <= 1e7")
      ->capture_default_str();
  app.add_option("--direction", o.direction, "Binary noise direction D1,D2 (default: across M)");
  app.add_option("--sigma", o.sigma, "Gaussian sigma before clipping, > 0 (default eps/2)");
  for (const std::string& plant : PlantRegistry::global().names())
    for (const NoiseChannel& c : PlantRegistry::global().find(plant)->noiseChannels())
      if (!o.channelEps.count(c.name))
        app.add_option(
            "--" + c.name + "-eps", o.channelEps[c.name],
            "Noise bound on the plant's " + c.name + " (" + c.unit + "), uniform, held for tau");
  app.add_option("--seed", o.seed, "Seed of every random draw, an integer in [0, 2^64-1]")
      ->capture_default_str();
  app.add_option("--horizon", s.horizon,
                 "Flow time horizon (s); horizon / step <= 1e7 (see bench/README.md)")
      ->capture_default_str();
  app.add_option("--goal-radius", o.trial.goalRadius, "Reached = |x - A_i| <= R; R > eps")
      ->capture_default_str();
  app.add_option("--integrator", o.integrator, "rk4 | dopri5")->capture_default_str();
  app.add_option("--step", s.integrator.step, "RK4 step / first Dormand-Prince step (s)")
      ->capture_default_str();
  app.add_option("--max-step", s.integrator.maxStep, "Largest Dormand-Prince step (s)")
      ->capture_default_str();
  app.add_option("--rtol", s.integrator.rtol, "Dormand-Prince relative tolerance")
      ->capture_default_str();
  app.add_option("--atol", s.integrator.atol, "Dormand-Prince absolute tolerance")
      ->capture_default_str();
  app.add_option("--event-tol", s.eventTolerance, "Event location tolerance (s)")
      ->capture_default_str();
  app.add_option("--priority", o.priority, "In C and D: jumps | flows | random")
      ->capture_default_str();
  app.add_option("--jump-policy", o.jumpPolicy, "Set-valued jump map: least | random")
      ->capture_default_str();
  app.add_option("--max-jumps", s.maxJumps, "Jump limit (<= 1e7)")->capture_default_str();
  app.add_option("--chatter-jumps", s.chattering.jumps,
                 "Chattering: more than K jumps (<= 1e5) ...")
      ->capture_default_str();
  app.add_option("--chatter-window", s.chattering.window, "... within W seconds")
      ->capture_default_str();
}

Vec parseVector(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = text.find(',', from);
    const std::string item =
        text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (item.empty()) throw UsageError(option + ": an empty item in '" + text + "'");
    double v = 0;
    const char* b = item.data();
    const char* e = b + item.size();
    while (b < e && *b == ' ') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e)
      throw UsageError(option + ": '" + item + "' is not a number");
    requireFinite(option, v);
    values.push_back(v);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (static_cast<int>(values.size()) > kMaxStateDim)
    throw UsageError(option + ": expected comma-separated numbers, got '" + text + "'");
  Vec out(static_cast<int>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) out[static_cast<int>(i)] = values[i];
  return out;
}

namespace {

// Why a command-line value cannot be used, or "" when it can.
std::string valueProblem(const std::string& value) {
  // CLI11 reads "" as 0 for a number and as no file for a path: `--max-speed ""` ran unbounded,
  // `--env ""` ran Example 5.1.
  if (value.empty()) return "empty value";
  // Values become paths and names in JSON and CSV results and in SLURM scripts: a byte that is
  // not UTF-8 ended a run with a JSON library error after its journal was written, a newline
  // broke the generated batch script.
  if (firstInvalidUtf8(value) != std::string::npos)
    return "not valid UTF-8 (at byte " + std::to_string(firstInvalidUtf8(value)) + ")";
  for (const char c : value)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
  return "";
}

}  // namespace

void refuseUnusableValues(CLI::App& app) {
  const CLI::Validator usable([](std::string& value) { return valueProblem(value); }, "", "USABLE");
  for (CLI::Option* opt : app.get_options())
    if (opt->get_type_size_max() > 0) opt->check(usable);
  for (CLI::App* sub : app.get_subcommands({})) refuseUnusableValues(*sub);
}

std::uint64_t parseSeed(const std::string& option, const std::string& text) {
  std::uint64_t v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const bool digits =
      !text.empty() && std::all_of(b, e, [](char c) { return c >= '0' && c <= '9'; });
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (!digits || ec != std::errc() || ptr != e)
    throw UsageError(option + ": must be an integer in [0, 2^64-1] written in decimal (got '" +
                     text + "')");
  return v;
}

void checkPlannerLimits(const PlannerSpec& p, double extent) {
  if (p.timeBudget > limits::kMaxPlanTime)
    throw UsageError("--plan-time: must be <= " + limits::text(limits::kMaxPlanTime) + " s (got " +
                     formatNumber(p.timeBudget) + ")");
  if (p.iterationBudget > limits::kMaxPlanIterations)
    throw UsageError("--plan-iterations: must be <= " + limits::text(limits::kMaxPlanIterations) +
                     " (got " + std::to_string(p.iterationBudget) + ")");
  if (p.resolution < limits::kMinPlanResolution)
    throw UsageError("--plan-resolution: must be >= " + limits::text(limits::kMinPlanResolution) +
                     " (got " + formatNumber(p.resolution) + ")");
  if (extent > 0 && p.pathSpacing > 0 && extent / p.pathSpacing > limits::kMaxPathStatesPerExtent)
    throw UsageError("--path-spacing: extent / spacing = " + formatNumber(extent / p.pathSpacing) +
                     " tracked states per extent, more than the limit " +
                     limits::text(limits::kMaxPathStatesPerExtent));
}

void checkProblemOptions(const CommonOptions& o) {
  const HysteresisParameters& h = o.hysteresis;
  requireFinite("--mu", h.mu);
  requireFinite("--lambda", h.lambda);
  requireFinite("--gamma", h.gamma);
  requireNonNegative("--max-speed", o.vehicle.maxSpeed);
  PlannerSpec p = o.planner;
  p.name = plannerNames().front();  // the planner's name is checked with --controller
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  checkPlannerLimits(p, 0.0);
}

namespace {

// The named flags of contender parameters, and the parameter each sets.
struct ParameterFlag {
  const char* option;
  const char* parameter;
};
constexpr ParameterFlag kParameterFlags[] = {
    {"--mu", "mu"},
    {"--lambda", "lambda"},
    {"--gamma", "gamma"},
    {"--plan-time", "plan_time"},
    {"--plan-iterations", "plan_iterations"},
    {"--objective", "objective"},
    {"--simplify", "simplify"},
    {"--clearance-margin", "clearance_margin"},
    {"--start-repair", "start_repair"},
    {"--plan-resolution", "resolution"},
    {"--path-spacing", "path_spacing"},
    {"--replan-period", "replan_period"},
    {"--lookahead", "lookahead"},
    {"--track-speed", "track_speed"},
    {"--track-gain", "tracker_gain"},
};

double flagValue(const CommonOptions& o, const std::string& parameter) {
  const PlannerSpec& p = o.planner;
  if (parameter == "mu") return o.hysteresis.mu;
  if (parameter == "lambda") return o.hysteresis.lambda;
  if (parameter == "gamma") return o.hysteresis.gamma;
  if (parameter == "plan_time") return p.timeBudget;
  if (parameter == "plan_iterations") return static_cast<double>(p.iterationBudget);
  if (parameter == "simplify") return p.simplify ? 1.0 : 0.0;
  if (parameter == "clearance_margin") return p.clearanceMargin;
  if (parameter == "start_repair") return p.startRepair;
  if (parameter == "resolution") return p.resolution;
  if (parameter == "path_spacing") return p.pathSpacing;
  if (parameter == "replan_period") return p.replanPeriod;
  if (parameter == "lookahead") return p.tracker.lookahead;
  if (parameter == "track_speed") return p.tracker.maxSpeed;
  return p.tracker.gain;  // tracker_gain
}

}  // namespace

std::string optionFor(const std::string& parameter) {
  for (const ParameterFlag& f : kParameterFlags)
    if (parameter == f.parameter) return f.option;
  return "--param " + parameter;
}

void contenderSpec(const CLI::App& cmd, CommonOptions& o) {
  ParameterValues& v = o.controller.params;
  for (const ParameterFlag& f : kParameterFlags) {
    if (cmd.get_option_no_throw(f.option) == nullptr || cmd.count(f.option) == 0) continue;
    if (std::string(f.parameter) == "objective")
      v.setChoice("objective", o.planner.objective);
    else
      v.set(f.parameter, flagValue(o, f.parameter));
  }
  if (cmd.get_option_no_throw("--no-simplify") && cmd.count("--no-simplify") > 0)
    v.set("simplify", o.planner.simplify ? 1.0 : 0.0);
  std::vector<std::string> named;
  for (const std::string& entry : o.params) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
      throw UsageError("--param: expected NAME=VALUE (got '" + entry + "')");
    const std::string name = entry.substr(0, eq), text = entry.substr(eq + 1);
    // A repeated name is refused: the last one used to win without a word.
    if (std::find(named.begin(), named.end(), name) != named.end())
      throw UsageError("--param: " + name + " is given twice");
    named.push_back(name);
    double x = 0;
    const char* b = text.data();
    const char* e = b + text.size();
    const auto [ptr, ec] = std::from_chars(b, e, x);
    if (text == "true" || text == "false")
      v.set(name, text == "true" ? 1.0 : 0.0);
    else if (ec == std::errc() && ptr == e)
      v.set(name, x);
    else
      v.setChoice(name, text);
  }
}

void rethrowForCommandLine(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const ParameterError& p) {
    const std::string option = p.field() == "controller" ? "--controller" : optionFor(p.field());
    throw UsageError(option + ": " + p.reason());
  } catch (const NotApplicable& n) {
    throw UsageError(std::string("--controller: ") + n.what());
  }
}

void finishTrialOptions(CommonOptions& o, const Problem& problem) {
  SimulationOptions& s = o.trial.simulation;
  o.trial.seed = parseSeed("--seed", o.seed);
  if (o.sigma) {
    requirePositive("--sigma", *o.sigma);
    o.noise.sigma = *o.sigma;
  }
  if (o.integrator == "rk4")
    s.integrator.kind = IntegratorKind::kRK4;
  else if (o.integrator == "dopri5")
    s.integrator.kind = IntegratorKind::kDormandPrince;
  else
    throw UsageError("--integrator: unknown '" + o.integrator + "' (known: rk4, dopri5)");
  if (o.priority == "jumps")
    s.priority = Priority::kJumpsFirst;
  else if (o.priority == "flows")
    s.priority = Priority::kFlowsFirst;
  else if (o.priority == "random")
    s.priority = Priority::kRandom;
  else
    throw UsageError("--priority: unknown '" + o.priority + "' (known: jumps, flows, random)");
  if (o.jumpPolicy == "least")
    s.jumpPolicy = JumpPolicy::kLeastScore;
  else if (o.jumpPolicy == "random")
    s.jumpPolicy = JumpPolicy::kRandom;
  else
    throw UsageError("--jump-policy: unknown '" + o.jumpPolicy + "' (known: least, random)");
  requirePositive("--event-tol", s.eventTolerance);
  if (!o.direction.empty()) o.noise.direction = parseVector("--direction", o.direction);
  o.noise.channels.clear();
  for (const auto& [name, eps] : o.channelEps)
    if (eps) o.noise.channels.emplace_back(name, *eps);
  o.trial.noise = o.noise;
  o.trial.start = o.resolvedStart ? *o.resolvedStart : parseVector("--start", o.start);
  if (o.mode < 0 || (o.modeGiven && o.mode == 0))
    throw UsageError("--mode: must be between 1 and " + std::to_string(problem.system->numModes()) +
                     " (got " + std::to_string(o.mode) + ")");
  o.trial.mode = o.mode - 1;
  validate(problem, o.trial);
  if (o.noise.direction.size() > 0 && o.noise.direction.size() != o.trial.start.size())
    throw UsageError("--direction: needs " + std::to_string(o.trial.start.size()) + " numbers");
}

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

EnvironmentSpec loadEnvOrThrow(const std::string& path) {
  try {
    return loadEnvironment(path);
  } catch (const EnvironmentError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace hb
