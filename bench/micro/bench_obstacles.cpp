// Per-query cost of ObstacleField (FCL broadphase + exact 2-D post-processing) on the paper's
// map (Example 5.2: one disk at (1, 0), radius 1/(20 sqrt 2)), a 20-disk forest and polygons,
// with the brute-force loop and the closed form on the forest for comparison. Query points cycle
// through a fixed pseudo-random set around the obstacles. Run:
//   build/bench/hb_micro --benchmark_filter=Obstacle
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "environments/obstacle_field.hpp"
#include "tests/planar_closed_forms.hpp"

namespace hb {
namespace {

ObstacleSpec disk(Point2 c, double r) {
  ObstacleSpec s;
  s.kind = ObstacleKind::kCircle;
  s.center = c;
  s.radius = r;
  return s;
}

ObstacleSpec polygonSpec(std::vector<Point2> v) {
  ObstacleSpec s;
  s.kind = ObstacleKind::kPolygon;
  s.vertices = v;
  s.convexParts = {v};
  return s;
}

std::vector<Point2> samplePoints(Point2 lo, Point2 hi, int n = 1024) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::vector<Point2> pts(n);
  for (Point2& p : pts) p = Point2(ux(rng), uy(rng));
  return pts;
}

ObstacleField paperMap() {
  return ObstacleField({disk({1, 0}, 1.0 / (20 * std::sqrt(2.0)))}, 0.0);
}

ObstacleField forest20() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5, 5), ur(0.1, 0.4);
  std::vector<ObstacleSpec> specs;
  for (int i = 0; i < 20; ++i) specs.push_back(disk({u(rng), u(rng)}, ur(rng)));
  return ObstacleField(std::move(specs), 0.05);
}

ObstacleField lShape() {
  return ObstacleField({polygonSpec({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})}, 0.0);
}

// A 40 m box minus a 60-degree wedge with apex (1, 0): a region complement, 7 edges.
ObstacleField wedgeComplement() {
  const double y = 19.0 * std::tan(3.14159265358979323846 / 6);
  return ObstacleField(
      {polygonSpec({{-20, -20}, {20, -20}, {20, -y}, {1, 0}, {20, y}, {20, 20}, {-20, 20}})}, 0.0);
}

enum class Path { kQuery, kBruteForce, kClosedForm };

template <typename MakeField>
void runQueries(benchmark::State& state, MakeField make, Point2 lo, Point2 hi, Path path) {
  const ObstacleField field = make();
  const std::vector<Point2> pts = samplePoints(lo, hi);
  std::size_t i = 0;
  for (auto _ : state) {
    const Point2& x = pts[i++ & (pts.size() - 1)];
    switch (path) {
      case Path::kQuery:
        benchmark::DoNotOptimize(field.query(x));
        break;
      case Path::kBruteForce:
        benchmark::DoNotOptimize(field.queryBruteForce(x));
        break;
      case Path::kClosedForm:
        benchmark::DoNotOptimize(hb::testing::closedForm(field, x));
        break;
    }
  }
}

void BM_ObstacleQuery_PaperDisk(benchmark::State& state) {
  runQueries(state, paperMap, {-0.5, -1}, {3, 1}, Path::kQuery);
}
BENCHMARK(BM_ObstacleQuery_PaperDisk);

void BM_ObstacleQuery_Forest20(benchmark::State& state) {
  runQueries(state, forest20, {-6, -6}, {6, 6}, Path::kQuery);
}
BENCHMARK(BM_ObstacleQuery_Forest20);

void BM_ObstacleBruteForce_Forest20(benchmark::State& state) {
  runQueries(state, forest20, {-6, -6}, {6, 6}, Path::kBruteForce);
}
BENCHMARK(BM_ObstacleBruteForce_Forest20);

void BM_ObstacleClosedForm_Forest20(benchmark::State& state) {
  runQueries(state, forest20, {-6, -6}, {6, 6}, Path::kClosedForm);
}
BENCHMARK(BM_ObstacleClosedForm_Forest20);

void BM_ObstacleQuery_PolygonL(benchmark::State& state) {
  runQueries(state, lShape, {-1, -1}, {3, 3}, Path::kQuery);
}
BENCHMARK(BM_ObstacleQuery_PolygonL);

void BM_ObstacleQuery_PolygonWedgeComplement40m(benchmark::State& state) {
  runQueries(state, wedgeComplement, {-25, -25}, {25, 25}, Path::kQuery);
}
BENCHMARK(BM_ObstacleQuery_PolygonWedgeComplement40m);

}  // namespace
}  // namespace hb
