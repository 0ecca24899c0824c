// The CBF-QP safety filter's control evaluation (u, h_C, h_D at one measurement) on the paper's
// map and on the 22-disk forest, next to the single barrier's at the same measurement (a point
// 0.05 m off the single barrier's first saddle, inside the barrier support: its expensive case),
// plus the two ways of getting one distance per obstacle from FCL: one ObstacleField per
// obstacle (what the controller uses) or one field with an ObstacleFilter selecting obstacle i.
#include <benchmark/benchmark.h>

#include <map>

#include "bench/micro/bench_points.hpp"
#include "bench/micro/bench_trial_spec.hpp"
#include "contenders/obstacle_pieces.hpp"
#include "controllers/cbf_qp_controller.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

namespace hb {
namespace {

struct CbfBench {
  EnvironmentSpec env;
  Problem single, cbfProblem;
  std::shared_ptr<const CbfQpController> cbf;
  Vec y;
};

const CbfBench& bench(const std::string& name) {
  static std::map<std::string, CbfBench> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  CbfBench b;
  b.env = loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/" + name + ".yaml");
  const MapFields f = buildMapFields(b.env);
  ControllerSpec s;
  s.kind = "single-barrier";
  b.single = makeMapProblem(b.env, f, s);
  Vec goal(2);
  goal << b.env.target.x(), b.env.target.y();
  CbfQpParameters p;
  if (b.env.vehicle.bounded()) p.escapeSpeed = b.env.vehicle.maxSpeed;
  b.cbf =
      std::make_shared<CbfQpController>(goal, fclObstaclePieces(b.env), fclObstacleField(b.env), p);
  b.cbfProblem = b.single;
  b.cbfProblem.controller = b.cbf;
  b.cbfProblem.system = std::make_shared<ClosedLoop>(b.cbfProblem.plant, b.cbf);
  b.y = bench::nearFirstSaddle(f);
  return cache.emplace(name, std::move(b)).first->second;
}

void evaluate(benchmark::State& state, const Controller& c, Vec y) {
  Vec u(2);
  for (auto _ : state) {
    c.control(y, 0, u);
    const double h = c.flowSetValue(y, 0) + c.jumpSetValue(y, 0);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(h);
    y[0] += 1e-12;
  }
}

void BM_Cbf_ControlEvaluation(benchmark::State& state, const char* map) {
  const CbfBench& b = bench(map);
  evaluate(state, *b.cbf, b.y);
  const CbfQpStep s = b.cbf->step(b.y);
  state.counters["fcl_queries"] = s.queried;
  state.counters["active"] = s.activeCount;
}
BENCHMARK_CAPTURE(BM_Cbf_ControlEvaluation, paper_cbf, "paper_ex52");
BENCHMARK_CAPTURE(BM_Cbf_ControlEvaluation, forest_cbf, "forest20");

void BM_Cbf_SingleBarrierEvaluation(benchmark::State& state, const char* map) {
  const CbfBench& b = bench(map);
  evaluate(state, *b.single.controller, b.y);
}
BENCHMARK_CAPTURE(BM_Cbf_SingleBarrierEvaluation, paper_single, "paper_ex52");
BENCHMARK_CAPTURE(BM_Cbf_SingleBarrierEvaluation, forest_single, "forest20");

// The same QP without pruning: every obstacle queried and constrained.
void BM_Cbf_Unpruned(benchmark::State& state, const char* map) {
  const CbfBench& b = bench(map);
  Vec y = b.y;
  for (auto _ : state) {
    const CbfQpStep s = b.cbf->stepUnpruned(y);
    benchmark::DoNotOptimize(s.u);
    y[0] += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Cbf_Unpruned, forest_unpruned, "forest20");

// Every obstacle's distance once: per-obstacle fields against one field with a filter.
void BM_Cbf_AllDistances(benchmark::State& state, bool perObstacle) {
  const CbfBench& b = bench("forest20");
  std::vector<ObstacleField> one;
  for (const ObstacleSpec& o : b.env.obstacles)
    one.emplace_back(std::vector<ObstacleSpec>{o}, b.env.vehicleRadius);
  const ObstacleField all(b.env.obstacles, b.env.vehicleRadius);
  Point2 y(b.y[0], b.y[1]);
  const int n = static_cast<int>(b.env.obstacles.size());
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      if (perObstacle) {
        sum += one[static_cast<std::size_t>(i)].query(y).distance;
      } else {
        ObstacleFilter f;
        f.include = [](int index, const void* ctx) {
          return index == *static_cast<const int*>(ctx);
        };
        f.context = &i;
        sum += all.query(y, f).distance;
      }
    }
    benchmark::DoNotOptimize(sum);
    y.x() += 1e-12;
  }
}
BENCHMARK_CAPTURE(BM_Cbf_AllDistances, forest_per_obstacle_fields, true);
BENCHMARK_CAPTURE(BM_Cbf_AllDistances, forest_filtered_field, false);

// One whole 20 s trial from the bench point with uniform noise 1e-3 held 0.01 s (as
// bench_maps.cpp's BM_Map_Trial20s), CBF-QP against the single barrier.
void BM_Cbf_Trial20s(benchmark::State& state, const char* map, bool cbf) {
  const CbfBench& b = bench(map);
  const Problem& p = cbf ? b.cbfProblem : b.single;
  TrialSpec t = bench::twentySecondTrial(b.y);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    t.seed = ++seed;
    const TrialResult r = runTrial(p, t);
    benchmark::DoNotOptimize(r.sim.x);
  }
}
BENCHMARK_CAPTURE(BM_Cbf_Trial20s, forest_cbf, "forest20", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Cbf_Trial20s, forest_single, "forest20", false)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb
