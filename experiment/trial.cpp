#include "experiment/trial.hpp"

#include "experiment/noise_registry.hpp"
#include "planners/plan_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/limits.hpp"
#include "core/nearest_saddle_noise.hpp"
#include "core/terminal_set.hpp"
#include "environments/map_limits.hpp"
#include "plants/plant_noise.hpp"
#include "plants/plant_registry.hpp"
#include "plants/realised_controller.hpp"

namespace hb {

double stepBound(const SimulationOptions& s) {
  const double h =
      s.integrator.kind == IntegratorKind::kRK4 ? s.integrator.step : s.integrator.maxStep;
  return s.horizon / h;
}

bool holdsNoise(const NoiseSpec& n) {
  return NoiseRegistry::global().get(n.kind).held();
}

double noiseSwitchBound(const SimulationOptions& s, const NoiseSpec& n) {
  const double channels = n.hasChannels() ? s.horizon / n.tau : 0.0;
  return NoiseRegistry::global().get(n.kind).switchBound(n, s.horizon) + channels;
}

double chatterEventBound(const SimulationOptions& s) {
  return (s.horizon / s.chattering.window + 1.0) * std::max(s.chattering.jumps, 1);
}

double arcSampleBound(const SimulationOptions& s, const NoiseSpec& n) {
  const double jumps = std::min(static_cast<double>(s.maxJumps), chatterEventBound(s));
  return stepBound(s) / std::max(s.recordEvery, 1) + 2 * jumps + 2 * noiseSwitchBound(s, n);
}

namespace {

std::string stateNamesText(const Problem& problem) {
  std::string s;
  for (int i = 0; i < problem.plant->stateDim(); ++i)
    s += (i ? ", " : "") + problem.plant->componentName(i);
  return s;
}

// Every named noise channel must be one of the plant's (a heading noise on a double integrator
// is a mistake, not a no-op).
void checkChannels(const Problem& problem, const NoiseSpec& noise) {
  const std::vector<NoiseChannel> have = plantType(problem.vehicle).noiseChannels();
  for (const auto& [name, eps] : noise.channels) {
    bool found = false;
    for (const NoiseChannel& c : have) found = found || c.name == name;
    if (found) continue;
    std::string known;
    for (const NoiseChannel& c : have) known += (known.empty() ? "" : ", ") + c.name;
    throw UsageError("--" + name + "-eps: the " + problem.vehicle.plant + " plant has no " + name +
                     " (its noise channels: " + (known.empty() ? "none" : known) + ")");
  }
}

std::string over(double value, double limit) {
  return formatNumber(value) + ", more than the limit " + limits::text(limit);
}

// The limits of core/limits.hpp on one trial; the options are known to be positive.
void checkWork(const Problem& problem, const TrialSpec& spec) {
  const SimulationOptions& s = spec.simulation;
  const bool rk4 = s.integrator.kind == IntegratorKind::kRK4;
  if (stepBound(s) > limits::kMaxStepsPerTrial)
    throw UsageError(std::string(rk4 ? "--horizon / --step" : "--horizon / --max-step") +
                     ": integration steps per trial " +
                     over(stepBound(s), limits::kMaxStepsPerTrial));
  if (!rk4 && s.integrator.rtol < limits::kMinRtol)
    throw UsageError("--rtol: must be >= " + limits::text(limits::kMinRtol) +
                     " (below round-off every step is the minimum step; got " +
                     formatNumber(s.integrator.rtol) + ")");
  if (!rk4 && s.integrator.atol < limits::kMinAtol)
    throw UsageError("--atol: must be >= " + limits::text(limits::kMinAtol) + " (got " +
                     formatNumber(s.integrator.atol) + ")");
  if (noiseSwitchBound(s, spec.noise) > limits::kMaxNoiseSwitches)
    throw UsageError(
        std::string(holdsNoise(spec.noise) ? "--horizon / --tau" : "--horizon / --eps") +
        ": noise switches per trial " +
        over(noiseSwitchBound(s, spec.noise), limits::kMaxNoiseSwitches));
  if (chatterEventBound(s) > limits::kMaxChatterEvents)
    throw UsageError(
        "--horizon / --chatter-window x --chatter-jumps: jumps and restarts the "
        "chattering limit allows " +
        over(chatterEventBound(s), limits::kMaxChatterEvents));
  if (s.maxJumps > limits::kMaxJumps)
    throw UsageError("--max-jumps: " + over(s.maxJumps, limits::kMaxJumps));
  if (s.chattering.jumps > limits::kMaxChatterJumps)
    throw UsageError("--chatter-jumps: " + over(s.chattering.jumps, limits::kMaxChatterJumps));
  if (s.recordArc && arcSampleBound(s, spec.noise) > limits::kMaxArcSamples)
    throw UsageError(
        "--horizon: the recorded arc may hold " +
        over(arcSampleBound(s, spec.noise), limits::kMaxArcSamples) +
        " samples (steps / --record-every + 2 jumps + 2 noise switches); raise --record-every");
  const double period = problem.plannerSpec.replanPeriod;
  if (problem.plansPaths() && period > 0 && s.horizon / period > limits::kMaxReplans)
    throw UsageError("--horizon / --replan-period: plans per trial " +
                     over(s.horizon / period, limits::kMaxReplans));
}

}  // namespace

namespace {

// A start far out (1e300) overflows the controllers' V and every distance: refused, with the
// maps' coordinate bound. A start inside the bounds where the contender's flow set is not
// defined (a hybrid's V_q infinite on an obstacle inflated for a look-ahead plant) is not
// refused: the trial records no_solution at t = 0, an outcome of the contender.
void requireStartInRange(const TrialSpec& spec) {
  for (int i = 0; i < spec.start.size(); ++i)
    if (std::abs(spec.start[i]) > map_limits::kMaxCoordinate)
      throw UsageError("--start: coordinate " + std::to_string(i + 1) + " is " +
                       formatNumber(spec.start[i]) + ", beyond the coordinate bound " +
                       formatNumber(map_limits::kMaxCoordinate));
}

}  // namespace

void validate(const Problem& problem, const TrialSpec& spec) {
  validate(spec.noise);
  checkChannels(problem, spec.noise);
  if (spec.start.size() != problem.system->dimension())
    throw UsageError("--start: needs " + std::to_string(problem.system->dimension()) +
                     " comma-separated numbers, the " + problem.vehicle.plant + " plant's state (" +
                     stateNamesText(problem) + ")");
  for (int i = 0; i < spec.start.size(); ++i) requireFinite("--start", spec.start[i]);
  if (spec.mode < -1 || spec.mode >= problem.system->numModes())
    throw UsageError("--mode: must be between 1 and " + std::to_string(problem.system->numModes()) +
                     " (got " + std::to_string(spec.mode + 1) + ")");
  requireStartInRange(spec);
  requirePositive("--goal-radius", spec.goalRadius);
  if (spec.goalRadius <= spec.noise.eps)
    throw UsageError("--goal-radius: must exceed --eps (" + formatNumber(spec.noise.eps) +
                     "): noise of size eps moves a gradient law's equilibrium by up to eps");
  const SimulationOptions& s = spec.simulation;
  requirePositive("--horizon", s.horizon);
  requirePositive("--step", s.integrator.step);
  requirePositive("--rtol", s.integrator.rtol);
  requirePositive("--atol", s.integrator.atol);
  requirePositive("--max-step", s.integrator.maxStep);
  requirePositive("--chatter-window", s.chattering.window);
  if (s.chattering.jumps < 1) throw UsageError("--chatter-jumps: must be >= 1");
  if (s.maxJumps < 0) throw UsageError("--max-jumps: must be >= 0");
  if (s.recordEvery < 1) throw UsageError("--record-every: must be >= 1");
  checkWork(problem, spec);
  if (problem.planning) {
    const PlanningContext& c = *problem.planning;
    const Vec p = problem.decisionPoint(spec.start).head(c.dimension());
    if ((p.array() < c.lo.array()).any() || (p.array() > c.hi.array()).any())
      throw UsageError("--start: outside the map's bounds");
    const double d = c.obstacles->clearance(p).distance;
    if (d <= problem.plannerSpec.clearanceMargin) {
      std::string m = "--start: in collision for the planner (clearance ";
      m += formatNumber(d);
      m += " <= clearance margin ";
      m += formatNumber(problem.plannerSpec.clearanceMargin);
      m += " beyond the vehicle radius)";
      throw UsageError(m);
    }
  }
}

namespace {

// The noise of a trial attacked at one saddle (null: the problem's own boundary), binary noise
// reading the boundary's normal at `at` (a decision point).
std::unique_ptr<NoiseModel> makeSaddleNoise(const Problem& problem, const TrialSpec& spec,
                                            const Problem::SaddleBoundary* saddle, const Vec& at) {
  NoiseContext ctx;
  ctx.boundary = saddle ? saddle->boundary : problem.boundary;
  ctx.at = at;
  // 3-D maps: the saddle's unstable subspace is a plane, and the separatrix adversary attacks
  // it across the stable curve; a hyperplane would leave the second unstable direction free.
  if (saddle && saddle->unstable.cols() > 0) {
    ctx.saddle = saddle->saddle;
    ctx.unstable = saddle->unstable;
  }
  auto workspace = makeNoise(spec.noise, ctx);
  if (!problem.realiser || problem.realiser->isIdentity()) return workspace;
  std::vector<PlantNoise::Channel> channels;
  for (const NoiseChannel& c : plantType(problem.vehicle).noiseChannels())
    for (const auto& [name, eps] : spec.noise.channels)
      if (name == c.name) channels.push_back({c.first, c.count, eps});
  // The Theorem 2.6 adversary classifies the full state against the loop's own stable manifold
  // (through the realiser's side point); the other models see the decision point.
  const SaddleRates rates =
      saddle && NoiseRegistry::global().get(spec.noise.kind).readsManifoldSide()
          ? SaddleRates{saddle->unstableRate, saddle->stableRate}
          : SaddleRates{};
  return std::make_unique<PlantNoise>(std::move(workspace), problem.realiser,
                                      problem.workspaceSystem, problem.plant->stateDim(),
                                      std::move(channels), spec.noise.tau, rates);
}

}  // namespace

std::unique_ptr<NoiseModel> makeTrialNoise(const Problem& problem, const TrialSpec& spec) {
  const Vec z0 = problem.decisionPoint(spec.start);
  const Problem::SaddleBoundary* first = problem.saddleFor(spec.start);
  const bool aimsAtSaddles =
      spec.noise.eps > 0 && NoiseRegistry::global().get(spec.noise.kind).needsBoundary(spec.noise);
  if (!aimsAtSaddles || problem.attackSaddles.size() < 2)
    return makeSaddleNoise(problem, spec, first, z0);
  // Several saddles: the model of the one nearest the state is in force (its decision boundary
  // is the one the state is at). Binary noise reads the start's boundary at the start and every
  // other at its saddle, where a trial meets it.
  std::vector<NearestSaddleNoise::Part> parts;
  for (const Problem::SaddleBoundary& s : problem.attackSaddles)
    parts.push_back({s.saddle, makeSaddleNoise(problem, spec, &s, &s == first ? z0 : s.saddle)});
  std::shared_ptr<const Realiser> realiser = problem.realiser;
  NearestSaddleNoise::Locate locate = [realiser](const Vec& x, Vec& z) {
    if (realiser) {
      realiser->decisionPoint(x, z);
    } else {
      z = x.head(z.size());
    }
  };
  // Half the bound, as the separatrix adversary's own band: a handover needs the state to move
  // at least eps / 4 towards the other saddle.
  return std::make_unique<NearestSaddleNoise>(std::move(parts), std::move(locate),
                                              0.5 * spec.noise.eps);
}

namespace {

// A plan-and-track trial, on a planar or a 3-D map: a fresh tracker (the supervisor gives it its
// path at t = 0), realised on the plant like every workspace contender, and the supervisor.
TrialResult runPlannerTrial(const Problem& problem, const TrialSpec& spec) {
  TrialResult r;
  r.goalRadius = spec.goalRadius;
  r.initialMode = 0;
  const GoalBalls goal(problem.environment.targets, spec.goalRadius);
  std::vector<const TerminalSet*> terminals{&goal};
  for (const auto& h : problem.hazards) terminals.push_back(h.get());
  auto tracker = std::make_shared<PathTracker>(problem.plannerSpec.tracker,
                                               TrackedPath({problem.planning->goal}));
  std::shared_ptr<const Controller> driver = tracker;
  if (!problem.realiser->isIdentity())
    driver = std::make_shared<RealisedController>(tracker, problem.realiser);
  const ClosedLoop loop(problem.plant, driver);
  PlanSupervisor supervisor(problem.planning, problem.plannerSpec, *tracker, spec.seed);
  auto noise = makeTrialNoise(problem, spec);
  const Simulator sim(spec.simulation);
  r.sim = sim.run(loop, *noise, spec.start, 0, terminals, spec.seed, &supervisor);
  r.plan = supervisor.record();
  return r;
}

}  // namespace

TrialResult runTrial(const Problem& problem, const TrialSpec& spec) {
  if (problem.planning) return runPlannerTrial(problem, spec);
  TrialResult r;
  r.goalRadius = spec.goalRadius;
  r.initialMode = spec.mode >= 0 ? spec.mode : problem.controller->initialMode(spec.start);
  const GoalBalls goal(problem.environment.targets, spec.goalRadius);
  std::vector<const TerminalSet*> terminals{&goal};
  for (const auto& h : problem.hazards) terminals.push_back(h.get());
  auto noise = makeTrialNoise(problem, spec);
  const Simulator sim(spec.simulation);
  r.sim = sim.run(*problem.system, *noise, spec.start, r.initialMode, terminals, spec.seed);
  return r;
}

}  // namespace hb
