// meetingSupportPairs (environments/support_pairs.hpp): the bounding-box pre-selection changes
// nothing. On random maps of circles, boxes and polygons it finds exactly the pairs, and the
// bit-identical gaps, of the plain O(n^2) method it replaced (every pair, every boundary
// sample of the first obstacle queried against a field of the second alone); and it stops at
// maxPairs on a pile of overlapping obstacles.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "environments/obstacle_field.hpp"
#include "environments/support_pairs.hpp"
#include "tests/sanitizer_build.hpp"

namespace hb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The replaced method, as it was in bench/cli/env_problem.cpp.
std::vector<Point2> ring(const ObstacleSpec& o, double step) {
  std::vector<Point2> out;
  if (o.kind == ObstacleKind::kCircle) {
    const int n = std::max(64, static_cast<int>(2 * M_PI * o.radius / step));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      out.push_back(o.center + o.radius * Point2(std::cos(a), std::sin(a)));
    }
    return out;
  }
  std::vector<Point2> corners = o.vertices;
  if (o.kind == ObstacleKind::kBox) {
    const Eigen::Rotation2Dd r(o.angle);
    corners.clear();
    for (const Point2& s : {Point2(1, 1), Point2(-1, 1), Point2(-1, -1), Point2(1, -1)})
      corners.push_back(o.center + r * s.cwiseProduct(o.halfExtents));
  }
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Point2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const int n = std::max(1, static_cast<int>((b - a).norm() / step));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

std::vector<SupportMeeting> bruteForce(const EnvironmentSpec& env, double width) {
  std::vector<SupportMeeting> out;
  const std::size_t n = env.obstacles.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<Point2> samples = ring(env.obstacles[i], width / 50);
    for (std::size_t j = i + 1; j < n; ++j) {
      const ObstacleField other({env.obstacles[j]}, env.vehicleRadius);
      double gap = std::numeric_limits<double>::infinity();
      for (const Point2& p : samples) gap = std::min(gap, other.query(p).distance);
      gap -= env.vehicleRadius;
      if (gap >= 2 * width) continue;
      out.push_back({static_cast<int>(i), static_cast<int>(j), gap});
    }
  }
  return out;
}

EnvironmentSpec randomMap(std::uint64_t seed, int n, double spread) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread), us(0.1, 0.6), ua(-kPi, kPi);
  EnvironmentSpec env;
  for (int i = 0; i < n; ++i) {
    ObstacleSpec o;
    o.name = "o" + std::to_string(i);
    o.center = Point2(u(rng), u(rng));
    switch (i % 3) {
      case 0:
        o.kind = ObstacleKind::kCircle;
        o.radius = us(rng);
        break;
      case 1:
        o.kind = ObstacleKind::kBox;
        o.halfExtents = Point2(us(rng), us(rng));
        o.angle = ua(rng);
        break;
      default:
        o.kind = ObstacleKind::kPolygon;
        o.vertices = {o.center, o.center + Point2(us(rng), 0), o.center + Point2(0.3, us(rng)),
                      o.center + Point2(0.1, 0.2)};
        o.convexParts = {o.vertices};
    }
    env.obstacles.push_back(o);
  }
  return env;
}

void expectSame(const std::vector<SupportMeeting>& a, const std::vector<SupportMeeting>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].first, b[k].first);
    EXPECT_EQ(a[k].second, b[k].second);
    EXPECT_EQ(a[k].gap, b[k].gap);  // bit-identical
  }
}

// Under the sanitizers (tests/sanitizer_build.hpp) on the first random map only (both radii and
// widths): the brute force's O(n^2) FCL queries are the cost, the second map repeats them.
TEST(SupportPairs, SameAsEveryPairOnRandomMaps) {
  testing::noteReducedSweep("random map seed 1 only");
  const std::vector<std::uint64_t> seeds =
      testing::sweepSize<std::vector<std::uint64_t>>({1u, 2u}, {1u});
  for (const std::uint64_t seed : seeds) {
    for (const double r : {0.0, 0.05}) {
      EnvironmentSpec env = randomMap(seed, 60, 6);
      env.vehicleRadius = r;
      for (const double width : {0.2, 0.5}) {
        const std::vector<SupportMeeting> fast = meetingSupportPairs(env, width, 100000);
        EXPECT_FALSE(fast.empty());  // the maps are dense enough to have meeting pairs
        expectSame(fast, bruteForce(env, width));
      }
    }
  }
}

TEST(SupportPairs, StopsAtMaxPairs) {
  // 40 disks on one spot: 780 meeting pairs; the first 5 are returned and `truncated` is set.
  EnvironmentSpec env;
  for (int i = 0; i < 40; ++i) {
    ObstacleSpec o;
    o.name = "d" + std::to_string(i);
    o.center = Point2(0.001 * i, 0);
    o.radius = 0.5;
    env.obstacles.push_back(o);
  }
  bool truncated = false;
  const auto got = meetingSupportPairs(env, 0.5, 5, &truncated);
  EXPECT_TRUE(truncated);
  ASSERT_EQ(got.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(got[static_cast<std::size_t>(k)].first, 0);
    EXPECT_EQ(got[static_cast<std::size_t>(k)].second, k + 1);
    EXPECT_LT(got[static_cast<std::size_t>(k)].gap, 0);  // overlapping
  }
  meetingSupportPairs(env, 0.5, 780, &truncated);
  EXPECT_FALSE(truncated);
}

}  // namespace
}  // namespace hb

namespace hb {
namespace {

// The refined gap (what per-obstacle barrier widths use) is the exact gap of two disks, and of
// a disk and a box, to rounding, and never above the sampled gap.
TEST(SupportPairs, RefinedGapIsTheExactGap) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ur(0.1, 1.0), ug(0.01, 0.9), ua(-kPi, kPi);
  for (int k = 0; k < 50; ++k) {
    ObstacleSpec a, b;
    a.name = "a";
    b.name = "b";
    a.radius = ur(rng);
    b.radius = ur(rng);
    const double gap = ug(rng), angle = ua(rng);
    b.center = (a.radius + b.radius + gap) * Point2(std::cos(angle), std::sin(angle));
    EnvironmentSpec env;
    env.obstacles = {a, b};
    const auto m = meetingSupportPairs(env, 0.5, 10);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_NEAR(m[0].refinedGap, gap, 1e-9);
    EXPECT_LE(m[0].refinedGap, m[0].gap);
    // A disk above an axis-aligned box's top edge.
    ObstacleSpec box;
    box.name = "box";
    box.kind = ObstacleKind::kBox;
    box.halfExtents = Point2(2, 0.5);
    box.center = Point2(0.3 * angle, -a.radius - gap - 0.5);
    env.obstacles = {box, a};
    const auto n = meetingSupportPairs(env, 0.5, 10);
    ASSERT_EQ(n.size(), 1u);
    EXPECT_NEAR(n[0].refinedGap, gap, 1e-9);
  }
}

}  // namespace
}  // namespace hb
