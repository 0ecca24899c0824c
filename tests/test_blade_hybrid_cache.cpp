// The hybrid map controller's shared, cached and width-cut-off evaluation (see "Speed" in
// controllers/blade_hybrid_controller.hpp) gives bitwise the values of the plain evaluation:
// two exact, unbounded, uncached region queries (regionClearance) per point, put through the
// formulas of H_c. Checked at many random points and modes of paper_ex52 and forest20, with the
// four calls in random orders, points revisited, two controllers interleaved, an address reused
// by a new controller, and from several threads at once.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <memory>
#include <thread>

#include "controllers/blade_hybrid_controller.hpp"
#include "core/rng.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What the four calls return at one (y, q).
struct Values {
  double flow = 0, jump = 0;
  Vec u = Vec::Zero(2);
  int jumps = 0, target = -1;
  double score = 0;
};

// The plain evaluation, written out from the construction's formulas on exact queries.
Values reference(const BladeHybridController& c, const Point2& target, const Barrier& b,
                 const Vec& y, int q) {
  const HysteresisParameters& h = c.parameters();
  const Point2 p(y[0], y[1]);
  const Clearance cl = c.regionClearance(p, q);
  const double v = 0.5 * (p - target).squaredNorm() + b.value(cl.distance);
  const int k = cl.distance < b.width() ? c.pairOfPart(cl.obstacle) : -1;
  const double vf = k >= 0 ? c.lyapunov(y, q ^ (1 << k)) : kInf;
  Values r;
  r.flow = v == kInf ? kInf : std::min(v - h.mu * std::min(v, vf), v - h.gamma);
  if (k < 0)
    r.jump = v == kInf ? (c.pairs() > 0 ? -kInf : kInf)
                       : std::max((h.mu - h.lambda - 1.0) * v, std::numeric_limits<double>::min());
  else
    r.jump = v == kInf ? (vf < kInf ? -kInf : kInf) : (h.mu - h.lambda) * vf - v;
  if (k >= 0 && vf < kInf && v >= (h.mu - h.lambda) * vf) {
    r.jumps = 1;
    r.target = q ^ (1 << k);
    r.score = vf;
  }
  // A measurement inside an obstacle: in C_c, not in D_c, and u leaves the obstacle.
  const Clearance o = c.obstacleClearance(p);
  if (v == kInf && o.distance <= 0) {
    r.flow = -1.0;
    r.jump = kInf;
  }
  if (!(cl.distance > 0)) {
    const Point2 out = (o.distance <= 0 ? o.gradient : cl.gradient).normalized();
    r.u << out.x(), out.y();
  } else {
    const Point2 g = (p - target) + b.derivative(cl.distance) * cl.gradient;
    r.u << -g.x(), -g.y();
  }
  return r;
}

// The four calls in the order `order` picks (0..23, a permutation of four).
Values controllerValues(const BladeHybridController& c, const Vec& y, int q, int order) {
  int calls[4] = {0, 1, 2, 3};
  for (int i = 3, o = order; i > 0; o /= i + 1, --i) std::swap(calls[i], calls[o % (i + 1)]);
  Values r;
  for (int call : calls) {
    switch (call) {
      case 0:
        r.flow = c.flowSetValue(y, q);
        break;
      case 1:
        r.jump = c.jumpSetValue(y, q);
        break;
      case 2:
        c.control(y, q, r.u);
        break;
      case 3: {
        ModeCandidates out;
        c.jumpModes(y, q, out);
        r.jumps = out.size();
        if (out.size() > 0) {
          r.target = out[0].q;
          r.score = out[0].score;
        }
        break;
      }
    }
  }
  return r;
}

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// Bitwise equality (so -0 differs from +0 and NaN from everything but its own pattern).
::testing::AssertionResult same(const Values& a, const Values& b) {
  if (bits(a.flow) != bits(b.flow) || bits(a.jump) != bits(b.jump) ||
      bits(a.u[0]) != bits(b.u[0]) || bits(a.u[1]) != bits(b.u[1]) || a.jumps != b.jumps ||
      a.target != b.target || bits(a.score) != bits(b.score))
    return ::testing::AssertionFailure()
           << "flow " << a.flow << " / " << b.flow << ", jump " << a.jump << " / " << b.jump
           << ", u " << a.u.transpose() << " / " << b.u.transpose() << ", jumps " << a.jumps
           << " / " << b.jumps;
  return ::testing::AssertionSuccess();
}

struct MapController {
  EnvironmentSpec env;
  MapFields fields;
  std::unique_ptr<BladeHybridController> controller;
  std::vector<Vec> saddles;
};

std::unique_ptr<MapController> build(const std::string& name) {
  auto m = std::make_unique<MapController>();
  m->env = hb::testing::shippedMap(name);
  m->fields = buildMapFields(m->env);
  std::vector<std::array<ObstacleSpec, 2>> pairs;
  for (std::size_t k = 0; k < m->fields.wedges[0].size(); ++k)
    pairs.push_back({m->fields.wedges[0][k], m->fields.wedges[1][k]});
  m->controller = std::make_unique<BladeHybridController>(
      m->env.obstacles, pairs, m->env.vehicleRadius, m->env.target, m->fields.barrier,
      mapHysteresis(m->env, {}));
  for (const CriticalPoint& c : m->fields.singleBarrierCritical)
    if (c.kind == CriticalKind::kSaddle) {
      Vec s(2);
      s << c.position.x(), c.position.y();
      m->saddles.push_back(s);
    }
  return m;
}

// How often the comparisons met each case: they must cover the interesting ones.
struct Coverage {
  int points = 0, nearBlade = 0, inJumpSet = 0, jumps = 0, outside = 0;
};

// A random point: half near a saddle (where blades are nearest and D_c is met), half anywhere
// in the map's bounds; a random mode, or the initial mode at that point, or one flip of it.
void randomPoint(const MapController& m, Rng& rng, Vec& y, int& q) {
  const int modes = m.controller->numModes();
  y.resize(2);
  if (rng.coin() && !m.saddles.empty()) {
    const Vec& s = m.saddles[rng.below(static_cast<int>(m.saddles.size()))];
    y << s[0] + rng.uniform(-0.6, 0.6), s[1] + rng.uniform(-0.6, 0.6);
  } else {
    y << rng.uniform(m.env.boundsLo.x(), m.env.boundsHi.x()),
        rng.uniform(m.env.boundsLo.y(), m.env.boundsHi.y());
  }
  switch (rng.below(3)) {
    case 0:
      q = static_cast<int>(rng.below(modes));
      break;
    case 1:
      q = m.controller->initialMode(y);
      break;
    default:
      q = m.controller->initialMode(y) ^ (1 << rng.below(m.controller->pairs()));
  }
}

Coverage compareAtRandomPoints(const MapController& m, std::uint64_t seed, int n,
                               const MapController* other) {
  const BladeHybridController& c = *m.controller;
  Rng rng(seed);
  Coverage cov;
  Vec y(2), yOther(2);
  int q = 0, qOther = 0;
  for (int i = 0; i < n; ++i) {
    randomPoint(m, rng, y, q);
    const Values want = reference(c, m.env.target, m.fields.barrier, y, q);
    EXPECT_TRUE(same(controllerValues(c, y, q, rng.below(24)), want)) << y.transpose() << " " << q;
    // Revisited after the same point in another mode, and after another controller's point.
    EXPECT_TRUE(same(controllerValues(c, y, q ^ 1, rng.below(24)),
                     reference(c, m.env.target, m.fields.barrier, y, q ^ 1)));
    if (other) {
      randomPoint(*other, rng, yOther, qOther);
      controllerValues(*other->controller, yOther, qOther, rng.below(24));
    }
    EXPECT_TRUE(same(controllerValues(c, y, q, rng.below(24)), want)) << y.transpose() << " " << q;
    ++cov.points;
    const Clearance cl = c.regionClearance(Point2(y[0], y[1]), q);
    cov.nearBlade += cl.distance < m.fields.barrier.width() && c.pairOfPart(cl.obstacle) >= 0;
    cov.outside += !(cl.distance > 0);
    cov.inJumpSet += want.jump <= 0;
    cov.jumps += want.jumps;
  }
  return cov;
}

TEST(BladeHybridCache, EqualsThePlainEvaluationBitwiseOnPaperEx52) {
  const auto m = build("paper_ex52");
  const auto forest = build("forest20");
  const Coverage cov = compareAtRandomPoints(*m, 1, 3000, forest.get());
  EXPECT_GT(cov.nearBlade, 300);
  EXPECT_GT(cov.inJumpSet, 100);
  EXPECT_GT(cov.jumps, 15);
  EXPECT_GT(cov.outside, 10);
}

TEST(BladeHybridCache, EqualsThePlainEvaluationBitwiseOnForest20) {
  const auto m = build("forest20");
  const auto paper = build("paper_ex52");
  const Coverage cov = compareAtRandomPoints(*m, 2, 3000, paper.get());
  EXPECT_GT(cov.nearBlade, 300);
  EXPECT_GT(cov.inJumpSet, 10);  // fewer since blades end in the first obstacle they meet
  EXPECT_GT(cov.jumps, 15);
  EXPECT_GT(cov.outside, 10);
}

// On the line y = x_t through the target a coordinate of y - x_t is zero: there the sign of a
// zero in u depends on the gradient even beyond the barrier width.
TEST(BladeHybridCache, EqualsThePlainEvaluationOnTheTargetsAxes) {
  const auto m = build("forest20");
  const BladeHybridController& c = *m->controller;
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    Vec y(2);
    const double t = rng.uniform(-4, 4);
    y << (i % 2 ? m->env.target.x() : m->env.target.x() + t),
        (i % 2 ? m->env.target.y() + t : m->env.target.y());
    if (i % 4 == 0) y[i % 2] = -0.0 * y[i % 2];
    const int q = static_cast<int>(rng.below(c.numModes()));
    EXPECT_TRUE(same(controllerValues(c, y, q, i % 24),
                     reference(c, m->env.target, m->fields.barrier, y, q)))
        << y.transpose();
  }
}

// A new controller at the address of a destroyed one must not see the old one's cache.
TEST(BladeHybridCache, ANewControllerDoesNotSeeItsPredecessorsEvaluation) {
  const std::string names[2] = {"paper_ex52", "forest20"};
  Vec y(2);
  y << 1.3, 0.2;
  for (int round = 0; round < 6; ++round) {
    const auto m = build(names[round % 2]);
    const int q = m->controller->initialMode(y) ^ 1;
    EXPECT_TRUE(same(controllerValues(*m->controller, y, q, round),
                     reference(*m->controller, m->env.target, m->fields.barrier, y, q)));
  }
}

// The suite runner shares one controller between its threads; each has its own cache.
TEST(BladeHybridCache, EqualsThePlainEvaluationFromFourThreadsAtOnce) {
  const auto m = build("forest20");
  std::vector<std::thread> threads;
  std::vector<Coverage> cov(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { cov[t] = compareAtRandomPoints(*m, 10 + t, 400, nullptr); });
  for (std::thread& t : threads) t.join();
  for (const Coverage& c : cov) EXPECT_EQ(c.points, 400);
}

}  // namespace
}  // namespace hb
