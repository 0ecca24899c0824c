// Close obstacles: per-obstacle barrier widths w_i = min(w, gap_i / 2)
// (environments/barrier_widths.hpp) and the normalised clearance the barrier reads
// (environments/barrier_clearance_field.hpp). On the shipped map narrow_gap.yaml (two disks
// 0.5 apart, width 1): the map is accepted for the hybrid construction, the single barrier's V
// is C^1 across the bisector (where one shared width has a kink), and the hybrid controller
// reaches the target from its saddle starts and from a grid of starts. The normalised query
// agrees with a brute-force loop over all obstacles, and maps without close obstacles keep one
// width and the plain clearance field.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "bench/cli/problem_loader.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "environments/barrier_clearance_field.hpp"
#include "environments/barrier_widths.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/planar_closed_forms.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

EnvironmentSpec map(const std::string& name) {
  return hb::testing::shippedMap(name);
}

Point2 gradientOf(const LyapunovFunction& v, const Point2& x) {
  Vec g;
  v.gradient(v2(x.x(), x.y()), g);
  return Point2(g[0], g[1]);
}

// Central differences of V at x with step h.
Point2 finiteDifference(const LyapunovFunction& v, const Point2& x, double h) {
  const auto at = [&](const Point2& p) { return v.value(v2(p.x(), p.y())); };
  return Point2((at(x + Point2(h, 0)) - at(x - Point2(h, 0))) / (2 * h),
                (at(x + Point2(0, h)) - at(x - Point2(0, h))) / (2 * h));
}

TEST(NarrowGap, TheMapGetsHalfTheGapAsWidthAndIsAcceptedForTheHybrid) {
  const EnvironmentSpec env = map("narrow_gap");
  const MapFields f = buildMapFields(env);
  EXPECT_EQ(f.barrier.width(), 1.0);
  ASSERT_EQ(f.widths.obstacles.size(), 2u);
  for (const double w : f.widths.obstacles) EXPECT_NEAR(w, 0.25, 1e-8);
  // Disjoint supports: w_upper + w_lower <= the exact gap 0.5.
  EXPECT_LE(f.widths.obstacles[0] + f.widths.obstacles[1], 0.5);
  const HybridValidity v = checkHybridConstruction(env, f);
  EXPECT_TRUE(v.valid) << (v.reasons.empty() ? "" : v.reasons.front());
  EXPECT_TRUE(meetingSupports(env, f.barrier.width()).empty());
  // One saddle of the single barrier behind each disk, each with its blade pair of width 0.25.
  int saddles = 0;
  for (const CriticalPoint& c : f.singleBarrierCritical) saddles += c.kind == CriticalKind::kSaddle;
  EXPECT_EQ(saddles, 2);
  ASSERT_EQ(f.widths.pairs.size(), 2u);
  for (const double w : f.widths.pairs) EXPECT_NEAR(w, 0.25, 1e-8);
}

TEST(NarrowGap, SingleBarrierIsCOneAcrossTheBisectorWhereOneSharedWidthIsKinked) {
  const EnvironmentSpec env = map("narrow_gap");
  const MapFields f = buildMapFields(env);
  const BarrierLyapunov v(env.target, f.barrierClearance, f.barrier);
  // The old construction: one width 1 for both disks, B(min d).
  const BarrierLyapunov shared(env.target, f.obstacles, f.barrier);
  double worstJump = 0, sharedJump = 0, worstFd = 0;
  for (double x = 3.0; x <= 5.0; x += 0.05) {
    const double d = 1e-7;  // just above and below the bisector y = 0
    worstJump =
        std::max(worstJump, (gradientOf(v, Point2(x, d)) - gradientOf(v, Point2(x, -d))).norm());
    sharedJump = std::max(
        sharedJump, (gradientOf(shared, Point2(x, d)) - gradientOf(shared, Point2(x, -d))).norm());
    // Finite differences straddling the bisector agree with the analytic gradient.
    for (const double y : {0.0, 1e-3, -2e-3, 0.01, -0.05, 0.1}) {
      const Point2 p(x, y);
      const Point2 g = gradientOf(v, p);
      worstFd = std::max(worstFd, (finiteDifference(v, p, 1e-6) - g).norm() / (1 + g.norm()));
    }
  }
  EXPECT_LT(worstJump, 1e-4);  // continuous gradient across y = 0
  EXPECT_LT(worstFd, 1e-5);
  EXPECT_GT(sharedJump, 1.0);  // B(min d) with one width: |grad B| ~ 2.3 on either side
}

// The brute-force reference: argmin_i d_i / w_i over single-obstacle fields.
struct Reference {
  double ratio;
  int obstacle;
};
Reference bruteForce(const std::vector<ObstacleField>& alone, const std::vector<double>& w,
                     const Point2& x) {
  Reference r{std::numeric_limits<double>::infinity(), -1};
  for (std::size_t i = 0; i < alone.size(); ++i) {
    const double ratio = hb::testing::closedForm(alone[i], x) / w[i];
    if (ratio < r.ratio) r = {ratio, static_cast<int>(i)};
  }
  return r;
}

EnvironmentSpec randomMap(std::uint64_t seed, int n, double spread) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread), us(0.1, 0.5), ua(-3, 3);
  EnvironmentSpec env;
  for (int i = 0; i < n; ++i) {
    ObstacleSpec o;
    o.name = "o" + std::to_string(i);
    o.center = Point2(u(rng), u(rng));
    if (i % 3 == 0) {
      o.kind = ObstacleKind::kCircle;
      o.radius = us(rng);
    } else if (i % 3 == 1) {
      o.kind = ObstacleKind::kBox;
      o.halfExtents = Point2(us(rng), us(rng));
      o.angle = ua(rng);
    } else {
      o.kind = ObstacleKind::kPolygon;
      o.vertices = {o.center, o.center + Point2(us(rng), 0), o.center + Point2(0.3, us(rng)),
                    o.center + Point2(0.1, 0.2)};
      o.convexParts = {o.vertices};
    }
    env.obstacles.push_back(o);
  }
  return env;
}

TEST(NarrowGap, NormalisedQueryAgreesWithABruteForceLoopOverAllObstacles) {
  for (const std::uint64_t seed : {3u, 4u}) {
    for (const double r : {0.0, 0.05}) {
      const EnvironmentSpec env = randomMap(seed, 80, 6);
      std::mt19937_64 rng(seed + 10);
      std::uniform_real_distribution<double> uw(0.02, 1.5), u(-7, 7);
      std::vector<double> w;
      std::vector<ObstacleField> alone;
      for (const ObstacleSpec& o : env.obstacles) {
        w.push_back(uw(rng));
        alone.emplace_back(std::vector{o}, r);
      }
      const ObstacleField field(env.obstacles, r);
      const ObstacleWidths widths(w);
      for (int k = 0; k < 3000; ++k) {
        const Point2 x(u(rng), u(rng));
        const ClearanceQuery q = field.planarQueryNormalised(x, widths);
        const Reference ref = bruteForce(alone, w, x);
        ASSERT_GE(q.obstacle, 0);
        const double got = q.distance / w[static_cast<std::size_t>(q.obstacle)];
        EXPECT_NEAR(got, ref.ratio, 1e-9 * (1 + std::abs(ref.ratio))) << x.transpose();
        // Its own clearance, unscaled, for the obstacle named.
        EXPECT_NEAR(q.distance,
                    hb::testing::closedForm(alone[static_cast<std::size_t>(q.obstacle)], x), 1e-9);
      }
    }
  }
}

TEST(NarrowGap, OnADenseMapTheSupportsAreDisjointAndVIsTheSumOfTheObstaclesBarriers) {
  EnvironmentSpec env = randomMap(7, 60, 6);
  env.boundsLo = Point2(-7, -7);
  env.boundsHi = Point2(7, 7);
  const double width = 0.5;
  const BarrierWidthPlan plan = barrierWidths(env, width);
  ASSERT_TRUE(plan.reduced);
  const auto field = std::make_shared<BarrierClearanceField>(ObstacleField(env.obstacles, 0.0),
                                                             ObstacleWidths(plan.widths), width);
  const BarrierLyapunov v(Point2(0, 0), field, Barrier(width));
  std::vector<ObstacleField> alone;
  for (const ObstacleSpec& o : env.obstacles) alone.emplace_back(std::vector{o}, 0.0);
  // Pairs that overlap keep the width and are not part of the claim.
  std::vector<bool> touching(env.obstacles.size(), false);
  for (const SupportMeeting& m : plan.meetings)
    if (!(m.refinedGap > 0))
      touching[static_cast<std::size_t>(m.first)] = touching[static_cast<std::size_t>(m.second)] =
          true;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-7, 7);
  int checked = 0, inSupport = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point2 x(u(rng), u(rng));
    double sum = 0;
    int holders = 0;
    bool skip = false;
    for (std::size_t i = 0; i < alone.size(); ++i) {
      const double d = hb::testing::closedForm(alone[i], x);
      if (d <= 0 || (touching[i] && d < width)) skip = true;
      if (d < plan.widths[i]) ++holders;
      sum += Barrier(plan.widths[i]).value(d);
    }
    if (skip) continue;
    ++checked;
    inSupport += holders == 1;
    EXPECT_LE(holders, 1) << x.transpose();
    const double want = 0.5 * x.squaredNorm() + sum;
    EXPECT_NEAR(v.value(v2(x.x(), x.y())), want, 1e-9 * (1 + want)) << x.transpose();
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(inSupport, 500);
}

TEST(NarrowGap, HybridReachesTheTargetFromItsSaddleStartsAndAGrid) {
  const EnvironmentSpec env = map("narrow_gap");
  const MapFields f = buildMapFields(env);
  ControllerSpec spec;
  spec.kind = "hybrid";
  const Problem hybrid = makeMapProblem(env, f, spec);
  spec.kind = "single-barrier";
  const Problem single = makeMapProblem(env, f, spec);
  ASSERT_EQ(hybrid.saddles.size(), 2u);
  const auto run = [](const Problem& p, const Vec& start) {
    TrialSpec t;
    t.start = start;
    t.simulation.horizon = 60;
    t.goalRadius = 0.1;
    return runTrial(p, t);
  };
  int singleHeld = 0, starts = 0;
  for (const NamedPoint& s : saddleStarts(hybrid, 0.05, 2)) {
    ++starts;
    const TrialResult h = run(hybrid, s.x);
    EXPECT_EQ(h.sim.outcome, Outcome::kReached) << s.name;
    EXPECT_GT(h.sim.minTerminalValue[1], 0.0) << s.name;  // no collision on the way
    singleHeld += run(single, s.x).sim.outcome != Outcome::kReached;
  }
  EXPECT_EQ(starts, 2 * 9);
  EXPECT_GT(singleHeld, 0);  // the single barrier stays at its saddles (saddle0, saddle1)
  int grid = 0;
  for (double x = -0.8; x <= 8.8; x += 0.8)
    for (double y = -3.8; y <= 3.8; y += 0.8) {
      if (f.obstacles->clearance(Point2(x, y)).distance <= 0.02) continue;
      ++grid;
      const TrialResult h = run(hybrid, v2(x, y));
      EXPECT_EQ(h.sim.outcome, Outcome::kReached) << x << ", " << y;
    }
  EXPECT_GT(grid, 100);
}

TEST(NarrowGap, MapsWithoutCloseObstaclesKeepOneWidthAndThePlainField) {
  for (const char* name : {"paper_ex52", "sphere_world", "forest20", "clutter", "hysteresis_rl"}) {
    const EnvironmentSpec env = map(name);
    const MapFields f = buildMapFields(env);
    EXPECT_TRUE(f.widths.uniform()) << name;
    EXPECT_EQ(f.barrierClearance, f.obstacles) << name;
    EXPECT_NE(std::dynamic_pointer_cast<const ObstacleField>(f.regionComplement[0]), nullptr)
        << name;
  }
}

TEST(NarrowGap, TouchingObstaclesAreStillRefusedForTheHybrid) {
  EnvironmentSpec env = map("narrow_gap");
  // The lower disk's top is at y = c + 1, the upper's bottom at 0.25: gap -0.75 - c.
  env.obstacles[1].center.y() = -0.5;  // overlaps the upper disk
  const std::vector<std::string> r = meetingSupports(env, 1.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("touch or overlap"), std::string::npos) << r[0];
  // Half the gap against the smallest barrier width 1e-3 x diagonal (12.8 m): 0.0128.
  env.obstacles[1].center.y() = -0.78;              // gap 0.03
  EXPECT_TRUE(meetingSupports(env, 1.0).empty());   // just above twice the smallest: accepted
  env.obstacles[1].center.y() = -0.7505;            // gap 5e-4
  EXPECT_EQ(meetingSupports(env, 1.0).size(), 1u);  // a gap of 5e-4 m: too narrow
}

}  // namespace
}  // namespace hb
