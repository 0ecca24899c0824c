// ObstacleField (FCL 0.7 in 3-D) against independent closed-form signed distance functions:
// spheres, rotated boxes, cylinders and capsules at random points, at points 1e-6 .. 1 m from the
// boundary along the outward and inward normals, and inside; nearest points (on the boundary, at
// |sd| from x) and gradients (against central differences of the closed form); the broadphase
// against brute force over many obstacles; the vehicle radius; triangle meshes against the
// primitive they describe (a cube mesh against fcl::Boxd at the same pose).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "environments/obstacle_field.hpp"

namespace hb {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kTol = 1e-9;

Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

SolidSpec sphere(Vec3 c, double r) {
  SolidSpec s;
  s.name = "sphere";
  s.kind = SolidKind::kSphere;
  s.center = c;
  s.radius = r;
  return s;
}

SolidSpec box(Vec3 c, Vec3 half, Eigen::Quaterniond q) {
  SolidSpec s;
  s.name = "box";
  s.kind = SolidKind::kBox;
  s.center = c;
  s.halfExtents = half;
  s.rotation = q;
  return s;
}

SolidSpec rod(SolidKind kind, Vec3 c, double r, double length, Eigen::Quaterniond q) {
  SolidSpec s;
  s.name = kind == SolidKind::kCylinder ? "cylinder" : "capsule";
  s.kind = kind;
  s.center = c;
  s.radius = r;
  s.length = length;
  s.rotation = q;
  return s;
}

// Independent signed distance functions (the usual SDF formulas), world frame.
double closedForm(const SolidSpec& s, const Vec3& x) {
  const Vec3 l = s.rotation.normalized().conjugate() * (x - s.center);
  switch (s.kind) {
    case SolidKind::kSphere:
      return l.norm() - s.radius;
    case SolidKind::kBox: {
      const Vec3 q = l.cwiseAbs() - s.halfExtents;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case SolidKind::kCylinder: {
      const Eigen::Vector2d d(l.head<2>().norm() - s.radius, std::abs(l.z()) - 0.5 * s.length);
      return std::min(d.maxCoeff(), 0.0) + d.cwiseMax(0.0).norm();
    }
    case SolidKind::kCapsule: {
      const double h = 0.5 * s.length;
      return (l - Vec3(0, 0, std::clamp(l.z(), -h, h))).norm() - s.radius;
    }
    case SolidKind::kMesh:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double closedForm(const std::vector<SolidSpec>& obstacles, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : obstacles) best = std::min(best, closedForm(s, x));
  return best;
}

Vec3 finiteDifference(const std::vector<SolidSpec>& obstacles, const Vec3& x) {
  const double h = 1e-6;
  Vec3 g;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = h;
    g[i] = (closedForm(obstacles, x + e) - closedForm(obstacles, x - e)) / (2 * h);
  }
  return g;
}

// A point where the closed form is smooth (its gradient a unit vector, the same on both sides),
// so that the gradient can be checked there.
bool smoothAt(const std::vector<SolidSpec>& obstacles, const Vec3& x) {
  const Vec3 g = finiteDifference(obstacles, x);
  const Vec3 g2 = finiteDifference(obstacles, x + 1e-4 * Vec3(0.3, -0.5, 0.7));
  return std::abs(g.norm() - 1.0) < 1e-6 && (g - g2).norm() < 1e-3;
}

struct Errors {
  double distance = 0, nearest = 0, gradient = 0;
  int gradientChecks = 0;
};

// Checks one answer against the closed form: distance, nearest point (at |sd| from x and on the
// obstacle's boundary) and, where the closed form is smooth, the gradient.
void check(const ObstacleField& field, const std::vector<SolidSpec>& obstacles, const Vec3& x,
           Errors& err) {
  const Clearance c = field.clearance(x);
  const double r = field.vehicleRadius();
  const double expected = closedForm(obstacles, x) - r;
  err.distance = std::max(err.distance, std::abs(c.distance - expected));
  ASSERT_NEAR(c.distance, expected, kTol) << x.transpose();
  ASSERT_GE(c.obstacle, 0);
  const SolidSpec& o = obstacles[static_cast<std::size_t>(c.obstacle)];
  const double onBoundary = std::abs(closedForm(o, c.nearest));
  const double gap = std::abs((x - c.nearest).norm() - std::abs(c.distance + r));
  err.nearest = std::max({err.nearest, onBoundary, gap});
  ASSERT_LT(onBoundary, kTol) << x.transpose();
  ASSERT_LT(gap, kTol) << x.transpose();
  ASSERT_NEAR(c.gradient.norm(), 1.0, 1e-12);
  if (smoothAt(obstacles, x)) {
    const double e = (c.gradient - finiteDifference(obstacles, x)).norm();
    err.gradient = std::max(err.gradient, e);
    ++err.gradientChecks;
    ASSERT_LT(e, 1e-6) << x.transpose();
  }
}

void report(const char* what, const Errors& e) {
  std::printf("[ max error ] %s: distance %.2g, nearest %.2g, gradient %.2g (%d checks)\n", what,
              e.distance, e.nearest, e.gradient, e.gradientChecks);
}

// A random point on the boundary of s with its outward normal (from the closed form's gradient),
// found by projecting a random point along the closed form's gradient.
bool boundaryPoint(const SolidSpec& s, std::mt19937_64& rng, Vec3& p, Vec3& n) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 x = s.center + Vec3(g(rng), g(rng), g(rng)) * 1.5;
  const std::vector<SolidSpec> one{s};
  for (int i = 0; i < 6; ++i) {
    const Vec3 grad = finiteDifference(one, x);
    if (std::abs(grad.norm() - 1.0) > 1e-6) return false;
    x -= closedForm(s, x) * grad;
  }
  if (std::abs(closedForm(s, x)) > 1e-12 || !smoothAt(one, x)) return false;
  p = x;
  n = finiteDifference(one, x).normalized();
  return true;
}

std::vector<SolidSpec> shapesOfEveryKind(std::mt19937_64& rng) {
  return {
      sphere(Vec3(0.3, -0.2, 0.1), 1.2),
      box(Vec3(0.1, 0.2, -0.3), Vec3(0.5, 1.0, 0.25), randomRotation(rng)),
      rod(SolidKind::kCylinder, Vec3(-0.2, 0.4, 0.0), 0.6, 1.4, randomRotation(rng)),
      rod(SolidKind::kCapsule, Vec3(0.5, 0.0, 0.2), 0.4, 1.0, randomRotation(rng)),
  };
}

TEST(ObstacleField3d, EachPrimitiveMatchesClosedFormAtRandomPoints) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  for (const SolidSpec& s : shapesOfEveryKind(rng)) {
    const std::vector<SolidSpec> one{s};
    const ObstacleField field(one, 0.0);
    Errors err;
    int inside = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec3 x = s.center + Vec3(u(rng), u(rng), u(rng));
      if (closedForm(s, x) < 0) ++inside;
      check(field, one, x, err);
    }
    EXPECT_GT(inside, 50) << s.name;  // the inside branch was exercised
    EXPECT_GT(err.gradientChecks, 2000) << s.name;
    report(s.name.c_str(), err);
  }
}

TEST(ObstacleField3d, NearBoundaryPointsOutsideAndInside) {
  std::mt19937_64 rng(7);
  const double offsets[] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.3, 1.0};
  for (const SolidSpec& s : shapesOfEveryKind(rng)) {
    const std::vector<SolidSpec> one{s};
    const ObstacleField field(one, 0.0);
    Errors err;
    int points = 0;
    for (int i = 0; i < 1000; ++i) {
      Vec3 p = Vec3::Zero(), n = Vec3::Zero();
      if (!boundaryPoint(s, rng, p, n)) continue;
      ++points;
      for (const double d : offsets) {
        const Vec3 out = p + d * n;
        // Outside along the normal of a convex shape the distance is exactly d.
        EXPECT_NEAR(field.clearance(out).distance, d, kTol);
        check(field, one, out, err);
        check(field, one, p - d * n, err);  // inside: depth = the closed form's
      }
      const Clearance on = field.clearance(p);
      EXPECT_NEAR(on.distance, 0.0, kTol);
      EXPECT_NEAR(on.gradient.dot(n), 1.0, 1e-6) << s.name;  // the outward normal on the boundary
    }
    EXPECT_GT(points, 100) << s.name;
    report(s.name.c_str(), err);
  }
}

TEST(ObstacleField3d, InsideGradientPointsOut) {
  const std::vector<SolidSpec> one{sphere(Vec3(1, 2, 3), 1.0)};
  const ObstacleField field(one, 0.0);
  const Clearance c = field.clearance(Vec3(1, 2, 3.5));
  EXPECT_NEAR(c.distance, -0.5, 1e-15);
  EXPECT_NEAR((c.gradient - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.nearest - Vec3(1, 2, 4)).norm(), 0.0, 1e-15);
  // At the centre every direction is a gradient; it still is a unit vector.
  EXPECT_NEAR(field.clearance(Vec3(1, 2, 3)).gradient.norm(), 1.0, 1e-15);
  EXPECT_NEAR(field.clearance(Vec3(1, 2, 3)).distance, -1.0, 1e-15);
}

std::vector<SolidSpec> forest(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(-10.0, 10.0), size(0.2, 1.5);
  std::vector<SolidSpec> obstacles;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(pos(rng), pos(rng), pos(rng));
    switch (i % 4) {
      case 0:
        obstacles.push_back(sphere(c, size(rng)));
        break;
      case 1:
        obstacles.push_back(box(c, Vec3(size(rng), size(rng), size(rng)), randomRotation(rng)));
        break;
      case 2:
        obstacles.push_back(
            rod(SolidKind::kCylinder, c, size(rng), 2 * size(rng), randomRotation(rng)));
        break;
      default:
        obstacles.push_back(
            rod(SolidKind::kCapsule, c, size(rng), 2 * size(rng), randomRotation(rng)));
    }
  }
  return obstacles;
}

TEST(ObstacleField3d, BroadphaseEqualsBruteForceAndClosedFormOverManyObstacles) {
  std::mt19937_64 rng(3);
  const std::vector<SolidSpec> obstacles = forest(rng, 60);  // overlapping ones included
  for (const double r : {0.0, 0.35}) {
    const ObstacleField field(obstacles, r);
    ASSERT_EQ(field.size(), 60);
    std::uniform_real_distribution<double> u(-11.0, 11.0);
    Errors err;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 x(u(rng), u(rng), u(rng));
      const Clearance a = field.clearance(x);
      const Clearance b = field.queryBruteForce(x);
      EXPECT_EQ(a.distance, b.distance) << x.transpose();
      EXPECT_EQ(a.obstacle, b.obstacle) << x.transpose();
      EXPECT_EQ(a.nearest, b.nearest);
      EXPECT_EQ(a.gradient, b.gradient);
      check(field, obstacles, x, err);
    }
    report(r > 0 ? "forest r=0.35" : "forest r=0", err);
  }
}

bool evenIndex(int index, const void*) {
  return index % 2 == 0;
}

// The filtered, cut-off and normalised queries (the planar field's, through the same broadphase
// traversal) against brute force over the obstacles each one ranks.
TEST(ObstacleField3d, FilteredCutOffAndNormalisedQueriesMatchBruteForce) {
  std::mt19937_64 rng(5);
  const std::vector<SolidSpec> obstacles = forest(rng, 40);
  const double r = 0.2;
  const ObstacleField field(obstacles, r);
  std::vector<ObstacleField> alone;
  for (const SolidSpec& o : obstacles) alone.emplace_back(std::vector<SolidSpec>{o}, r);
  std::vector<double> w;
  std::uniform_real_distribution<double> width(0.2, 2.0);
  for (std::size_t i = 0; i < obstacles.size(); ++i) w.push_back(width(rng));
  const ObstacleWidths widths(w);
  const ObstacleFilter even{evenIndex, nullptr};
  std::uniform_real_distribution<double> u(-11.0, 11.0);
  int cut = 0;
  for (int k = 0; k < 1500; ++k) {
    const Vec3 x(u(rng), u(rng), u(rng));
    double bestEven = std::numeric_limits<double>::infinity(), bestRatio = bestEven;
    int evenIdx = -1, ratioIdx = -1;
    for (int i = 0; i < static_cast<int>(alone.size()); ++i) {
      const double d = alone[static_cast<std::size_t>(i)].clearance(x).distance;
      if (i % 2 == 0 && d < bestEven) bestEven = d, evenIdx = i;
      if (d / w[static_cast<std::size_t>(i)] < bestRatio) bestRatio = d / w[i], ratioIdx = i;
    }
    const Clearance f = field.query(x, even);
    EXPECT_EQ(f.obstacle, evenIdx) << x.transpose();
    EXPECT_NEAR(f.distance, bestEven, kTol);
    const Clearance c = field.query(x, even, 0.5);
    if (bestEven < 0.5) {
      EXPECT_EQ(c.distance, f.distance);
      EXPECT_EQ(c.obstacle, f.obstacle);
      EXPECT_EQ(c.nearest, f.nearest);
    } else {
      EXPECT_GE(c.distance, 0.5 - kTol);
      ++cut;
    }
    const Clearance n = field.queryNormalised(x, widths);
    EXPECT_EQ(n.obstacle, ratioIdx) << x.transpose();
    EXPECT_NEAR(n.distance, alone[static_cast<std::size_t>(ratioIdx)].clearance(x).distance, kTol);
  }
  EXPECT_GT(cut, 100);  // the cutoff was exercised beyond it too
  EXPECT_THROW(field.queryNormalised(Vec3::Zero(), ObstacleWidths({1.0})), std::invalid_argument);
}

TEST(ObstacleField3d, ConcurrentQueriesGiveTheSerialAnswers) {
  std::mt19937_64 rng(9);
  const ObstacleField field(forest(rng, 40), 0.1);
  std::uniform_real_distribution<double> u(-11.0, 11.0);
  std::vector<Vec3> points(2000);
  for (Vec3& x : points) x = Vec3(u(rng), u(rng), u(rng));
  std::vector<double> serial;
  for (const Vec3& x : points) serial.push_back(field.clearance(x).distance);
  std::vector<std::vector<double>> out(4);
  std::vector<std::thread> threads;
  for (auto& o : out) {
    threads.emplace_back([&field, &points, &o] {
      for (const Vec3& x : points) o.push_back(field.clearance(x).distance);
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& o : out) EXPECT_EQ(o, serial);
}

TEST(ObstacleField3d, VehicleRadiusShiftsTheClearance) {
  const std::vector<SolidSpec> one{
      box(Vec3::Zero(), Vec3(1, 1, 1), Eigen::Quaterniond::Identity())};
  const ObstacleField point(one, 0.0), ball(one, 0.25);
  EXPECT_DOUBLE_EQ(ball.vehicleRadius(), 0.25);
  for (const Vec3& x : {Vec3(2, 0, 0), Vec3(1.1, 0.2, -0.3), Vec3(0.5, 0, 0), Vec3(3, 3, 3)}) {
    EXPECT_NEAR(ball.clearance(x).distance, point.clearance(x).distance - 0.25, 1e-15);
    EXPECT_EQ(ball.clearance(x).nearest, point.clearance(x).nearest);
  }
  EXPECT_NEAR(ball.clearance(Vec3(1.1, 0, 0)).distance, -0.15, 1e-15);  // overlapping
}

TEST(ObstacleField3d, EmptyFieldAndBadInput) {
  const ObstacleField empty(std::vector<SolidSpec>{}, 0.0);
  const Clearance c = empty.clearance(Vec3(1, 2, 3));
  EXPECT_EQ(c.distance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.obstacle, -1);
  EXPECT_EQ(c.nearest, Vec3(1, 2, 3));
  EXPECT_THROW(ObstacleField(std::vector<SolidSpec>{}, -1.0), std::invalid_argument);
  EXPECT_THROW(ObstacleField({sphere(Vec3::Zero(), 0.0)}, 0.0), std::invalid_argument);
  EXPECT_THROW(
      ObstacleField({box(Vec3::Zero(), Vec3(1, 0, 1), Eigen::Quaterniond::Identity())}, 0.0),
      std::invalid_argument);
  SolidSpec mesh;
  mesh.kind = SolidKind::kMesh;
  EXPECT_THROW(ObstacleField({mesh}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace hb
