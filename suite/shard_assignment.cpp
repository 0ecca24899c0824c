// Cost-balanced shard assignment (see shard_assignment.hpp).
#include "suite/shard_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>

#include "experiment/noise_registry.hpp"
#include "experiment/problem.hpp"

namespace hb {

namespace {

// Cost constants in arbitrary units (only their ratios matter), fitted (least squares over the
// groups) to the CPU time per group of the paper suite run as 4 shards with --threads 1 (the
// journals' wall_time, scaled per shard to its user CPU time). Rounded to two digits; the fit
// predicts a largest/smallest shard ratio of about 1.15 for that run.
constexpr double kDurationFraction = 0.5;      // trial flow time / horizon (also absorbs a trial's
                                               // fixed setup cost) ...
constexpr double kHeldDurationFraction = 1.0;  // ... unless the separatrix adversary holds
                                               // saddle starts on the boundary (Theorem 2.6)
constexpr double kForcedJumps = 8.0;  // a hybrid controller held there keeps jumping (each jump
                                      // located by root finding): cost per second x this
constexpr double kExamplePerSecond = 0.025;  // Example 5.1 (closed form), per second of flow
constexpr double kMapPerSecond = 1.3;        // a map's fields and controller, per second of flow
constexpr double kCirclePerSecond = 0.23;    // per circle of the map (FCL sphere distance)
constexpr double kShapePerSecond = 1.1;      // per box or convex polygon part (FCL GJK distance)
constexpr double kPerNoiseSwitch = 0.001;    // a noise switch restarts the integration
constexpr double kPerFeasiblePlan = 0.2;     // RRTConnect / RRT: stops at the first solution
constexpr double kPerPlanIteration = 1.0;    // an optimizing planner spends its whole budget
constexpr double kPerPlanSecond = 1000.0;    // ... or its wall-clock cap, without an iteration one

// Kinds of noise that draw a new value every hold time tau.
bool heldNoise(const std::string& kind) {
  return NoiseRegistry::global().get(kind).held();
}

// Planners that return their first solution; the others (RRT*, BIT*, FMT*, PRM*, ...) keep
// optimizing until the iteration budget is spent.
bool stopsAtFirstSolution(const std::string& planner) {
  return planner == "RRTConnect" || planner == "RRT";
}

// Mean bisection rounds after the grid, over the brackets the tolerance can fall in ([0, e0],
// [e0, e1], ...): each halves its bracket until it is below the resolution or the step limit.
double expectedBisectionRounds(const SuiteSpec& spec) {
  if (spec.eps.empty()) return 0.0;
  double sum = 0.0, lo = 0.0;
  for (double hi : spec.eps) {
    const double ratio = (hi - lo) / spec.toleranceResolution;
    const double steps = ratio > 1 ? std::ceil(std::log2(ratio)) : 0.0;
    sum += std::min<double>(steps, spec.toleranceMaxSteps);
    lo = hi;
  }
  return sum / static_cast<double>(spec.eps.size());
}

// Cost of one second of flow on the group's environment.
double flowCost(const TrialGroup& g) {
  if (!g.env->map) return kExamplePerSecond;
  double c = kMapPerSecond;
  for (const ObstacleSpec& o : g.env->map->obstacles) {
    if (o.kind == ObstacleKind::kCircle)
      c += kCirclePerSecond;
    else
      c += kShapePerSecond * static_cast<double>(std::max<std::size_t>(1, o.convexParts.size()));
  }
  for (const SolidSpec& o : g.env->map->solids)  // a 3-D map: a sphere costs as a disk
    c += o.kind == SolidKind::kSphere ? kCirclePerSecond : kShapePerSecond;
  return c;
}

// The separatrix adversary attacking starts next to a saddle (or on Example 5.1's M): the
// trials that it holds there run to the horizon.
bool attacksBoundary(const TrialGroup& g) {
  return NoiseRegistry::global().get(g.noise->spec.kind).holdsAtSaddle() &&
         g.startSet->kind == StartSetKind::kSaddle;
}

// The estimated cost of one trial of the group.
double trialCost(const SuiteSpec& spec, const TrialGroup& g) {
  const bool held = attacksBoundary(g);
  const double duration =
      (held ? kHeldDurationFraction : kDurationFraction) * spec.simulation.horizon;
  double cost =
      duration * flowCost(g) * (held && g.problem->system->numModes() > 1 ? kForcedJumps : 1.0);
  const NoiseSpec& noise = g.noise->spec;
  if (heldNoise(noise.kind) && noise.tau > 0)
    cost += kPerNoiseSwitch * flowCost(g) * duration / noise.tau;
  if (g.family == "ompl" || g.family == "ompl-control") {
    const PlannerSpec& p = g.problem->plannerSpec;
    const double plans = 1.0 + (p.replanPeriod > 0 ? duration / p.replanPeriod : 0.0);
    const double plan = stopsAtFirstSolution(p.name) ? kPerFeasiblePlan
                        : p.iterationBudget > 0
                            ? kPerPlanIteration * static_cast<double>(p.iterationBudget)
                            : kPerPlanSecond * p.timeBudget;
    cost += plans * plan;
  }
  return cost;
}

}  // namespace

double estimatedGroupCost(const SuiteSpec& spec, const TrialGroup& g) {
  const double trials = static_cast<double>(g.starts.size()) * g.repeats;
  const double levels =
      g.zeroNoise() ? 1.0 : static_cast<double>(spec.eps.size()) + expectedBisectionRounds(spec);
  return std::max(trials * levels * trialCost(spec, g), std::numeric_limits<double>::min());
}

std::vector<int> assignShards(const std::vector<double>& costs, int shards) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  // Min-heap of (load, shard): the least loaded shard, the lower one on a tie.
  using Slot = std::pair<double, int>;
  std::priority_queue<Slot, std::vector<Slot>, std::greater<Slot>> heap;
  for (int s = 0; s < shards; ++s) heap.push({0.0, s});
  std::vector<int> shardOf(costs.size(), 0);
  for (std::size_t i : order) {
    Slot slot = heap.top();
    heap.pop();
    shardOf[i] = slot.second;
    slot.first += costs[i];
    heap.push(slot);
  }
  return shardOf;
}

namespace {

std::vector<double> groupCosts(const SuiteSpec& spec, const SuitePlan& plan) {
  std::vector<double> costs;
  for (const TrialGroup& g : plan.groups) costs.push_back(estimatedGroupCost(spec, g));
  return costs;
}

// The shard of each group. A cell's groups (one environment, contender and start set: its
// zero-noise group and its noisy ones) go to one shard together, because a noisy group's
// tolerance is scored over the starts its zero-noise twin reaches.
std::vector<int> groupShards(const std::vector<double>& costs, const SuitePlan& plan, int shards) {
  std::map<std::tuple<const void*, const void*, const void*>, int> cellIndex;
  std::vector<int> cellOf;
  std::vector<double> cellCost;
  for (std::size_t i = 0; i < plan.groups.size(); ++i) {
    const TrialGroup& g = plan.groups[i];
    const auto [it, added] =
        cellIndex.try_emplace({g.env, g.contender, g.startSet}, static_cast<int>(cellCost.size()));
    if (added) cellCost.push_back(0.0);
    cellOf.push_back(it->second);
    cellCost[static_cast<std::size_t>(it->second)] += costs[i];
  }
  const std::vector<int> shardOfCell = assignShards(cellCost, shards);
  std::vector<int> shardOf;
  for (int c : cellOf) shardOf.push_back(shardOfCell[static_cast<std::size_t>(c)]);
  return shardOf;
}

}  // namespace

std::vector<const TrialGroup*> shardGroups(const SuiteSpec& spec, const SuitePlan& plan, int shard,
                                           int shards) {
  const std::vector<int> shardOf = groupShards(groupCosts(spec, plan), plan, shards);
  std::vector<const TrialGroup*> mine;
  for (std::size_t i = 0; i < plan.groups.size(); ++i)
    if (shardOf[i] == shard) mine.push_back(&plan.groups[i]);
  return mine;
}

ShardBalance shardBalance(const SuiteSpec& spec, const SuitePlan& plan, int shards) {
  const std::vector<double> costs = groupCosts(spec, plan);
  const std::vector<int> shardOf = groupShards(costs, plan, shards);
  ShardBalance b;
  b.load.assign(static_cast<std::size_t>(shards), 0.0);
  for (std::size_t i = 0; i < costs.size(); ++i)
    b.load[static_cast<std::size_t>(shardOf[i])] += costs[i];
  const auto [lo, hi] = std::minmax_element(b.load.begin(), b.load.end());
  b.maxOverMin = *lo > 0 ? *hi / *lo : std::numeric_limits<double>::infinity();
  return b;
}

}  // namespace hb
