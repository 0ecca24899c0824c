// Google Benchmark micro-benchmarks of the hot paths: control evaluation, one integration
// step, one whole trial. Run: build/bench/hb_micro (add --benchmark_filter=... to select).
#include <benchmark/benchmark.h>

#include "core/integrator.hpp"
#include "experiment/trial.hpp"

namespace hb {
namespace {

Vec v2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

Problem example(const char* kind) {
  ControllerSpec spec;
  spec.kind = kind;
  return makeExample51(spec);
}

// kappa_c(y, q) together with the two set functions the simulator evaluates at each step.
void BM_Example51_ControlEvaluation(benchmark::State& state, const char* kind) {
  const Problem p = example(kind);
  Vec u(2);
  Vec y = v2(0.3, 0.7);
  for (auto _ : state) {
    p.controller->control(y, 0, u);
    const double c = p.controller->flowSetValue(y, 0);
    const double d = p.controller->jumpSetValue(y, 0);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(c + d);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Example51_ControlEvaluation, hybrid, "hybrid");
BENCHMARK_CAPTURE(BM_Example51_ControlEvaluation, switching, "switching");

void BM_Example51_Rk4Step(benchmark::State& state) {
  const Problem p = example("hybrid");
  const Vec e = v2(1e-3, -1e-3);
  const FlowField f(*p.system, 0, e);
  const Integrator rk4(IntegratorSettings{});
  Vec x = v2(0.3, 0.7), xNew(2);
  for (auto _ : state) {
    rk4.step(f, x, 0.01, xNew);
    benchmark::DoNotOptimize(xNew);
  }
}
BENCHMARK(BM_Example51_Rk4Step);

void BM_Example51_DormandPrinceStep(benchmark::State& state) {
  const Problem p = example("hybrid");
  const Vec e = v2(1e-3, -1e-3);
  const FlowField f(*p.system, 0, e);
  IntegratorSettings s;
  s.kind = IntegratorKind::kDormandPrince;
  const Integrator dp(s);
  Vec x = v2(0.3, 0.7), xNew(2);
  for (auto _ : state) {
    dp.step(f, x, 0.01, xNew);
    benchmark::DoNotOptimize(xNew);
  }
}
BENCHMARK(BM_Example51_DormandPrinceStep);

// A whole 20 s trial of Example 5.1 (noise held 0.01 s), arc not recorded. The goal set is left
// out so that every trial lasts the full 20 s.
void BM_Example51_Trial20s(benchmark::State& state, const char* kind, const char* noise,
                           IntegratorKind integrator) {
  const Problem p = example(kind);
  NoiseSpec n;
  n.kind = noise;
  n.eps = 1e-3;
  n.tau = 0.01;
  SimulationOptions o;
  o.horizon = 20.0;
  o.recordArc = false;
  o.integrator.kind = integrator;
  const Simulator sim(o);
  const Vec x0 = v2(0.0005, 1.0);
  long steps = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto model = makeNoise(n, NoiseContext{p.boundary, x0, {}, {}});
    const SimulationResult r = sim.run(*p.system, *model, x0, 0, {}, ++seed);
    steps += r.stats.steps;
    benchmark::DoNotOptimize(r.x);
  }
  state.counters["steps/trial"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_Example51_Trial20s, hybrid_uniform_rk4, "hybrid", "uniform",
                  IntegratorKind::kRK4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Example51_Trial20s, hybrid_uniform_dopri5, "hybrid", "uniform",
                  IntegratorKind::kDormandPrince)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Example51_Trial20s, hybrid_modeaware_rk4, "hybrid", "mode-aware",
                  IntegratorKind::kRK4)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Example51_Trial20s, switching_separatrix_rk4, "switching", "separatrix",
                  IntegratorKind::kRK4)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hb

BENCHMARK_MAIN();
