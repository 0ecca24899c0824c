// Controllers on obstacle maps: one control evaluation (kappa, h_C, h_D at one measurement), u
// alone, and one whole 20 s trial with noise held 0.01 s, on the paper's map and on the 20-disk
// forest.
#include <benchmark/benchmark.h>

#include <map>

#include "bench/micro/bench_points.hpp"
#include "bench/micro/bench_trial_spec.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

namespace hb {
namespace {

struct MapProblems {
  Problem single, hybrid;
  Vec y;  // bench::nearFirstSaddle
};

const MapProblems& problems(const std::string& name) {
  static std::map<std::string, MapProblems> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const EnvironmentSpec env =
      loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/" + name + ".yaml");
  const MapFields f = buildMapFields(env);
  ControllerSpec s;
  s.kind = "single-barrier";
  Problem single = makeMapProblem(env, f, s);
  // The controller itself, also where the construction is refused (forest20: traps).
  Problem hybrid = single;
  hybrid.controller = makeBladeHybrid(env, f, mapHysteresis(env, HysteresisParameters{}));
  hybrid.system = std::make_shared<ClosedLoop>(hybrid.plant, hybrid.controller);
  return cache
      .emplace(name, MapProblems{std::move(single), std::move(hybrid), bench::nearFirstSaddle(f)})
      .first->second;
}

const Problem& pick(const std::string& map, bool hybrid) {
  const MapProblems& p = problems(map);
  return hybrid ? p.hybrid : p.single;
}

// A measurement inside the barrier support of the first saddle's obstacle, in a mode where
// the saddle's blade is active: the expensive case.
const Vec& nearSaddle(const std::string& map) {
  return problems(map).y;
}

void BM_Map_ControlEvaluation(benchmark::State& state, const char* map, bool hybrid) {
  const Problem& p = pick(map, hybrid);
  Vec y = nearSaddle(map), u(2);
  const int q = p.controller->initialMode(y);
  for (auto _ : state) {
    p.controller->control(y, q, u);
    const double c = p.controller->flowSetValue(y, q);
    const double d = p.controller->jumpSetValue(y, q);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(c + d);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Map_ControlEvaluation, paper_single, "paper_ex52", false);
BENCHMARK_CAPTURE(BM_Map_ControlEvaluation, paper_hybrid, "paper_ex52", true);
BENCHMARK_CAPTURE(BM_Map_ControlEvaluation, forest_single, "forest20", false);
BENCHMARK_CAPTURE(BM_Map_ControlEvaluation, forest_hybrid, "forest20", true);

// u alone at a new measurement each time: what an integrator stage inside a step costs (the
// hybrid controller's region query without the flip; its cache never hits here).
void BM_Map_Control(benchmark::State& state, const char* map, bool hybrid) {
  const Problem& p = pick(map, hybrid);
  Vec y = nearSaddle(map), u(2);
  const int q = p.controller->initialMode(y);
  for (auto _ : state) {
    p.controller->control(y, q, u);
    benchmark::DoNotOptimize(u);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Map_Control, paper_single, "paper_ex52", false);
BENCHMARK_CAPTURE(BM_Map_Control, paper_hybrid, "paper_ex52", true);
BENCHMARK_CAPTURE(BM_Map_Control, forest_single, "forest20", false);
BENCHMARK_CAPTURE(BM_Map_Control, forest_hybrid, "forest20", true);

void BM_Map_Trial20s(benchmark::State& state, const char* map, bool hybrid) {
  const Problem& p = pick(map, hybrid);
  TrialSpec t = bench::twentySecondTrial(nearSaddle(map));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    t.seed = ++seed;
    const TrialResult r = runTrial(p, t);
    benchmark::DoNotOptimize(r.sim.x);
  }
}
BENCHMARK_CAPTURE(BM_Map_Trial20s, paper_single, "paper_ex52", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Map_Trial20s, paper_hybrid, "paper_ex52", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Map_Trial20s, forest_single, "forest20", false)
    ->Unit(benchmark::kMillisecond);  // beside bench_3d.cpp's 3-D forest
BENCHMARK_CAPTURE(BM_Map_Trial20s, forest_hybrid, "forest20", true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb
