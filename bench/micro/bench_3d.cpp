// 3-D workspaces against the plane: the FCL distance query, one control evaluation (u, h_C,
// h_D) near the first saddle, and a whole 20 s trial (uniform noise 1e-3 held 0.01 s) on the
// shipped 3-D sphere forest, each beside its 2-D counterpart on forest20 measured in the same
// run (BM_ObstacleQuery_Forest20, BM_Map_ControlEvaluation/forest_*, BM_Map_Trial20s/
// forest_hybrid): `hb_micro --benchmark_filter=Forest` prints both.
#include <benchmark/benchmark.h>

#include "bench/micro/bench_trial_spec.hpp"
#include "construction/map_fields.hpp"
#include "core/rng.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

namespace hb {
namespace {

struct Forest3d {
  EnvironmentSpec env;
  MapFields fields;
  Problem single, hybrid;
};

const Forest3d& forest() {
  static const Forest3d f = [] {
    Forest3d out;
    out.env =
        loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/sphere_forest_3d.yaml");
    out.fields = buildMapFields(out.env);
    ControllerSpec s;
    s.kind = "single-barrier";
    out.single = makeMapProblem(out.env, out.fields, s);
    s.kind = "hybrid";
    out.hybrid = makeMapProblem(out.env, out.fields, s);
    return out;
  }();
  return f;
}

// Inside the barrier support behind the first saddle's obstacle, off the stable curve: the
// expensive case, as bench_maps.cpp's nearSaddle.
Vec nearSaddle(const Problem& p) {
  const auto& s = p.saddles.front();
  return s.saddle + 0.05 * Vec(s.unstable.col(0));
}

void BM_Forest3d_DistanceQuery(benchmark::State& state) {
  const Forest3d& f = forest();
  Rng rng(7);
  std::vector<Eigen::Vector3d> xs(1024);
  for (auto& x : xs)
    for (int i = 0; i < 3; ++i) x[i] = rng.uniform(f.env.boundsLo[i], f.env.boundsHi[i]);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.fields.obstacles->clearance(xs[k++ & 1023]));
}
BENCHMARK(BM_Forest3d_DistanceQuery);

void BM_Forest3d_ControlEvaluation(benchmark::State& state, bool hybrid) {
  const Problem& p = hybrid ? forest().hybrid : forest().single;
  Vec y = nearSaddle(p), u(3);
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
BENCHMARK_CAPTURE(BM_Forest3d_ControlEvaluation, single, false);
BENCHMARK_CAPTURE(BM_Forest3d_ControlEvaluation, hybrid, true);

void BM_Forest3d_Trial20s(benchmark::State& state, bool hybrid) {
  const Problem& p = hybrid ? forest().hybrid : forest().single;
  TrialSpec t = bench::twentySecondTrial(nearSaddle(p));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    t.seed = ++seed;
    const TrialResult r = runTrial(p, t);
    benchmark::DoNotOptimize(r.sim.x);
  }
}
BENCHMARK_CAPTURE(BM_Forest3d_Trial20s, single, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Forest3d_Trial20s, hybrid, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb
