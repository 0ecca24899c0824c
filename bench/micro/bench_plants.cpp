// The plants: one closed-loop evaluation F(x, q, y) = f(x, realise(kappa(Z(y), q)))
// per plant and realiser on the paper's map, for the single barrier and the hybrid contender, to
// compare with the single integrator's (the realiser's cost on top of the contender's); and a
// whole 20 s unicycle trial (look-ahead realiser) with noise held 0.01 s.
#include <benchmark/benchmark.h>

#include <map>

#include "bench/micro/bench_points.hpp"
#include "bench/micro/bench_trial_spec.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

namespace hb {
namespace {

VehicleSpec plantVehicle(const std::string& plant, const std::string& realiser) {
  VehicleSpec v;
  v.plant = plant;
  v.realiser = realiser;
  v.maxSpeed = 2.0;
  if (plant == "unicycle") v.settings.set("max_turn_rate", 4.0), v.settings.set("look_ahead", 0.05);
  if (plant == "double_integrator") v.settings.set("max_accel", 4.0);
  return v;
}

// The problem of `kind` on paper_ex52 for the vehicle, the contender on the map it sees.
struct PlantProblem {
  Problem problem;
  Vec y;  // bench::nearFirstSaddle of the map the contender sees
};

const PlantProblem& plantProblem(const std::string& plant, const std::string& realiser,
                                 const std::string& kind) {
  static std::map<std::string, PlantProblem> cache;
  const std::string key = plant + "/" + realiser + "/" + kind;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const EnvironmentSpec env =
      loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/paper_ex52.yaml");
  const VehicleSpec v = plantVehicle(plant, realiser);
  ControllerSpec s;
  s.kind = kind;
  const MapFields f = buildMapFields(contenderMap(env, v));
  return cache.emplace(key, PlantProblem{makeMapProblem(env, f, s, v), bench::nearFirstSaddle(f)})
      .first->second;
}

// The plant state whose decision point is 5 cm off the first saddle along its unstable
// direction (inside the barrier's support: the expensive case, as in bench_maps.cpp).
Vec nearSaddleState(const PlantProblem& p) {
  return p.problem.startState(p.y);
}

void BM_Plant_FlowMap(benchmark::State& state, const char* plant, const char* realiser,
                      const char* kind) {
  const PlantProblem& pp = plantProblem(plant, realiser, kind);
  const Problem& p = pp.problem;
  Vec x = nearSaddleState(pp), xdot(x.size());
  const int q = p.controller->initialMode(x);
  for (auto _ : state) {
    p.system->flowMap(x, q, x, xdot);
    benchmark::DoNotOptimize(xdot);
    x[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Plant_FlowMap, single_integrator_single, "single_integrator", "",
                  "single-barrier");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, unicycle_look_ahead_single, "unicycle", "look_ahead",
                  "single-barrier");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, unicycle_heading_single, "unicycle", "heading",
                  "single-barrier");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, double_integrator_single, "double_integrator", "",
                  "single-barrier");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, single_integrator_hybrid, "single_integrator", "", "hybrid");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, unicycle_look_ahead_hybrid, "unicycle", "look_ahead", "hybrid");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, unicycle_heading_hybrid, "unicycle", "heading", "hybrid");
BENCHMARK_CAPTURE(BM_Plant_FlowMap, double_integrator_hybrid, "double_integrator", "", "hybrid");

void BM_Plant_Trial20s(benchmark::State& state, const char* kind) {
  const PlantProblem& pp = plantProblem("unicycle", "look_ahead", kind);
  const Problem& p = pp.problem;
  TrialSpec t = bench::twentySecondTrial(nearSaddleState(pp));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    t.seed = ++seed;
    const TrialResult r = runTrial(p, t);
    benchmark::DoNotOptimize(r.sim.x);
  }
}
BENCHMARK_CAPTURE(BM_Plant_Trial20s, unicycle_look_ahead_single, "single-barrier")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plant_Trial20s, unicycle_look_ahead_hybrid, "hybrid")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb
