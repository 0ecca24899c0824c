// The reactive baselines' control evaluation u(y): the Rimon-Koditschek navigation function on
// the sphere world sphere_disk (target: under 1 us) at kappa 10 and 1000, and Khatib's
// potential field on paper_ex52 and forest20. Measurements cycle through 1024 fixed pseudo-random
// points of the free space (so no cache or branch pattern is favoured). Run:
//   build/bench/hb_micro --benchmark_filter=Baseline
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "contenders/obstacle_pieces.hpp"
#include "controllers/navigation_function.hpp"
#include "controllers/potential_field.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"

namespace hb {
namespace {

EnvironmentSpec loadMap(const std::string& name) {
  return loadEnvironment(std::string(HB_SOURCE_DIR) + "/environments/maps/" + name + ".yaml");
}

// 1024 points of env's box with positive clearance (and inside its workspace disk, if any).
std::vector<Vec> freePoints(const EnvironmentSpec& env) {
  const ObstacleField field(env.obstacles, env.vehicleRadius);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> ux(env.boundsLo.x(), env.boundsHi.x()),
      uy(env.boundsLo.y(), env.boundsHi.y());
  std::vector<Vec> pts;
  while (pts.size() < 1024) {
    const Point2 p(ux(rng), uy(rng));
    if (field.query(p).distance <= 0) continue;
    if (env.workspaceDisk &&
        (p - env.workspaceDisk->center).norm() >= env.workspaceDisk->radius - env.vehicleRadius)
      continue;
    Vec v(2);
    v << p.x(), p.y();
    pts.push_back(v);
  }
  return pts;
}

void evaluate(benchmark::State& state, const Controller& c, const std::vector<Vec>& pts) {
  Vec u(2);
  std::size_t i = 0;
  for (auto _ : state) {
    c.control(pts[i], 0, u);
    benchmark::DoNotOptimize(u);
    i = (i + 1) & 1023;
  }
}

void BM_Baseline_NavigationFunction(benchmark::State& state, double kappa) {
  static const EnvironmentSpec env = loadMap("sphere_disk");
  static const std::vector<Vec> pts = freePoints(env);
  NavigationFunctionParameters p;
  p.kappa = kappa;
  evaluate(state, *makeNavigationFunction(env, p), pts);
}
BENCHMARK_CAPTURE(BM_Baseline_NavigationFunction, sphere_disk_k10, 10.0);
BENCHMARK_CAPTURE(BM_Baseline_NavigationFunction, sphere_disk_k1000, 1000.0);

void BM_Baseline_PotentialField(benchmark::State& state, const char* map) {
  const EnvironmentSpec env = loadMap(map);
  const std::vector<Vec> pts = freePoints(env);
  Vec target(2);
  target << env.target.x(), env.target.y();
  evaluate(state, *makePotentialField(target, fclObstaclePieces(env), fclObstacleField(env), {}),
           pts);
}
BENCHMARK_CAPTURE(BM_Baseline_PotentialField, paper_ex52, "paper_ex52");
BENCHMARK_CAPTURE(BM_Baseline_PotentialField, forest20, "forest20");

}  // namespace
}  // namespace hb
