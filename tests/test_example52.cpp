// Example 5.2 of the paper on environments/maps/paper_ex52.yaml: the single-barrier gradient flow
// (eq. (11)) with its saddle, and the hybrid two-region controller (Figure 5).
#include <gtest/gtest.h>

#include <cmath>

#include "environments/environment_loader.hpp"
#include "environments/hazard_sets.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

struct Ex52 {
  EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  MapFields fields = buildMapFields(env);
  Problem problem(const std::string& kind) const {
    ControllerSpec s;
    s.kind = kind;
    return makeMapProblem(env, fields, s);
  }
};

const Ex52& ex52() {
  static const Ex52 e;
  return e;
}

TrialSpec trial(const Vec& start, const std::string& noise, double eps) {
  TrialSpec t;
  t.start = start;
  t.noise.kind = noise;
  t.noise.eps = eps;
  t.noise.tau = 0.01;
  t.simulation.horizon = 30.0;
  t.goalRadius = 0.05;
  return t;
}

TEST(Example52Map, ParametersAreThePapers) {
  const EnvironmentSpec& e = ex52().env;
  ASSERT_EQ(e.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(e.obstacles[0].radius, 1.0 / (20.0 * std::sqrt(2.0)));
  EXPECT_EQ(e.target, Point2(3, 0));
  const HysteresisParameters h = mapHysteresis(e, {});
  EXPECT_DOUBLE_EQ(h.mu, 1.1);
  EXPECT_DOUBLE_EQ(h.lambda, 0.09);
}

TEST(Example52SingleBarrier, HasOneSaddleBehindTheObstacle) {
  const auto points = criticalPoints(ex52().env, ex52().fields);
  int minima = 0, saddles = 0;
  for (const CriticalPoint& c : points) {
    if (c.kind == CriticalKind::kMinimum) {
      ++minima;
      EXPECT_NEAR((c.position - Point2(3, 0)).norm(), 0.0, 1e-6);
    } else if (c.kind == CriticalKind::kSaddle) {
      ++saddles;
      // On the axis behind the obstacle (x1 ~ 0.6008 for barrier width 1, see README).
      EXPECT_NEAR(c.position.y(), 0.0, 1e-6);
      EXPECT_NEAR(c.position.x(), 0.6008449, 1e-5);
      EXPECT_NEAR(std::abs(c.unstableDirection.y()), 1.0, 1e-6);
    }
  }
  EXPECT_EQ(minima, 1);
  EXPECT_EQ(saddles, 1);
}

TEST(Example52SingleBarrier, ConvergesWithoutNoiseFromThePapersStarts) {
  const Problem p = ex52().problem("single-barrier");
  for (const Vec& x0 : {v2(0, -0.01), v2(0.1, 0.05)}) {
    const TrialResult r = runTrial(p, trial(x0, "zero", 0.0));
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << x0.transpose();
    EXPECT_GT(r.sim.minTerminalValue[1], 0.0) << "collision-free";
  }
}

TEST(Example52SingleBarrier, Theorem26AdversaryHoldsItAtTheSaddle) {
  const Problem p = ex52().problem("single-barrier");
  ASSERT_EQ(p.saddles.size(), 1u);
  const Vec saddle = p.saddles[0].saddle;
  // A start on the saddle's stable manifold (the axis), 0.1 m behind it: within eps/2 of M.
  const Vec x0 = saddle - v2(0.1, 0.0);
  const double eps = 1e-3;
  const TrialResult r = runTrial(p, trial(x0, "separatrix", eps));
  EXPECT_EQ(r.sim.outcome, Outcome::kTimeout);
  EXPECT_LT((r.sim.x - saddle).norm(), 5e-3);
  EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
  // Without the adversary the same start is no trap for an exact integrator only by luck; with
  // the slightest offset across M it leaves the saddle and reaches the target.
  const TrialResult free = runTrial(p, trial(x0 + v2(0, 1e-3), "zero", 0.0));
  EXPECT_EQ(free.sim.outcome, Outcome::kReached);
}

TEST(Example52Hybrid, BelowTheObstacleWithoutJumpingFrom0point2) {
  const Problem p = ex52().problem("hybrid");
  TrialSpec t = trial(v2(0.2, 0), "zero", 0.0);
  t.mode = 0;
  const TrialResult r = runTrial(p, t);
  EXPECT_EQ(r.sim.outcome, Outcome::kReached);
  EXPECT_EQ(r.sim.j, 0);
  // Passing the obstacle (x1 = 1) below the axis.
  bool passedBelow = false;
  for (const ArcSample& s : r.sim.arc.samples())
    if (std::abs(s.x[0] - 1.0) < 0.05) passedBelow = s.x[1] < 0;
  EXPECT_TRUE(passedBelow);
}

TEST(Example52Hybrid, BinaryNoisePushesItIntoDc1ItJumpsAndReachesTheTarget) {
  const Problem p = ex52().problem("hybrid");
  TrialSpec t = trial(v2(0, 0.2), "binary", 0.08);
  t.noise.direction = v2(0, 1);  // across the obstacle-target axis
  t.noise.tau = 0.1;
  t.goalRadius = 0.1;
  t.mode = 0;
  const TrialResult r = runTrial(p, t);
  EXPECT_EQ(r.sim.outcome, Outcome::kReached);
  EXPECT_GE(r.sim.j, 1);
  EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
}

TEST(Example52Hybrid, ReachesTheTargetFromSaddleStartsUnderTheTheorem26Adversary) {
  const Problem single = ex52().problem("single-barrier");
  const Problem p = ex52().problem("hybrid");
  ASSERT_EQ(single.saddles.size(), 1u);
  const Vec saddle = single.saddles[0].saddle;
  for (const Vec& off : {v2(0, 0), v2(-0.01, 0), v2(0.01, 0), v2(0, 0.005), v2(0, -0.005)}) {
    TrialSpec t = trial(saddle + off, "separatrix", 1e-3);
    const TrialResult r = runTrial(p, t);
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << off.transpose();
  }
}

TEST(Example52Hybrid, NoCriticalPointOtherThanTheTargetInEitherRegion) {
  for (int q = 0; q < 2; ++q) {
    const auto points = criticalPoints(ex52().env, ex52().fields, q);
    ASSERT_EQ(points.size(), 1u) << "mode " << q + 1;
    EXPECT_EQ(points[0].kind, CriticalKind::kMinimum);
    EXPECT_NEAR((points[0].position - Point2(3, 0)).norm(), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace hb

namespace hb {
namespace {

TEST(Example52Hazards, CollisionAndLeavingTheWorkspaceAreOutcomesWithLocatedTimes) {
  // x' = (1, 0) from (0, 0): enters the disk (centre (1, 0), radius delta) at t = 1 - delta.
  const auto& e = ex52();
  const CollisionSet collision(e.fields.obstacles);
  const WorkspaceExit exit(e.env.boundsLo, e.env.boundsHi);
  class Straight final : public HybridSystem {
   public:
    explicit Straight(Vec v) : v_(std::move(v)) {}
    int dimension() const override { return 2; }
    void flowMap(const Vec&, int, const Vec&, Vec& d) const override { d = v_; }
    double flowSetValue(const Vec&, int) const override { return -1; }

   private:
    Vec v_;
  };
  ZeroNoise noise;
  SimulationOptions o;
  o.horizon = 10;
  const double delta = e.env.obstacles[0].radius;
  SimulationResult r =
      Simulator(o).run(Straight(v2(1, 0)), noise, v2(0, 0), 0, {&collision, &exit}, 1);
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_NEAR(r.t, 1 - delta, 1e-8);
  EXPECT_NEAR(r.minTerminalValue[0], 0.0, 1e-8);
  r = Simulator(o).run(Straight(v2(0, 1)), noise, v2(0, 0), 0, {&collision, &exit}, 1);
  EXPECT_EQ(r.outcome, Outcome::kLeftWorkspace);
  EXPECT_NEAR(r.t, 1.5, 1e-8);
  EXPECT_NEAR(r.minTerminalValue[0], 1 - delta, 1e-12);  // the least clearance: at the start
}

TEST(Example52Hybrid, ModeAwareAdversaryOnTheMapBelowAndAboveItsTolerance) {
  const Problem p = ex52().problem("hybrid");
  int reached = 0;
  for (const Vec& x0 : {v2(0, 0.3), v2(0, -0.3), v2(0.3, 0.6), v2(0.3, -0.6)}) {
    TrialSpec t = trial(x0, "mode-aware", 0.01);
    t.goalRadius = 0.1;
    const TrialResult r = runTrial(p, t);
    reached += r.sim.outcome == Outcome::kReached;
    EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
  }
  EXPECT_EQ(reached, 4);
  // Near the axis behind the obstacle, a large mode-aware noise toggles the mode at once.
  TrialSpec big = trial(v2(0.5, 0.0), "mode-aware", 0.3);
  big.goalRadius = 0.5;
  EXPECT_EQ(runTrial(p, big).sim.outcome, Outcome::kChattering);
}

}  // namespace
}  // namespace hb

namespace hb {
namespace {

TEST(Example52SingleBarrier, SaturationBoundsTheSpeedAndStillArrives) {
  ControllerSpec s;
  s.kind = "single-barrier";
  s.params.set("max_speed", 0.5);
  const Problem slow = makeMapProblem(ex52().env, ex52().fields, s);
  Vec u(2);
  slow.controller->control(v2(0.9, 0.05), 0, u);  // deep in the barrier: |grad V| >> 0.5
  EXPECT_NEAR(u.norm(), 0.5, 1e-12);
  const TrialResult r = runTrial(slow, trial(v2(0, -0.01), "zero", 0.0));
  EXPECT_EQ(r.sim.outcome, Outcome::kReached);
  const TrialResult fast =
      runTrial(ex52().problem("single-barrier"), trial(v2(0, -0.01), "zero", 0.0));
  EXPECT_GT(r.sim.t, fast.sim.t);
}

}  // namespace
}  // namespace hb
