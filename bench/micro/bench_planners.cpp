// OMPL planning and plan tracking: planning time per planner on the paper's map and the 20-disk
// forest (fixed seed and iteration budget, so every repetition does the same work), one tracking
// control evaluation on a path of 100 states, and the suite's planning wrapper plan() against
// calling OMPL directly on the same problem (same seeded objects, same seed, same iteration
// budget, no simplification).
#include <benchmark/benchmark.h>

#include <map>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "planners/ompl_planner.hpp"
#include "planners/path_tracker.hpp"

namespace hb {
namespace {

const PlanningContext& context(const std::string& name) {
  static std::map<std::string, PlanningContext> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const EnvironmentSpec env =
      loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/" + name + ".yaml");
  const MapFields f = buildMapFields(env);
  return cache.emplace(name, makePlanningContext(env, f.obstacles)).first->second;
}

Vec startOf(const std::string& map) {
  Vec s(2);
  s << (map == "paper_ex52" ? 0.6008449 : 0.0), 0.0;
  return s;
}

PlannerSpec spec(const char* planner, long iterations, bool simplify) {
  PlannerSpec s;
  s.name = planner;
  s.iterationBudget = iterations;
  s.timeBudget = 60.0;
  s.simplify = simplify;
  return s;
}

void BM_Plan(benchmark::State& state, const char* planner, const char* map) {
  const PlanningContext& ctx = context(map);
  const PlannerSpec s = spec(planner, state.range(0), true);
  double planning = 0, simplification = 0;
  for (auto _ : state) {
    const PlanResult r = plan(ctx, s, startOf(map), 7);
    if (r.status != PlanStatus::kExact) state.SkipWithError("no exact plan");
    planning += r.planningTime;
    simplification += r.simplificationTime;
    benchmark::DoNotOptimize(r.pathLength);
  }
  state.counters["solve_ms"] = benchmark::Counter(1e3 * planning / state.iterations());
  state.counters["simplify_ms"] = benchmark::Counter(1e3 * simplification / state.iterations());
}

#define HB_PLAN(planner, map, it)                             \
  BENCHMARK_CAPTURE(BM_Plan, planner##_##map, #planner, #map) \
      ->Arg(it)                                               \
      ->Unit(benchmark::kMillisecond)

HB_PLAN(RRTConnect, paper_ex52, 5000);
HB_PLAN(RRTstar, paper_ex52, 1000);
HB_PLAN(InformedRRTstar, paper_ex52, 1000);
HB_PLAN(BITstar, paper_ex52, 1000);
HB_PLAN(FMT, paper_ex52, 3000);
HB_PLAN(PRMstar, paper_ex52, 1000);
HB_PLAN(LazyPRMstar, paper_ex52, 1000);
HB_PLAN(RRTConnect, forest20, 5000);
HB_PLAN(RRTstar, forest20, 1000);
HB_PLAN(InformedRRTstar, forest20, 1000);
HB_PLAN(BITstar, forest20, 1000);
HB_PLAN(FMT, forest20, 3000);
HB_PLAN(PRMstar, forest20, 1000);
HB_PLAN(LazyPRMstar, forest20, 1000);

// One control evaluation (carrot search, pure pursuit law) on a 100-state path, at measurements
// spread along it (so the branch predictor cannot learn one search).
void BM_Tracker_Control(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Vec> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 3.0 * i / (n - 1);
    pts.emplace_back(2);
    pts.back() << t, 0.3 * std::sin(2 * t);
  }
  const PathTracker tracker(TrackerGains{}, TrackedPath(pts));
  std::vector<std::pair<Vec, int>> ys;
  for (int k = 0; k < 64; ++k) {
    const int q = (k * 37) % (n - 1);
    Vec y = pts[static_cast<std::size_t>(q)];
    y[0] += 0.01;
    y[1] += 0.02;
    ys.emplace_back(y, q);
  }
  Vec u(2);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [y, q] = ys[i++ & 63];
    tracker.control(y, q, u);
    benchmark::DoNotOptimize(u.data());
    benchmark::DoNotOptimize(tracker.jumpSetValue(y, q));
  }
}
BENCHMARK(BM_Tracker_Control)->Arg(100)->Arg(10000);

// The wrapper: plan() (validation, budget, path extraction, interpolation, FCL re-check).
void BM_Wrapper_Plan(benchmark::State& state, const char* planner, const char* map) {
  const PlanningContext& ctx = context(map);
  const PlannerSpec s = spec(planner, state.range(0), false);
  for (auto _ : state) benchmark::DoNotOptimize(plan(ctx, s, startOf(map), 7).pathLength);
}

// OMPL directly: the same objects (built by makeOmplSetup), solve() with OMPL's
// IterationTerminationCondition, the solution path's length.
void BM_Wrapper_Direct(benchmark::State& state, const char* planner, const char* map) {
  const PlanningContext& ctx = context(map);
  const PlannerSpec s = spec(planner, state.range(0), false);
  for (auto _ : state) {
    const OmplSetup o = makeOmplSetup(ctx, s, startOf(map), 7);
    ompl::base::IterationTerminationCondition it(static_cast<unsigned>(state.range(0)));
    o.planner->solve(ompl::base::PlannerTerminationCondition(it));
    benchmark::DoNotOptimize(o.pdef->getSolutionPath()->length());
  }
}

#define HB_WRAP(planner, map, it)                                       \
  BENCHMARK_CAPTURE(BM_Wrapper_Plan, planner##_##map, #planner, #map)   \
      ->Arg(it)                                                         \
      ->Unit(benchmark::kMillisecond);                                  \
  BENCHMARK_CAPTURE(BM_Wrapper_Direct, planner##_##map, #planner, #map) \
      ->Arg(it)                                                         \
      ->Unit(benchmark::kMillisecond)

HB_WRAP(RRTConnect, paper_ex52, 5000);
HB_WRAP(RRTstar, paper_ex52, 1000);
HB_WRAP(RRTConnect, forest20, 5000);
HB_WRAP(RRTstar, forest20, 1000);

}  // namespace
}  // namespace hb

namespace hb {
namespace {

// The FCL re-check of a plan's minimum clearance (resolution / 10), the main post-processing
// cost of plan() over OMPL's solve().
void BM_Wrapper_Recheck(benchmark::State& state, const char* planner, const char* map) {
  const PlanningContext& ctx = context(map);
  const PlannerSpec s = spec(planner, state.range(0), false);
  const PlanResult r = plan(ctx, s, startOf(map), 7);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        pathClearance(*ctx.obstacles, r.path, 0.1 * s.resolution * ctx.extent()));
  state.counters["states"] = static_cast<double>(r.path.size());
}
BENCHMARK_CAPTURE(BM_Wrapper_Recheck, RRTConnect_paper_ex52, "RRTConnect", "paper_ex52")->Arg(5000);
BENCHMARK_CAPTURE(BM_Wrapper_Recheck, RRTConnect_forest20, "RRTConnect", "forest20")->Arg(5000);

}  // namespace
}  // namespace hb
