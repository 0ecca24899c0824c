// ObstacleField (FCL-backed clearance) against independent closed forms: every FCL path (circle as
// cylinder, rotated box, convex and non-convex polygon meshes, the broadphase over several
// obstacles) at random points, at points 1e-6 .. 1 m from the boundary along outward and inward
// normals, and exactly on the boundary; vehicle radius 0 and > 0; the gradient against central
// finite differences; the kink where two obstacles are equally near; concurrent queries; and no
// heap allocation per query.
//
// Observed maximum errors (g++ 12 -O3, FCL 0.7.0), against closedForm() or the exact offset s,
// over random, near-boundary (1e-6 .. 1 m) and inside points, r = 0 and r > 0:
//   circle 4.4e-16 (radius 1.5: 1.3e-15), rotated box 4.4e-16, pentagon 3.3e-16, L-shape 2.2e-16,
//   40 m wedge complement 5.2e-15, 20 mixed obstacles 1.3e-15; broadphase vs brute force: bitwise
//   equal; gradient vs central differences (h = 1e-6) 7.4e-10, which is the differences' own
//   rounding error. The tests print their maxima ("[ max error ]" lines).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "environments/obstacle_field.hpp"

// Counts heap allocations of the whole binary (FCL's shared library included) for the
// allocation test.
#include "allocation_counter.hpp"
#include "tests/planar_closed_forms.hpp"

namespace hb {
namespace {

constexpr double kTol = 1e-9;  // metres; FCL's paths here are exact to rounding (see above)
constexpr double kPi = 3.14159265358979323846;

ObstacleSpec circle(Point2 c, double r) {
  ObstacleSpec s;
  s.name = "circle";
  s.kind = ObstacleKind::kCircle;
  s.center = c;
  s.radius = r;
  return s;
}

ObstacleSpec box(Point2 c, Point2 half, double angle) {
  ObstacleSpec s;
  s.name = "box";
  s.kind = ObstacleKind::kBox;
  s.center = c;
  s.halfExtents = half;
  s.angle = angle;
  return s;
}

ObstacleSpec polygon(std::vector<Point2> v) {
  ObstacleSpec s;
  s.name = "polygon";
  s.kind = ObstacleKind::kPolygon;
  s.vertices = v;
  s.convexParts = {v};
  return s;
}

ObstacleSpec pentagon() {
  std::vector<Point2> v;
  for (int i = 0; i < 5; ++i) {
    const double a = 0.3 + 2 * kPi * i / 5;
    v.emplace_back(0.5 + 0.7 * std::cos(a), -0.2 + 0.7 * std::sin(a));
  }
  return polygon(v);
}

// Counter-clockwise L with its reflex vertex at (1, 1).
ObstacleSpec lShape() {
  return polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
}

// A 40 m box [-20, 20]^2 minus a wedge with apex (1, 0) opening towards +x, half angle 30 deg:
// the kind of region complement the hybrid controller's d_q is computed for.
ObstacleSpec wedgeComplement() {
  const double y = 19.0 * std::tan(kPi / 6);
  return polygon({{-20, -20}, {20, -20}, {20, -y}, {1, 0}, {20, y}, {20, 20}, {-20, 20}});
}

// A boundary point away from corners and its outward unit normal.
struct BoundarySample {
  Point2 p, n;
};

BoundarySample sampleBoundary(const ObstacleSpec& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (s.kind) {
    case ObstacleKind::kCircle: {
      const double a = 2 * kPi * u(rng);
      const Point2 n(std::cos(a), std::sin(a));
      return {s.center + s.radius * n, n};
    }
    case ObstacleKind::kBox: {
      const int face = static_cast<int>(4 * u(rng)) % 4;
      const int axis = face % 2;
      const double sign = face < 2 ? 1.0 : -1.0;
      Point2 local, n = Point2::Zero();
      local[axis] = sign * s.halfExtents[axis];
      local[1 - axis] = (1.8 * u(rng) - 0.9) * s.halfExtents[1 - axis];
      n[axis] = sign;
      const Eigen::Rotation2Dd rot(s.angle);
      return {s.center + rot * local, rot * n};
    }
    case ObstacleKind::kPolygon: {
      const auto& v = s.vertices;
      const std::size_t i = static_cast<std::size_t>(u(rng) * v.size()) % v.size();
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      const double t = 0.05 + 0.9 * u(rng);
      const Point2 e = (b - a).normalized();
      return {a + t * (b - a), Point2(e.y(), -e.x())};  // CCW: outward is to the right
    }
  }
  return {};
}

// Checks one answer for internal consistency and against closedForm; returns |error|.
double checkPoint(const ObstacleField& f, const Point2& x) {
  const ClearanceQuery q = f.planarQuery(x);
  const ClearanceQuery b = f.planarQueryBruteForce(x);
  const double closed = hb::testing::closedForm(f, x);
  const double err = std::abs(q.distance - closed);
  EXPECT_NEAR(q.distance, closed, kTol) << x.transpose();
  EXPECT_NEAR(b.distance, closed, kTol) << x.transpose();
  EXPECT_GE(q.obstacle, 0);
  EXPECT_NEAR(q.gradient.norm(), 1.0, 1e-12) << x.transpose();
  // The nearest point is |sd| away, and the gradient points from it (outside) or to it (inside).
  const double sd = q.distance + f.vehicleRadius();
  EXPECT_NEAR((x - q.nearest).norm(), std::abs(sd), kTol) << x.transpose();
  if (std::abs(sd) > 1e-6) {
    const Point2 expected = (sd > 0 ? 1.0 : -1.0) * (x - q.nearest) / std::abs(sd);
    EXPECT_LT((q.gradient - expected).norm(), 1e-6) << x.transpose();
  }
  return err;
}

double checkRandomPoints(const ObstacleField& f, Point2 lo, Point2 hi, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  double maxErr = 0;
  for (int i = 0; i < n; ++i) maxErr = std::max(maxErr, checkPoint(f, Point2(ux(rng), uy(rng))));
  return maxErr;
}

// Points s = 1e-6 .. 1 (log-uniform) along the outward normal of random boundary points: the
// clearance must be s - r (exact for convex shapes; `exactOffset` = false checks only against
// closedForm), and at -s inside (for s below `maxDepth`), -s - r.
double checkNearBoundary(const ObstacleField& f, const ObstacleSpec& s, bool exactOffset,
                         double maxDepth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> logS(-6.0, 0.0);
  const double r = f.vehicleRadius();
  double maxErr = 0;
  for (int i = 0; i < 2000; ++i) {
    const BoundarySample b = sampleBoundary(s, rng);
    const double off = std::pow(10.0, logS(rng));
    const Point2 out = b.p + off * b.n;
    maxErr = std::max(maxErr, checkPoint(f, out));
    const ClearanceQuery q = f.planarQuery(out);
    if (exactOffset || off < 1e-3) {
      EXPECT_NEAR(q.distance, off - r, kTol) << out.transpose();
      maxErr = std::max(maxErr, std::abs(q.distance - (off - r)));
      EXPECT_LT((q.gradient - b.n).norm(), 1e-6) << out.transpose();
    }
    if (off < maxDepth) {
      const Point2 in = b.p - off * b.n;
      maxErr = std::max(maxErr, checkPoint(f, in));
      const ClearanceQuery qi = f.planarQuery(in);
      EXPECT_NEAR(qi.distance, -off - r, kTol) << in.transpose();  // sign and depth
      maxErr = std::max(maxErr, std::abs(qi.distance - (-off - r)));
      EXPECT_LT((qi.gradient - b.n).norm(), 1e-6) << in.transpose();  // outward inside too
    }
  }
  return maxErr;
}

// The whole battery for one obstacle, for r = 0 and r = 0.05.
void checkSingle(const ObstacleSpec& s, Point2 lo, Point2 hi, bool convex, double maxDepth,
                 const char* label) {
  for (double r : {0.0, 0.05}) {
    const ObstacleField f({s}, r);
    const double e1 = checkRandomPoints(f, lo, hi, 3000, 11);
    const double e2 = checkNearBoundary(f, s, convex, maxDepth, 12);
    std::printf("[ max error ] %s r=%.2f random %.3g near-boundary %.3g\n", label, r, e1, e2);
  }
}

TEST(ObstacleDistance, CircleMatchesClosedForm) {
  checkSingle(circle({1.0, 0.0}, 1.0 / (20 * std::sqrt(2.0))), {-0.5, -1.5}, {2.5, 1.5}, true, 0.03,
              "circle");
  checkSingle(circle({-3.0, 2.0}, 1.5), {-6, -2}, {0, 5}, true, 1.0, "big circle");
}

TEST(ObstacleDistance, RotatedBoxMatchesClosedForm) {
  // Inward depth checks stop at 0.02: samples are up to 0.1 * 0.25 from the next face.
  checkSingle(box({0.3, -0.4}, {0.8, 0.25}, 0.7), {-1.5, -2}, {2, 1.5}, true, 0.02, "box");
}

TEST(ObstacleDistance, ConvexPolygonMatchesClosedForm) {
  // Samples are >= 0.04 from a vertex: deeper inward points may be nearer the next edge.
  checkSingle(pentagon(), {-1, -1.5}, {2, 1.2}, true, 0.03, "pentagon");
}

TEST(ObstacleDistance, NonConvexPolygonMatchesClosedForm) {
  checkSingle(lShape(), {-1, -1}, {3, 3}, false, 0.04, "L-shape");
}

TEST(ObstacleDistance, LargePolygonIsExact) {
  // 40 m wide, near-boundary offsets down to 1e-6 m: errors stay at rounding of the coordinates
  // (~1e-14), because the 2-D distance is recomputed from FCL's nearest point.
  checkSingle(wedgeComplement(), {-25, -25}, {25, 25}, false, 0.04, "40 m wedge complement");
}

TEST(ObstacleDistance, PointsExactlyOnTheBoundary) {
  // Vertices and edge midpoints: FCL's contact path (which leaves the mesh distance
  // uninitialised) must never be taken.
  for (const ObstacleSpec& s : {pentagon(), lShape(), wedgeComplement()}) {
    const ObstacleField f({s}, 0.0);
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
      const Point2 a = s.vertices[i], b = s.vertices[(i + 1) % s.vertices.size()];
      for (const Point2& x : {a, Point2(0.5 * (a + b))}) {
        const ClearanceQuery q = f.planarQuery(x);
        EXPECT_NEAR(q.distance, 0.0, 1e-12) << x.transpose();
        EXPECT_NEAR(q.gradient.norm(), 1.0, 1e-12);
        EXPECT_LT((q.nearest - x).norm(), 1e-12);
      }
    }
  }
  const ObstacleField c({circle({1, 0}, 0.5), box({-2, 0}, {0.5, 0.25}, 0.3)}, 0.0);
  for (const Point2& x : {Point2(1.5, 0), Point2(1, -0.5),
                          Point2(Point2(-2, 0) + Eigen::Rotation2Dd(0.3) * Point2(0.5, 0.25))}) {
    const ClearanceQuery q = c.planarQuery(x);
    EXPECT_NEAR(q.distance, 0.0, 1e-12) << x.transpose();
    EXPECT_NEAR(q.gradient.norm(), 1.0, 1e-12);
  }
}

TEST(ObstacleDistance, VehicleRadiusShiftsTheClearance) {
  const std::vector<ObstacleSpec> specs = {circle({1, 0}, 0.1), box({-1, 1}, {0.3, 0.1}, -0.4),
                                           lShape()};
  const ObstacleField point(specs, 0.0), disk(specs, 0.25);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2, 3);
  for (int i = 0; i < 2000; ++i) {
    const Point2 x(u(rng), u(rng));
    const ClearanceQuery a = point.planarQuery(x), b = disk.planarQuery(x);
    EXPECT_DOUBLE_EQ(b.distance, a.distance - 0.25);
    EXPECT_EQ(a.obstacle, b.obstacle);
    EXPECT_EQ(a.nearest, b.nearest);
    EXPECT_EQ(a.gradient, b.gradient);
  }
}

std::vector<ObstacleSpec> mixedMap() {
  std::vector<ObstacleSpec> specs = {
      circle({1, 0}, 1.0 / (20 * std::sqrt(2.0))),
      circle({2.0, 1.5}, 0.4),
      box({-1.0, -1.0}, {0.5, 0.2}, 0.3),
      box({-0.8, -0.9}, {0.2, 0.6}, -0.2),  // overlaps the box
      pentagon(),
      polygon({{3, -3}, {5, -3}, {5, -2}, {4, -2}, {4, -1}, {3, -1}})};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-6, 6), ur(0.05, 0.4);
  for (int i = 0; i < 14; ++i) specs.push_back(circle({u(rng), u(rng)}, ur(rng)));
  return specs;
}

// One field for both dimensions: on a planar map the Vec queries (what barriers and hazard sets
// read through DistanceField) are the planar table's answers exactly, filters and cutoffs and
// normalised ranking included; the planar-only queries refuse a 3-D field.
TEST(ObstacleDistance, VecQueriesAreThePlanarTablesAnswers) {
  const ObstacleField f(mixedMap(), 0.1);
  EXPECT_EQ(f.dimension(), 2);
  EXPECT_TRUE(f.solids().empty());
  std::vector<double> w(static_cast<std::size_t>(f.size()));
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.2 + 0.1 * static_cast<double>(i % 3);
  const ObstacleWidths widths(w);
  const auto odd = [](int i, const void*) { return i % 2 == 1; };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-7, 7);
  for (int i = 0; i < 2000; ++i) {
    const Point2 p(u(rng), u(rng));
    const Vec x = p;
    const auto same = [&](const Clearance& a, const ClearanceQuery& b) {
      EXPECT_EQ(a.distance, b.distance) << p.transpose();
      EXPECT_EQ(a.obstacle, b.obstacle) << p.transpose();
      ASSERT_EQ(a.nearest.size(), 2);
      EXPECT_EQ(Point2(a.nearest[0], a.nearest[1]), b.nearest) << p.transpose();
      EXPECT_EQ(Point2(a.gradient[0], a.gradient[1]), b.gradient) << p.transpose();
    };
    same(f.clearance(x), f.planarQuery(p));
    same(f.clearanceBelow(x, 0.3), f.planarQuery(p, {}, 0.3));
    same(f.query(x, ObstacleFilter{odd, nullptr}), f.planarQuery(p, ObstacleFilter{odd, nullptr}));
    same(f.queryNormalised(x, widths), f.planarQueryNormalised(p, widths));
    same(f.queryBruteForce(x), f.planarQueryBruteForce(p));
  }
  EXPECT_THROW(f.queryNormalised(Vec(Point2(0, 0)), ObstacleWidths(std::vector<double>{1.0})),
               std::invalid_argument);

  SolidSpec ball;
  ball.name = "ball";
  ball.kind = SolidKind::kSphere;
  ball.center = Eigen::Vector3d(0, 0, 0);
  ball.radius = 1.0;
  const ObstacleField space(std::vector<SolidSpec>{ball}, 0.0);
  EXPECT_EQ(space.dimension(), 3);
  EXPECT_TRUE(space.obstacles().empty());
  EXPECT_EQ(space.solids().size(), 1u);
  EXPECT_THROW(space.planarQuery(Point2(2, 0)), std::logic_error);
  EXPECT_DOUBLE_EQ(space.clearance(Vec(Eigen::Vector3d(2, 0, 0))).distance, 1.0);
}

TEST(ObstacleDistance, BroadphaseMatchesBruteForceAndClosedForm) {
  for (double r : {0.0, 0.1}) {
    const ObstacleField f(mixedMap(), r);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-7, 7);
    double maxErr = 0;
    for (int i = 0; i < 20000; ++i) {
      const Point2 x(u(rng), u(rng));
      const ClearanceQuery q = f.planarQuery(x), b = f.planarQueryBruteForce(x);
      EXPECT_EQ(q.distance, b.distance) << x.transpose();
      EXPECT_EQ(q.obstacle, b.obstacle) << x.transpose();
      maxErr = std::max(maxErr, std::abs(q.distance - hb::testing::closedForm(f, x)));
    }
    // Near-boundary and inside points of every obstacle, overlapping ones included.
    for (const ObstacleSpec& s : f.obstacles()) {
      for (int i = 0; i < 300; ++i) {
        const BoundarySample bs = sampleBoundary(s, rng);
        const double off = std::pow(10.0, -6.0 + 6.0 * std::uniform_real_distribution<>(0, 1)(rng));
        for (const Point2& x : {Point2(bs.p + off * bs.n), Point2(bs.p - off * bs.n)}) {
          const ClearanceQuery q = f.planarQuery(x), b = f.planarQueryBruteForce(x);
          EXPECT_EQ(q.distance, b.distance) << x.transpose();
          maxErr = std::max(maxErr, checkPoint(f, x));
        }
      }
    }
    EXPECT_LT(maxErr, kTol);
    std::printf("[ max error ] 20 obstacles r=%.2f %.3g\n", r, maxErr);
  }
}

TEST(ObstacleDistance, BroadphaseOnAManyObstacleMap) {
  // 300 mixed obstacles: the broadphase's pruning (in FCL's lifted 3-D metric) loses nothing.
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-30, 30), us(0.05, 0.8), ua(-kPi, kPi);
  std::vector<ObstacleSpec> specs;
  for (int i = 0; i < 100; ++i) {
    const Point2 c(u(rng), u(rng));
    specs.push_back(circle(c, us(rng)));
    specs.push_back(box({u(rng), u(rng)}, {us(rng), us(rng)}, ua(rng)));
    const double a = us(rng), b = us(rng);
    specs.push_back(polygon({c + Point2(1, 1), c + Point2(1 + a, 1), c + Point2(1 + a, 1 + b),
                             c + Point2(1 + a / 2, 1 + b / 3)}));
  }
  const ObstacleField f(specs, 0.02);
  double maxErr = 0;
  for (int i = 0; i < 3000; ++i) {
    const Point2 x(u(rng), u(rng));
    const ClearanceQuery q = f.planarQuery(x), b = f.planarQueryBruteForce(x);
    EXPECT_EQ(q.distance, b.distance) << x.transpose();
    maxErr = std::max(maxErr, std::abs(q.distance - hb::testing::closedForm(f, x)));
  }
  EXPECT_LT(maxErr, kTol);
}

TEST(ObstacleDistance, LongBoxesCutForTheBroadphaseGiveTheSameAnswers) {
  // Blades across a 60 m map (as check-env's region complements hold them) among disks: with
  // broadphase pieces the answers are bit-identical to the uncut tree's and to brute force,
  // inside the blades and near their ends included.
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(-30, 30), ur(0.2, 0.35), ua(-kPi, kPi);
  std::vector<ObstacleSpec> specs;
  for (int i = 0; i < 60; ++i) specs.push_back(circle({u(rng), u(rng)}, ur(rng)));
  for (int i = 0; i < 40; ++i) specs.push_back(box({u(rng), u(rng)}, {40, 0.03}, ua(rng)));
  specs.push_back(box({0, 0}, {0.01, 25}, 0.0));  // long along its y axis
  const ObstacleField plain(specs, 0.05), cut(specs, 0.05, 1.5);
  for (int i = 0; i < 5000; ++i) {
    Point2 x(u(rng), u(rng));
    if (i % 2) {  // half of the points near a blade's boundary (both sides)
      const BoundarySample bs = sampleBoundary(specs[60 + (i / 2) % 41], rng);
      x = bs.p + (i % 4 == 1 ? 1e-4 : -1e-4) * bs.n;
    }
    const ClearanceQuery a = plain.planarQuery(x), b = cut.planarQuery(x),
                         c = cut.planarQueryBruteForce(x);
    ASSERT_EQ(a.distance, b.distance) << x.transpose();
    EXPECT_EQ(a.obstacle, b.obstacle) << x.transpose();
    EXPECT_EQ(a.nearest, b.nearest) << x.transpose();
    EXPECT_EQ(a.gradient, b.gradient) << x.transpose();
    EXPECT_EQ(b.distance, c.distance) << x.transpose();
  }
}

TEST(ObstacleDistance, OverlappingObstaclesReportTheDeeper) {
  // Inside both boxes the answer is the deeper penetration, found by the broadphase too.
  const ObstacleField f({box({0, 0}, {1, 1}, 0), box({0.5, 0}, {0.1, 0.1}, 0)}, 0.0);
  const ClearanceQuery q = f.planarQuery({0.5, 0.0});
  EXPECT_NEAR(q.distance, -0.5, 1e-15);
  EXPECT_EQ(q.obstacle, 0);
  const ClearanceQuery q2 = f.planarQuery({0.58, 0.0});
  EXPECT_NEAR(q2.distance, -0.42, 1e-15);
  EXPECT_EQ(q2.obstacle, 0);
}

TEST(ObstacleDistance, GradientMatchesFiniteDifferences) {
  const ObstacleField f(mixedMap(), 0.05);
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(-7, 7);
  const double h = 1e-6;
  int smooth = 0, total = 0;
  double maxErr = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point2 x(u(rng), u(rng));
    auto fd = [&](double step) -> Point2 {
      return Point2((f.planarQuery(x + Point2(step, 0)).distance -
                     f.planarQuery(x - Point2(step, 0)).distance),
                    (f.planarQuery(x + Point2(0, step)).distance -
                     f.planarQuery(x - Point2(0, step)).distance)) /
             (2 * step);
    };
    const Point2 g1 = fd(h), g2 = fd(1e-3);
    ++total;
    // Away from kinks the two step sizes agree (the field is piecewise smooth); skip the rest.
    if ((g1 - g2).norm() > 1e-4) continue;
    ++smooth;
    const Point2 g = f.planarQuery(x).gradient;
    maxErr = std::max(maxErr, (g - g1).norm());
    EXPECT_LT((g - g1).norm(), 1e-6) << x.transpose();
  }
  EXPECT_GT(smooth, total * 9 / 10);  // kinks are rare
  std::printf("[ max error ] gradient vs central differences %.3g (%d of %d points smooth)\n",
              maxErr, smooth, total);
}

TEST(ObstacleDistance, KinkBetweenTwoEquallyNearObstacles) {
  // Two equal disks at (+-1, 0): on the bisector x = 0 both are equally near and the clearance
  // has a kink (|x| - like across it). query returns one of the two sides' answers -- the one
  // the broadphase meets first, strictly nearer ones replacing it -- so the gradient there is
  // either side's unit vector, while the value is continuous.
  const double radius = 0.3;
  const ObstacleField f({circle({-1, 0}, radius), circle({1, 0}, radius)}, 0.0);
  for (double y : {-0.7, 0.0, 0.4}) {
    const Point2 x(0.0, y);
    const double d = std::hypot(1.0, y) - radius;
    const ClearanceQuery q = f.planarQuery(x);
    EXPECT_NEAR(q.distance, d, 1e-15);
    const Point2 left = (x - Point2(-1, 0)).normalized(), right = (x - Point2(1, 0)).normalized();
    EXPECT_TRUE((q.gradient - left).norm() < 1e-12 || (q.gradient - right).norm() < 1e-12)
        << q.gradient.transpose();
    EXPECT_TRUE(q.obstacle == 0 || q.obstacle == 1);
    // Continuity across the kink: each side tends to the same value, with the gradient jumping.
    for (double delta : {1e-3, 1e-6, 1e-9}) {
      const ClearanceQuery l = f.planarQuery(x - Point2(delta, 0)),
                           r = f.planarQuery(x + Point2(delta, 0));
      EXPECT_LE(std::abs(l.distance - q.distance), 1.0001 * delta);
      EXPECT_LE(std::abs(r.distance - q.distance), 1.0001 * delta);
      EXPECT_EQ(l.obstacle, 0);
      EXPECT_EQ(r.obstacle, 1);
      const Point2 xl = x - Point2(delta, 0), xr = x + Point2(delta, 0);
      EXPECT_LT((l.gradient - (xl - Point2(-1, 0)).normalized()).norm(), 1e-12);
      EXPECT_LT((r.gradient - (xr - Point2(1, 0)).normalized()).norm(), 1e-12);
    }
  }
  // The same inside one obstacle: a box's diagonal, where two faces are equally deep.
  const ObstacleField b({box({0, 0}, {1, 1}, 0)}, 0.0);
  const ClearanceQuery q = b.planarQuery({0.5, 0.5});
  EXPECT_NEAR(q.distance, -0.5, 1e-15);
  EXPECT_TRUE((q.gradient - Point2(1, 0)).norm() < 1e-12 ||
              (q.gradient - Point2(0, 1)).norm() < 1e-12);
  EXPECT_NEAR(b.planarQuery({0.5 + 1e-9, 0.5}).distance, q.distance, 1.0001e-9);
}

TEST(ObstacleDistance, PaperMapDistance) {
  // Example 5.2: d(z) = |z - (1, 0)| - delta outside the disk, delta = 1/(20 sqrt 2).
  const double delta = 1.0 / (20 * std::sqrt(2.0));
  const ObstacleField f({circle({1, 0}, delta)}, 0.0);
  for (const Point2& z : {Point2(0, -0.01), Point2(0.1, 0.05), Point2(0.824, 0.1), Point2(3, 0)}) {
    EXPECT_NEAR(f.planarQuery(z).distance, (z - Point2(1, 0)).norm() - delta, 1e-15);
  }
}

TEST(ObstacleDistance, EmptyFieldAndInvalidInput) {
  const ObstacleField empty(std::vector<ObstacleSpec>{}, 0.1);
  const ClearanceQuery q = empty.planarQuery({0.2, 0.3});
  EXPECT_TRUE(std::isinf(q.distance) && q.distance > 0);
  EXPECT_EQ(q.obstacle, -1);
  EXPECT_EQ(q.gradient, Point2::Zero());
  EXPECT_THROW(ObstacleField({circle({0, 0}, 1)}, -0.1), std::invalid_argument);
  EXPECT_THROW(ObstacleField({circle({0, 0}, 0)}, 0.0), std::invalid_argument);
  EXPECT_THROW(ObstacleField({box({0, 0}, {1, 0}, 0)}, 0.0), std::invalid_argument);
  EXPECT_THROW(ObstacleField({polygon({{0, 0}, {1, 0}, {1, 0}})}, 0.0), std::invalid_argument);
  EXPECT_THROW(ObstacleField({polygon({{0, 0}, {1, 0}, {2, 0}})}, 0.0), std::invalid_argument);
}

TEST(ObstacleDistance, ClockwisePolygonsAndFromPolygons) {
  std::vector<Point2> cw = lShape().vertices;
  std::reverse(cw.begin(), cw.end());
  const ObstacleField f = ObstacleField::fromPolygons({cw, wedgeComplement().vertices}, 0.02);
  EXPECT_EQ(f.size(), 2);
  const double e = checkRandomPoints(f, {-25, -25}, {25, 25}, 3000, 4);
  EXPECT_LT(e, kTol);
  // The outward normal on the boundary does not depend on the outline's orientation.
  EXPECT_LT((f.planarQuery({1.5, 0}).gradient - Point2(0, -1)).norm(), 1e-12);
}

TEST(ObstacleDistance, ConcurrentQueriesAgreeWithSerialOnes) {
  const ObstacleField f(mixedMap(), 0.05);
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-7, 7);
  std::vector<Point2> points(20000);
  for (Point2& p : points) p = Point2(u(rng), u(rng));
  std::vector<ClearanceQuery> serial;
  for (const Point2& p : points) serial.push_back(f.planarQuery(p));
  const int threads = 4;
  std::atomic<int> mismatches{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int rep = 0; rep < 3; ++rep) {
        for (std::size_t i = t; i < points.size() + t; ++i) {  // each thread its own order
          const std::size_t k = i % points.size();
          const ClearanceQuery q = f.planarQuery(points[k]);
          if (q.distance != serial[k].distance || q.obstacle != serial[k].obstacle ||
              q.gradient != serial[k].gradient || q.nearest != serial[k].nearest) {
            ++mismatches;
          }
        }
      }
    });
  }
  for (std::thread& th : pool) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(ObstacleDistance, QueriesDoNotAllocate) {
  const ObstacleField f(mixedMap(), 0.05);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-7, 7);
  std::vector<Point2> points(5000);
  for (Point2& p : points) p = Point2(u(rng), u(rng));
  (void)f.planarQuery(points[0]);  // first use initialises FCL's static lookup tables
  double sum = 0;
  const long before = hb::testing::allocationCount();
  for (const Point2& p : points) sum += f.planarQuery(p).distance;
  EXPECT_EQ(hb::testing::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  // queryBruteForce goes through the public fcl::distance, which allocates twice per polygon
  // (it fits the probe's OBBRSS with std::vectors); query does not.
  const ObstacleField poly({pentagon()}, 0.0);
  (void)poly.planarQueryBruteForce(points[0]);
  const long beforeBrute = hb::testing::allocationCount();
  (void)poly.planarQueryBruteForce(points[1]);
  EXPECT_EQ(hb::testing::allocationCount() - beforeBrute, 2);
}

// A query cut off at a clearance: where the filtered clearance is below the cutoff it is
// bitwise the uncut query (same obstacle among ties, point, gradient), elsewhere it says only
// ">= cutoff". Blades cut into many obstacles among disks (the hybrid controller's field), a
// filter keeping half of them, a vehicle radius, cutoffs around the answers.
TEST(ObstacleDistance, CutOffQueriesAreExactBelowTheCutoff) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> u(-20, 20), ur(0.2, 0.35), ua(-kPi, kPi), uc(0, 2);
  std::vector<ObstacleSpec> specs;
  for (int i = 0; i < 40; ++i) specs.push_back(circle({u(rng), u(rng)}, ur(rng)));
  for (int i = 0; i < 300; ++i) specs.push_back(box({u(rng), u(rng)}, {0.25, 0.02}, ua(rng)));
  specs.push_back(box({0, 0}, {0.25, 0.02}, 0.0));  // two blades meeting: equally near points
  specs.push_back(box({0, 0}, {0.25, 0.02}, kPi / 2));
  const ObstacleField f(specs, 0.05);
  auto odd = [](int index, const void*) { return index % 2 == 1 || index < 40; };
  int below = 0, beyond = 0;
  for (int i = 0; i < 6000; ++i) {
    const Point2 x = i % 3 ? Point2(u(rng), u(rng)) : Point2(0.1 * u(rng), 0.1 * u(rng));
    for (const ObstacleFilter& filter : {ObstacleFilter{}, ObstacleFilter{odd, nullptr}}) {
      const ClearanceQuery a = f.planarQuery(x, filter);
      const double cutoff = i % 5 == 0 ? a.distance : a.distance + uc(rng) - 1.0;
      const ClearanceQuery b = f.planarQuery(x, filter, cutoff);
      if (a.distance < cutoff) {
        ++below;
        ASSERT_EQ(a.distance, b.distance) << x.transpose();
        EXPECT_EQ(a.obstacle, b.obstacle) << x.transpose();
        EXPECT_EQ(a.nearest, b.nearest) << x.transpose();
        EXPECT_EQ(a.gradient, b.gradient) << x.transpose();
      } else {
        ++beyond;
        EXPECT_GE(b.distance, cutoff) << x.transpose();
      }
    }
    EXPECT_EQ(f.planarQuery(x, ObstacleFilter{}, std::numeric_limits<double>::infinity()).distance,
              f.planarQuery(x).distance);
  }
  EXPECT_GT(below, 3000);
  EXPECT_GT(beyond, 3000);
}

}  // namespace
}  // namespace hb
