// The vehicle model: one speed bound for every contender (x' = sat(u), core/single_integrator.hpp),
// its invariance properties (radial saturation keeps the paths, the jump points and the hybrid
// controller's sets), and the step guard that keeps an unbounded flow from crossing a barrier
// surface or leaving the map in one unresolved step (HybridSystem::maxFlowStep).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/cli/problem_loader.hpp"
#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "geometry/segment.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

struct Map {
  explicit Map(const std::string& name)
      : env(hb::testing::shippedMap(name)), fields(buildMapFields(env)) {}
  Problem problem(const std::string& kind, const VehicleSpec& vehicle) const {
    ControllerSpec s;
    s.kind = kind;
    if (kind.rfind("ompl:", 0) == 0) {
      s.params.set("plan_iterations", 5000);
      s.params.set("plan_time", 30);
    }
    return makeMapProblem(env, fields, s, vehicle);
  }
  EnvironmentSpec env;
  MapFields fields;
};

TrialSpec zeroNoise(const Vec& start, double horizon = 30.0) {
  TrialSpec t;
  t.start = start;
  t.noise.kind = "zero";
  t.simulation.horizon = horizon;
  t.goalRadius = 0.05;
  return t;
}

// The largest speed between consecutive samples of one flow interval (m/s).
double largestSpeed(const HybridArc& arc) {
  double v = 0;
  const auto& s = arc.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].t - s[i - 1].t;
    if (s[i].j != s[i - 1].j || dt <= 1e-12) continue;
    v = std::max(v, (s[i].x - s[i - 1].x).norm() / dt);
  }
  return v;
}

// The distance from p to the polyline through the arc's positions.
double distanceToPath(const HybridArc& arc, const Vec& p) {
  double best = INFINITY;
  const auto& s = arc.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const Point2 a(s[i - 1].x(0), s[i - 1].x(1)), b(s[i].x(0), s[i].x(1));
    best = std::min(best, pointSegmentDistance(Point2(p(0), p(1)), a, b));
  }
  return best;
}

TEST(SingleIntegrator, SaturatesRadiallyAndKeepsTheDirection) {
  const SingleIntegrator bounded(2, 1.5), free(2);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 3.0);
  Vec x = Vec::Zero(2), a(2), b(2);
  for (int i = 0; i < 1000; ++i) {
    const Vec u = v2(n(rng), n(rng));
    bounded.dynamics(x, u, a);
    free.dynamics(x, u, b);
    EXPECT_EQ(b, u);  // unbounded: exactly x' = u
    EXPECT_NEAR(a.norm(), std::min(u.norm(), 1.5), 1e-12);
    EXPECT_NEAR(a[0] * u[1] - a[1] * u[0], 0.0, 1e-12);  // parallel ...
    EXPECT_GE(a.dot(u), 0.0);                            // ... and the same way
  }
  EXPECT_THROW(SingleIntegrator(2, -1.0), std::invalid_argument);
  EXPECT_THROW(SingleIntegrator(2, std::nan("")), std::invalid_argument);
}

// Single barrier, hybrid and plan-and-track on one map and one bounded vehicle: none is faster.
TEST(Vehicle, EveryContenderObeysTheSpeedBound) {
  const Map m("paper_ex52");
  const VehicleSpec slow = VehicleSpec::singleIntegrator(0.5);
  for (const char* kind : {"single-barrier", "hybrid", "ompl:RRTConnect"}) {
    const Problem p = m.problem(kind, slow);
    const TrialResult r = runTrial(p, zeroNoise(v2(0.0, -0.01), 40.0));
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << kind;
    const double v = largestSpeed(r.sim.arc);
    EXPECT_LE(v, 0.5 * (1 + 1e-9)) << kind;
    EXPECT_GT(v, 0.45) << kind << ": drives at (nearly) the bound somewhere";
    // The unbounded vehicle is faster somewhere: the bound is what held them.
    if (std::string(kind) != "ompl:RRTConnect") {
      EXPECT_GT(largestSpeed(runTrial(m.problem(kind, {}), zeroNoise(v2(0.0, -0.01))).sim.arc), 0.6)
          << kind;
    }
  }
}

// The map's vehicle is used unless the caller gives one; a contender cannot outrun it.
TEST(Vehicle, TheMapsBoundAppliesAndAContenderCannotExceedIt) {
  EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  env.vehicle.maxSpeed = 0.25;
  const MapFields f = buildMapFields(env);
  ControllerSpec s;
  s.kind = "single-barrier";
  EXPECT_DOUBLE_EQ(makeMapProblem(env, f, s).vehicle.maxSpeed, 0.25);
  EXPECT_DOUBLE_EQ(makeMapProblem(env, f, s, VehicleSpec::singleIntegrator(2.0)).vehicle.maxSpeed,
                   2.0);
  s.params.set("max_speed", 0.5);
  EXPECT_THROW(makeMapProblem(env, f, s), UsageError);
  s.params.set("max_speed", 0.1);  // slower than the vehicle: its own choice
  EXPECT_NO_THROW(makeMapProblem(env, f, s));
  s.kind = "hybrid";
  EXPECT_THROW(makeMapProblem(env, f, s), UsageError);  // no speed limit of its own
}

// x' = sat(u) is x' = s(x) u with s > 0: the same paths at another speed. Without noise the
// hybrid controller's C_c and D_c (functions of y alone) are then met at the same points, so the
// bounded and the unbounded runs jump at the same places to the same modes.
TEST(Vehicle, SaturationKeepsThePathsTheJumpPointsAndTheModes) {
  const Map m("paper_ex52");
  const Problem fast = m.problem("hybrid", {}),
                slow = m.problem("hybrid", VehicleSpec::singleIntegrator(0.3));
  int compared = 0;
  // Both initial modes: in the one whose blade lies on the start's side the flow runs into D_c
  // and jumps on the way.
  for (int mode = 0; mode < 2; ++mode)
    for (double y = -0.3; y <= 0.3; y += 0.05) {
      TrialSpec t = zeroNoise(v2(-0.5, y), 60.0);
      t.mode = mode;
      const TrialResult a = runTrial(fast, t);
      const TrialResult b = runTrial(slow, t);
      ASSERT_EQ(a.sim.outcome, Outcome::kReached);
      ASSERT_EQ(b.sim.outcome, Outcome::kReached);
      EXPECT_EQ(a.sim.j, b.sim.j) << y;
      EXPECT_EQ(a.sim.q, b.sim.q) << y;
      EXPECT_GT(b.sim.t, a.sim.t);
      EXPECT_NEAR(a.sim.stats.pathLength, b.sim.stats.pathLength, 2e-3) << y;
      for (const ArcSample& s : b.sim.arc.samples())
        ASSERT_LT(distanceToPath(a.sim.arc, s.x), 2e-3);
      // The jump points agree.
      const auto jumpsAt = [](const HybridArc& arc) {
        std::vector<Vec> at;
        const auto& s = arc.samples();
        for (std::size_t i = 1; i < s.size(); ++i)
          if (s[i].j != s[i - 1].j) at.push_back(s[i].x);
        return at;
      };
      const auto ja = jumpsAt(a.sim.arc), jb = jumpsAt(b.sim.arc);
      ASSERT_EQ(ja.size(), jb.size());
      for (std::size_t k = 0; k < ja.size(); ++k) EXPECT_LT((ja[k] - jb[k]).norm(), 2e-3);
      compared += static_cast<int>(ja.size());
    }
  EXPECT_GT(compared, 0) << "no start jumped: the test would compare paths only";
}

// Unbounded, a measurement held near a blade gives |u| ~ B'(d) -> inf. The step guard keeps each
// step's travel below a quarter of the clearance, so no trial is flung out of the map: before it,
// narrow_gap's hybrid left the workspace within 0.01 s from its saddle starts at eps ~ 0.012.
TEST(Vehicle, TheStepGuardKeepsHeldMeasurementsFromFlingingTheVehicle) {
  const Map m("narrow_gap");
  const Problem p = m.problem("hybrid", {});
  int trials = 0;
  for (const NamedPoint& s : saddleStarts(p, 0.01, 1))
    for (double eps : {0.006875, 0.012, 0.02})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        TrialSpec t = zeroNoise(s.x, 20.0);
        t.noise.kind = "binary";
        t.noise.eps = eps;
        t.noise.tau = 0.1;
        t.seed = seed;
        t.goalRadius = 0.25;
        const TrialResult r = runTrial(p, t);
        EXPECT_NE(r.sim.outcome, Outcome::kLeftWorkspace) << s.name << " eps " << eps;
        EXPECT_LT(r.sim.stats.pathLength, 30.0) << s.name << " eps " << eps;
        ++trials;
      }
  EXPECT_GT(trials, 0);
}

// Noise larger than the clearance puts y inside an obstacle: both controllers drive out of it,
// and the hybrid controller flows there (C_c holds the point, D_c does not) in every mode.
TEST(Vehicle, AMeasurementInsideAnObstacleDrivesOutOfIt) {
  const Map m("sphere_world");
  const Vec center = v2(-3, 3.5);  // disk r = 0.5
  for (const char* kind : {"single-barrier", "hybrid"}) {
    const Problem p = m.problem(kind, VehicleSpec::singleIntegrator(2.0));
    for (double a = 0; a < 6.28; a += 0.5) {
      const Vec y = center + 0.3 * v2(std::cos(a), std::sin(a));
      for (int q = 0; q < p.controller->numModes() && q < 16; ++q) {
        Vec u(2);
        p.controller->control(y, q, u);
        EXPECT_GT(u.dot(y - center), 0.9 * 0.3 * u.norm()) << kind << " q " << q;
        EXPECT_LE(p.controller->flowSetValue(y, q), 0.0) << kind << " q " << q;
        EXPECT_GT(p.controller->jumpSetValue(y, q), 0.0) << kind << " q " << q;
      }
    }
  }
}

}  // namespace
}  // namespace hb
