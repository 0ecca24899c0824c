// The second hybrid design (controllers/avoidance_hybrid_controller.hpp): one control evaluation
// (u, h_C, h_D at one measurement) on the paper's map and the sphere world, next to the single
// barrier's on the same maps and at the same points (near the first saddle, inside the
// avoidance annulus: the case that pays for the FCL query's near-field work).
#include <benchmark/benchmark.h>

#include <map>

#include "bench/micro/bench_points.hpp"
#include "controllers/avoidance_hybrid_controller.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"

namespace hb {
namespace {

struct Pair {
  std::shared_ptr<const Controller> single, hybrid2;
  Vec y;  // a measurement 0.05 m off the first saddle towards its unstable direction
};

const Pair& pair(const std::string& name) {
  static std::map<std::string, Pair> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const EnvironmentSpec env =
      loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/" + name + ".yaml");
  const MapFields f = buildMapFields(env);
  ControllerSpec s;
  s.kind = "single-barrier";
  Problem single = makeMapProblem(env, f, s);
  Pair p;
  p.single = single.controller;
  p.hybrid2 = makeAvoidanceHybrid(env, {});
  p.y = bench::nearFirstSaddle(f);
  return cache.emplace(name, std::move(p)).first->second;
}

void BM_Hybrid2_ControlEvaluation(benchmark::State& state, const char* map, bool hybrid2) {
  const Pair& p = pair(map);
  const Controller& c = hybrid2 ? *p.hybrid2 : *p.single;
  Vec y = p.y, u(2);
  // In avoidance mode (1) for the hybrid design: the costlier law and both set values.
  const int q = hybrid2 ? 1 : 0;
  for (auto _ : state) {
    c.control(y, q, u);
    const double h = c.flowSetValue(y, q) + c.jumpSetValue(y, q);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(h);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Hybrid2_ControlEvaluation, paper_single, "paper_ex52", false);
BENCHMARK_CAPTURE(BM_Hybrid2_ControlEvaluation, paper_hybrid2, "paper_ex52", true);
BENCHMARK_CAPTURE(BM_Hybrid2_ControlEvaluation, sphere_single, "sphere_world", false);
BENCHMARK_CAPTURE(BM_Hybrid2_ControlEvaluation, sphere_hybrid2, "sphere_world", true);

// u alone, as an integrator stage inside a step costs it.
void BM_Hybrid2_Control(benchmark::State& state, const char* map, bool hybrid2) {
  const Pair& p = pair(map);
  const Controller& c = hybrid2 ? *p.hybrid2 : *p.single;
  Vec y = p.y, u(2);
  const int q = hybrid2 ? 1 : 0;
  for (auto _ : state) {
    c.control(y, q, u);
    benchmark::DoNotOptimize(u);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Hybrid2_Control, paper_single, "paper_ex52", false);
BENCHMARK_CAPTURE(BM_Hybrid2_Control, paper_hybrid2, "paper_ex52", true);
BENCHMARK_CAPTURE(BM_Hybrid2_Control, sphere_single, "sphere_world", false);
BENCHMARK_CAPTURE(BM_Hybrid2_Control, sphere_hybrid2, "sphere_world", true);

}  // namespace
}  // namespace hb
