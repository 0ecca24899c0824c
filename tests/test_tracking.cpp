// The path-tracking controller: the carrot law, the segment-advance jump set, the O(log n) cost
// of one evaluation, and closed-loop plan-and-track on every shipped map (zero noise) and from
// the saddle-point starts of Example 5.2 under eps = 1e-3 noise; in R^3 the same law on a
// spatial path and a plan-and-track trial from six generic starts around a ball (closed-form
// sphere field) reaching the target within the speed bound without collision.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/cli/problem_loader.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "planners/path_tracker.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"
#include "tests/test_systems.hpp"

namespace fs = std::filesystem;
using namespace hb;

namespace {

using hb::testing::v2;

TrackedPath straight(int n) {
  std::vector<Vec> p;
  for (int i = 0; i <= n; ++i) p.push_back(v2(0.1 * i, 0.0));
  return TrackedPath(p);
}

}  // namespace

TEST(PathTracker, CarrotIsLookaheadAlongThePathAndSpeedIsLimited) {
  TrackerGains g;
  g.lookahead = 0.25;
  g.maxSpeed = 1.0;
  g.gain = 2.0;
  const PathTracker t(g, straight(10));
  const Vec c = t.carrot(v2(0.33, 0.1), 3);
  EXPECT_NEAR(c.x(), 0.58, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  Vec u(2);
  t.control(v2(0.33, 0.1), 3, u);
  const double d = std::hypot(0.25, 0.1);
  EXPECT_NEAR(u.norm(), std::min(1.0, 2.0 * d), 1e-12);
  EXPECT_NEAR(u[0] / u.norm(), 0.25 / d, 1e-12);
  // Near the end the carrot is the goal, and the law is proportional.
  EXPECT_EQ(t.carrot(v2(0.95, 0.0), 9), v2(1.0, 0.0));
  t.control(v2(0.98, 0.0), 9, u);
  EXPECT_NEAR(u[0], 2.0 * 0.02, 1e-12);
  t.control(v2(1.0, 0.0), 9, u);
  EXPECT_EQ(u.norm(), 0.0);
}

TEST(PathTracker, JumpSetIsPassingTheSegmentEndAndModesOnlyAdvance) {
  const PathTracker t(TrackerGains{}, straight(4));
  EXPECT_GT(t.jumpSetValue(v2(0.05, 0.3), 0), 0.0);
  EXPECT_LE(t.jumpSetValue(v2(0.1, 0.3), 0), 0.0);
  EXPECT_LE(t.jumpSetValue(v2(0.25, -0.3), 0), 0.0);
  EXPECT_EQ(t.jumpSetValue(v2(5.0, 0.0), 3), std::numeric_limits<double>::infinity());
  ModeCandidates m;
  t.jumpModes(v2(0.1, 0.0), 1, m);
  ASSERT_EQ(m.size(), 1);
  EXPECT_EQ(m[0].q, 2);
}

// One evaluation costs O(log n): the binary search's probes grow like log2 of the path's size,
// wherever the vehicle is on the path.
TEST(PathTracker, CarrotSearchIsLogarithmic) {
  for (int n : {100, 1000, 100000}) {
    const PathTracker t(TrackerGains{}, straight(n));
    long worst = 0;
    for (int q = 0; q < n; q += std::max(1, n / 50)) {
      long probes = 0;
      t.carrot(v2(0.1 * q + 0.01, 0.02), q, &probes);
      worst = std::max(worst, probes);
    }
    EXPECT_LE(worst, static_cast<long>(std::ceil(std::log2(n))) + 1) << n;
  }
}

namespace {

struct MapProblem {
  EnvironmentSpec env;
  Problem problem;
};

MapProblem plannerProblem(const std::string& file, const std::string& planner,
                          const PlannerSpec& spec) {
  MapProblem m;
  m.env = loadEnvironment(file);
  const MapFields fields = buildMapFields(m.env);
  ControllerSpec cs;
  cs.kind = "ompl:" + planner;
  cs.params.set("plan_iterations", static_cast<double>(spec.iterationBudget));
  cs.params.set("plan_time", spec.timeBudget);
  m.problem = makeMapProblem(m.env, fields, cs);
  return m;
}

PlannerSpec budget(long iterations) {
  PlannerSpec s;
  s.iterationBudget = iterations;
  s.timeBudget = 30.0;
  return s;
}

TrialSpec trialFrom(const Vec& start, const std::string& noise, double eps, std::uint64_t seed) {
  TrialSpec t;
  t.start = start;
  t.noise.kind = noise;
  t.noise.eps = eps;
  t.seed = seed;
  t.simulation.horizon = 40.0;
  t.simulation.recordArc = false;
  return t;
}

}  // namespace

TEST(PlanAndTrack, ZeroNoiseReachesTheTargetOnEveryShippedMap) {
  for (const auto& e : fs::directory_iterator(hb::testing::sourcePath("environments/maps"))) {
    if (e.path().extension() != ".yaml") continue;
    if (loadEnvironment(e.path().string()).dimension() != 2) continue;  // 3-D maps: their own tests
    const MapProblem m = plannerProblem(e.path().string(), "RRTConnect", budget(5000));
    for (const NamedStart& s : m.env.starts) {
      const TrialSpec t = trialFrom(v2(s.position.x(), s.position.y()), "zero", 0.0, 1);
      if (!isValidPoint(*m.problem.planning, m.problem.plannerSpec, s.position)) continue;
      validate(m.problem, t);
      const TrialResult r = runTrial(m.problem, t);
      ASSERT_TRUE(r.plan);
      if (r.plan->status != "exact") continue;  // "where a plan exists"
      EXPECT_EQ(r.sim.outcome, Outcome::kReached) << e.path() << " " << s.name;
      EXPECT_GT(r.sim.minTerminalValue[1], 0.0) << e.path() << " " << s.name;
      // The path travelled is about the plan's length (the carrot cuts corners a little).
      EXPECT_LT(r.sim.stats.pathLength, r.plan->pathLength + 1e-6) << e.path() << " " << s.name;
      EXPECT_GT(r.sim.stats.pathLength, r.plan->pathLength - 0.2) << e.path() << " " << s.name;
      EXPECT_EQ(r.plan->replans, 0);
    }
  }
}

// From every saddle-point start of Example 5.2 (the saddle and +-5, +-10 mm along and across
// its stable manifold), plan-and-track reaches the target at eps = 1e-3 under uniform noise
// and binary noise across the saddle's stable manifold. A planner has no decision boundary of
// its own: the separatrix adversary does not apply to it.
TEST(PlanAndTrack, SaddleStartsReachUnderNoise) {
  const std::string file = hb::testing::sourcePath("environments/maps/paper_ex52.yaml");
  for (const char* planner : {"RRTConnect", "RRTstar", "BITstar"}) {
    const MapProblem m = plannerProblem(file, planner, budget(1000));
    const auto starts = saddleStarts(m.problem);
    ASSERT_EQ(starts.size(), 9u);
    EXPECT_FALSE(m.problem.boundary);
    EXPECT_THROW(runTrial(m.problem, trialFrom(starts[0].x, "separatrix", 1e-3, 7)), UsageError);
    const Vec across = m.problem.saddles[0].boundary->normal(m.problem.saddles[0].saddle);
    for (const NamedPoint& s : starts)
      for (const char* noise : {"uniform", "binary"}) {
        TrialSpec t = trialFrom(s.x, noise, 1e-3, 7);
        t.noise.direction = across;
        validate(m.problem, t);
        const TrialResult r = runTrial(m.problem, t);
        EXPECT_EQ(r.sim.outcome, Outcome::kReached) << planner << " " << s.name << " " << noise;
        EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
        EXPECT_EQ(r.plan->status, "exact");
      }
  }
}

// 3-D: the tracker on a path in R^3 and plan-and-track on a 3-D map (the same trial code).
namespace {

using hb::test3d::v3;

}  // namespace

TEST(PathTracker, CarrotAndJumpSetOnASpatialPath) {
  TrackerGains g;
  g.lookahead = 0.25;
  g.maxSpeed = 1.0;
  g.gain = 2.0;
  std::vector<Vec> p;
  for (int i = 0; i <= 10; ++i) p.push_back(v3(0.0, 0.1 * i, 0.1 * i));
  const PathTracker t(g, TrackedPath(p));
  EXPECT_EQ(t.path().dimension(), 3);
  // y beside the path at arc length 0.33 sqrt 2: the carrot is 0.25 further along.
  const double s = 0.33 * std::sqrt(2.0) + 0.25;
  const Vec c = t.carrot(v3(0.1, 0.33, 0.33), 3);
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[1], s / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c[2], s / std::sqrt(2.0), 1e-12);
  Vec u;
  t.control(v3(0.1, 0.33, 0.33), 3, u);
  ASSERT_EQ(u.size(), 3);
  const Vec d = c - v3(0.1, 0.33, 0.33);
  EXPECT_NEAR(u.norm(), std::min(1.0, 2.0 * d.norm()), 1e-12);
  EXPECT_NEAR(u.dot(d) / (u.norm() * d.norm()), 1.0, 1e-12);
  EXPECT_GT(t.jumpSetValue(v3(0.3, 0.05, 0.05), 0), 0.0);
  EXPECT_LT(t.jumpSetValue(v3(0.3, 0.12, 0.12), 0), 0.0);
  ModeCandidates m;
  t.jumpModes(v3(0, 0.1, 0.1), 1, m);
  ASSERT_EQ(m.size(), 1);
  EXPECT_EQ(m[0].q, 2);
}

TEST(PlanAndTrack, ReachesTheTargetAroundA3dBall) {
  const EnvironmentSpec e = hb::test3d::ballMap(true);
  MapFields fields;
  fields.obstacles = hb::test3d::field(e);
  ControllerSpec cs;
  cs.kind = "ompl:RRTConnect";
  cs.params.set("plan_iterations", 3000);
  cs.params.set("plan_time", 30);
  const Problem p = makeMapProblem(e, fields, cs, VehicleSpec::singleIntegrator(0.8));
  ASSERT_TRUE(p.planning);
  EXPECT_EQ(p.planning->dimension(), 3);
  for (const Vec& x0 : hb::test3d::genericStarts()) {
    TrialSpec t;
    t.start = x0;
    t.noise.kind = "zero";
    t.seed = 9;
    t.simulation.horizon = 60;
    validate(p, t);
    const TrialResult r = runTrial(p, t);
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << x0.transpose();
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(r.plan->status, "exact");
    EXPECT_EQ(r.plan->homotopySwitches, 0);
    ASSERT_EQ(r.plan->plans.size(), 1u);
    EXPECT_EQ(r.plan->plans[0].result.path.front(), x0);
    EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
    EXPECT_LE(hb::test3d::maxArcSpeed(r.sim), 0.8 * (1 + 1e-6));
  }
}
