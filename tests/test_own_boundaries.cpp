// Each pure feedback attacked at its own decision boundaries (experiment/own_saddles.hpp):
// Theorem 2.6 in the suite's terms. From its own saddle, the separatrix adversary at eps = 1e-3
// makes the contender fail for the whole 10 s horizon - held at the saddle, or for a CBF-QP filter,
// whose saddle lies on the obstacle, pushed into it - while a start just across its stable
// manifold reaches the target without noise. The side classifier (the traced stable manifold;
// on the double integrator and the heading unicycle, at the realiser's side point) agrees with
// forward shooting of the nominal closed loop, and the single barrier's own saddle is the critical
// point of its V.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "core/nearest_saddle_noise.hpp"
#include "core/polyline_boundary.hpp"
#include "core/simulator.hpp"
#include "core/terminal_set.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/own_saddles.hpp"
#include "experiment/saddle_starts.hpp"
#include "experiment/trial.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

struct Case {
  const char* map;
  const char* contender;
  std::vector<std::pair<const char*, double>> params;
  const char* plant = "single_integrator";
};

std::string describe(const Case& c) {
  return std::string(c.contender) + " on " + c.map + " (" + c.plant + ")";
}

Problem problemOf(const Case& c) {
  VehicleSpec v = VehicleSpec::singleIntegrator(2.0);
  v.plant = c.plant;
  if (v.plant == "unicycle") v.settings.set("max_turn_rate", 4);
  if (v.plant == "unicycle-heading") {
    v.plant = "unicycle";
    v.realiser = "heading";
    v.settings.set("max_turn_rate", 4);
    v.settings.set("heading_gain", 4);
  }
  if (v.plant == "double_integrator") v.settings.set("max_accel", 4);
  return hb::testing::shippedMapProblem(c.map, c.contender, c.params, v);
}

// The attacked trials' horizon: held that long is held (a start that is not held reaches the
// goal in a few seconds); the nominal check runs 20 s.
constexpr double kHorizon = 10.0;

TrialResult attack(const Problem& p, const Vec& z0, const char* noise, double eps,
                   double horizon = kHorizon) {
  return hb::testing::trialFrom(p, z0, noise, eps, horizon);
}

// A heading unicycle starts facing along the contender's flow at z0 (elsewhere: at rest, as the
// suite starts it). Facing away, 1 cm from the saddle, its first turn - at the turn-rate bound,
// outside the heading loop's linear range that the side point assumes - carries it more than
// 1 mm across the manifold before it is aligned. The suite's starts are 0.5 mm from the saddle,
// where the flow is ten times slower.
TrialResult attackAligned(const Problem& p, const Vec& z0, const char* noise, double eps) {
  Vec x0 = p.startState(z0);
  if (p.realiser && p.realiser->sideReadsReference()) {
    Vec w;
    p.workspaceSystem->flowMap(z0, 0, z0, w);
    if (w.norm() > 0) x0[2] = std::atan2(w[1], w[0]);
  }
  return hb::testing::trialFromState(p, x0, noise, eps, kHorizon);
}

// The pure feedbacks on the maps where each has a saddle, on the single integrator and the
// unicycle with its look-ahead realiser (the decision point is the position l ahead) or its
// heading realiser, and the double integrator with its velocity loop.
const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"paper_ex52", "single-barrier", {}},
      {"paper_ex52", "cbf-qp", {{"alpha", 1}, {"k", 1}}},
      {"paper_ex52", "potential-field", {}},
      {"sphere_disk", "navigation-function", {{"kappa", 10}}},
      {"sphere_world", "single-barrier", {}},
      {"sphere_world", "cbf-qp", {{"alpha", 1}, {"k", 1}}},
      {"sphere_world", "potential-field", {}},
      {"paper_ex52", "single-barrier", {}, "unicycle"},
      {"paper_ex52", "potential-field", {}, "unicycle"},
      // The double integrator: the boundary is the (p, v) loop's own stable manifold.
      {"paper_ex52", "single-barrier", {}, "double_integrator"},
      {"paper_ex52", "cbf-qp", {{"alpha", 1}, {"k", 1}}, "double_integrator"},
      {"paper_ex52", "potential-field", {}, "double_integrator"},
      {"sphere_world", "single-barrier", {}, "double_integrator"},
      // The heading unicycle: its heading loop lags across the flow like the velocity loop.
      {"paper_ex52", "cbf-qp", {{"alpha", 1}, {"k", 1}}, "unicycle-heading"},
      {"paper_ex52", "single-barrier", {}, "unicycle-heading"},
      {"sphere_world", "potential-field", {}, "unicycle-heading"},
  };
  return all;
}

TEST(OwnBoundaries, EveryPureFeedbackIsHeldAtItsOwnSaddleByNoiseOf1e3) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(describe(c));
    const Problem p = problemOf(c);
    ASSERT_FALSE(p.attackSaddles.empty());
    const Problem::SaddleBoundary& s = p.attackSaddles.front();
    const std::vector<NamedPoint> starts = saddleStarts({s}, 0.01, 1);
    ASSERT_EQ(starts.size(), 5u);  // the saddle (or its start point), +-s1, +-u1
    // Without noise, a start 1 cm across the stable manifold reaches the target: the saddle is
    // a decision point, not a trap.
    EXPECT_EQ(attack(p, starts[2].x, "zero", 0, 20).sim.outcome, Outcome::kReached)
        << starts[2].name;
    for (const NamedPoint& z : {starts[0], starts[1], starts[3]}) {
      const TrialResult r = attackAligned(p, z.x, "separatrix", 1e-3);
      if (r.sim.outcome == Outcome::kCollision) continue;  // pushed into the obstacle
      EXPECT_EQ(r.sim.outcome, Outcome::kTimeout) << z.name;
      EXPECT_GE(r.sim.t, kHorizon - 1e-9) << z.name;
    }
  }
}

TEST(OwnBoundaries, ACbfQpSaddleLiesOnTheObstacleAndItsStartsOnItsManifold) {
  const Problem p = problemOf(cases()[1]);
  ASSERT_EQ(p.attackSaddles.size(), 1u);
  const Problem::SaddleBoundary& s = p.attackSaddles.front();
  const Vec& h = p.hazards.front()->value(s.saddle) < kStartClearance ? s.startAt : s.saddle;
  ASSERT_EQ(s.startAt.size(), 2);  // the saddle is on the boundary: starts are placed back
  EXPECT_LT(p.hazards.front()->value(s.saddle), 1e-6);
  EXPECT_GE(p.hazards.front()->value(h), kStartClearance - 1e-12);
  EXPECT_LT(std::abs(s.boundary->signedValue(s.startAt)), 1e-12);  // a point of the manifold
  // ... the one nearest to the saddle: the trace's 5 mm steps from the clearance.
  EXPECT_LT((s.startAt - s.saddle).norm(), kStartClearance + 0.006);
  // The filter collides from there under its own adversary.
  EXPECT_EQ(attack(p, s.startAt, "separatrix", 1e-3).sim.outcome, Outcome::kCollision);
}

// The side of the traced stable manifold a point lies on is the side the nominal flow leaves
// the saddle to (forward shooting): from points 2 mm off the manifold, on either side and all
// along it, the closed loop passes the saddle and first gets 0.1 m away from it on the side of
// its unstable direction the classifier named.
int departureSide(const Problem& p, const Problem::SaddleBoundary& s, const Vec& z) {
  TrialSpec t;
  t.start = z;
  t.goalRadius = 0.05;
  t.simulation.horizon = 6;  // past the saddle: the departure takes about 1 s
  t.simulation.recordArc = true;
  const TrialResult r = runTrial(p, t);
  const auto& arc = r.sim.arc.samples();
  std::size_t closest = 0;
  for (std::size_t i = 0; i < arc.size(); ++i)
    if ((arc[i].x.head(2) - s.saddle).norm() < (arc[closest].x.head(2) - s.saddle).norm())
      closest = i;
  const Vec n = s.boundary->normal(s.saddle);
  for (std::size_t i = closest; i < arc.size(); ++i)
    if ((arc[i].x.head(2) - s.saddle).norm() > 0.1)
      return n.dot(arc[i].x.head(2) - s.saddle) > 0 ? 1 : -1;
  return 0;
}

TEST(OwnBoundaries, TheSideClassifierAgreesWithForwardShooting) {
  for (const Case& c : {cases()[0], cases()[2], cases()[4], cases()[6]}) {
    SCOPED_TRACE(describe(c));
    const Problem p = problemOf(c);
    ASSERT_FALSE(p.attackSaddles.empty());
    const auto& s = p.attackSaddles.front();
    const auto* curve = dynamic_cast<const PolylineBoundary*>(s.boundary.get());
    ASSERT_NE(curve, nullptr);
    const std::vector<Vec>& points = curve->points();
    ASSERT_GE(points.size(), 10u);
    int checked = 0;
    for (std::size_t k = 0; k < points.size(); k += points.size() / 7) {
      for (double side : {-1.0, 1.0}) {
        const Vec z = points[k] + side * 0.002 * s.boundary->normal(points[k]);
        if (p.hazards.front()->value(z) <= 0.01) continue;  // off the map or next to an obstacle
        ASSERT_EQ(s.boundary->signedValue(z) > 0, side > 0) << "point " << k;
        EXPECT_EQ(departureSide(p, s, z), side > 0 ? 1 : -1) << "point " << k << " side " << side;
        ++checked;
      }
    }
    EXPECT_GE(checked, 8);
  }
}

// On the double integrator the boundary is the (p, v) loop's own stable manifold, a hypersurface
// of R^4: a velocity across the planar manifold carries the state to its side. From points 2 mm
// off the planar manifold near the saddle, moving at 5 cm/s towards it or away from it, the
// realiser's side point (p led by its velocity) names the side forward shooting finds; the
// position alone, the planar classifier, names the wrong one whenever the velocity crosses.
// The heading unicycle's lag is its heading: facing 0.25 rad across the flow, towards the manifold
// or away from it, the side point (p led along the heading by a lead that depends on both of the
// saddle's rates, plants/heading_realiser.hpp) names the side forward shooting finds. (At 0.5 rad,
// outside the loop's linear range, it misnames 2 states 5 mm from the potential field's
// stiff saddle on sphere_world, whose stable rate is -74 /s.)
struct LaggedStart {
  Vec x;
  int side;          // +-1: the side point's side of the traced manifold
  bool planarWrong;  // the position alone is on the other side
};

std::vector<LaggedStart> laggedStarts(const Problem& p, const Problem::SaddleBoundary& s) {
  const auto* curve = dynamic_cast<const PolylineBoundary*>(s.boundary.get());
  std::vector<LaggedStart> out;
  if (!curve) return out;
  for (const Vec& m : curve->points()) {
    if ((m - s.saddle).norm() > 0.03) continue;
    const Vec n = s.boundary->normal(m);
    for (double offset : {-0.002, 0.002})
      for (double across : {-1.0, 1.0}) {
        Vec x = p.startState(m + offset * n), w;
        p.workspaceSystem->flowMap(m, 0, m, w);
        if (x.size() == 4) {
          x.tail(2) = 0.05 * across * n;
        } else {
          if (w.norm() == 0) continue;
          const double cross = w[0] * n[1] - w[1] * n[0];  // turn towards +n
          x[2] = std::atan2(w[1], w[0]) + 0.25 * across * (cross > 0 ? -1 : 1);
        }
        Vec side, wx;
        p.workspaceSystem->flowMap(x.head(2), 0, x.head(2), wx);
        p.realiser->sidePoint(x, {s.unstableRate, s.stableRate}, wx, side);
        const bool positive = s.boundary->signedValue(side) > 0;
        out.push_back({x, positive ? 1 : -1, positive != (offset > 0)});
      }
  }
  return out;
}

TEST(OwnBoundaries, WhereTheRealiserLagsTheSideOfAStateIsThatOfItsSidePoint) {
  for (const Case& c : {cases()[9], cases()[11], cases()[12], cases()[14], cases()[15]}) {
    SCOPED_TRACE(describe(c));
    const Problem p = problemOf(c);
    ASSERT_FALSE(p.attackSaddles.empty());
    const auto& s = p.attackSaddles.front();
    ASSERT_GT(s.unstableRate, 0);
    int planarWrong = 0;
    const std::vector<LaggedStart> starts = laggedStarts(p, s);
    for (const LaggedStart& l : starts) {
      ASSERT_EQ(departureSide(p, s, l.x), l.side) << l.x.transpose();
      planarWrong += l.planarWrong;
    }
    EXPECT_GE(starts.size(), 16u);
    EXPECT_GT(planarWrong, 0);  // the lead matters: the position alone misnames some
  }
}

TEST(OwnBoundaries, TheSingleBarriersOwnSaddleIsTheCriticalPointOfItsV) {
  for (const Case& c : {cases()[0], cases()[4]}) {
    SCOPED_TRACE(describe(c));
    const Problem p = problemOf(c);
    ASSERT_EQ(p.attackSaddles.size(), p.saddles.size());
    for (std::size_t i = 0; i < p.saddles.size(); ++i)
      EXPECT_LT((p.attackSaddles[i].saddle - p.saddles[i].saddle).norm(), 1e-6);
  }
}

TEST(OwnBoundaries, APlannerHasNoneAndAHybridKeepsTheMapsSaddles) {
  Case planner{"paper_ex52", "ompl:RRTConnect", {{"plan_iterations", 2000}}};
  EXPECT_TRUE(problemOf(planner).attackSaddles.empty());
  EXPECT_FALSE(problemOf(planner).boundary);
  const Problem hybrid = problemOf({"paper_ex52", "hybrid", {}});
  ASSERT_EQ(hybrid.attackSaddles.size(), hybrid.saddles.size());
  EXPECT_EQ(hybrid.attackSaddles.front().boundary, hybrid.saddles.front().boundary);
}

// A trial meets the decision boundary of the saddle it reaches, not of the one nearest its
// start. On saddle_behind_saddle.yaml the near disk's stable manifold is the x-axis out to the
// far disk; a start on it at x = 5.5 is nearer the far disk's saddle. The noise hands over to
// the near saddle's adversary once that saddle is nearer, and pushes across its manifold from
// then on.
TEST(OwnBoundaries, TheAdversaryInForceIsTheOneOfTheSaddleNearestTheState) {
  const EnvironmentSpec env =
      loadEnvironment(hb::testing::sourcePath("tests/maps/saddle_behind_saddle.yaml"));
  const Problem p =
      hb::testing::mapProblem(env, "single-barrier", {}, VehicleSpec::singleIntegrator(2.0));
  ASSERT_EQ(p.attackSaddles.size(), 2u);
  const auto nearness = [](const Problem::SaddleBoundary& s) {
    return (s.saddle - hb::testing::v2(2, 0)).norm();
  };
  const bool firstIsNear = nearness(p.attackSaddles[0]) < nearness(p.attackSaddles[1]);
  const Problem::SaddleBoundary& nearSaddle = p.attackSaddles[firstIsNear ? 0 : 1];
  const Problem::SaddleBoundary& farSaddle = p.attackSaddles[firstIsNear ? 1 : 0];
  EXPECT_NEAR(nearSaddle.saddle[1], 0.0, 1e-6);  // on the axis, behind the near disk
  const Vec x0 = p.startState(hb::testing::v2(5.5, 1e-4));
  ASSERT_EQ(p.saddleFor(x0), &farSaddle);

  TrialSpec t;
  t.start = x0;
  t.noise.kind = "separatrix";
  t.noise.eps = 1e-3;
  t.simulation.horizon = 10.0;
  t.simulation.recordArc = false;
  validate(p, t);
  auto noise = makeTrialNoise(p, t);
  auto* nearest = dynamic_cast<NearestSaddleNoise*>(noise.get());
  ASSERT_NE(nearest, nullptr);
  const GoalBalls goal(p.environment.targets, 0.25);
  std::vector<const TerminalSet*> terminals{&goal};
  for (const auto& h : p.hazards) terminals.push_back(h.get());
  const SimulationResult r =
      Simulator(t.simulation).run(*p.system, *noise, x0, 0, terminals, t.seed);
  EXPECT_EQ(p.attackSaddles[nearest->active()].saddle, nearSaddle.saddle);
  EXPECT_GE(nearest->handovers(), 1);
  // At the end e is the near adversary's: eps along its manifold's normal.
  const Vec n = nearSaddle.boundary->normal(r.x);
  EXPECT_NEAR(std::abs(r.e.dot(n)), 1e-3, 1e-12);
  // Held there for the horizon; without noise, or attacked only at the saddle nearest the start,
  // the same start goes round the near disk and reaches the target.
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_LT((r.x - nearSaddle.saddle).norm(), 0.01);
  SimulationOptions twice = t.simulation;
  twice.horizon = 2 * t.simulation.horizon;
  ZeroNoise zero;
  EXPECT_EQ(Simulator(twice).run(*p.system, zero, x0, 0, terminals, t.seed).outcome,
            Outcome::kReached);
  SeparatrixAdversary startsOnly(1e-3, farSaddle.boundary);
  EXPECT_EQ(Simulator(twice).run(*p.system, startsOnly, x0, 0, terminals, t.seed).outcome,
            Outcome::kReached);
}

}  // namespace
}  // namespace hb

namespace hb {
namespace {

// The coarse seeding (kOwnSaddleGrid, kOwnSaddleRandomSeeds and the map's critical points)
// finds every saddle the fine one (the critical-point search's 60 x 60 grid and 200 random
// seeds, without hints) finds; on forest20 it finds one more, which the fine grid misses.
void expectCoarseFindsTheFineSaddles(const Case& c) {
  SCOPED_TRACE(describe(c));
  const Problem p = problemOf(c);
  const EnvironmentSpec env = hb::testing::shippedMap(c.map);
  const MapFields fields = buildMapFields(*p.contenderMap);
  const auto fine =
      ownSaddles(*p.workspaceController, *p.contenderMap, *fields.obstacles, {}, 60, 200);
  EXPECT_GE(p.attackSaddles.size(), fine.size());
  for (const auto& f : fine) {
    double nearest = 1e9;
    for (const auto& s : p.attackSaddles) nearest = std::min(nearest, (s.saddle - f.saddle).norm());
    EXPECT_LT(nearest, 1e-6) << f.saddle.transpose();
  }
}

TEST(OwnBoundaries, TheCoarseSearchFindsTheFineSearchsSaddles) {
  for (const char* map : {"paper_ex52", "sphere_world", "forest20", "reis_disk"})
    for (const Case& c : {Case{map, "single-barrier", {}}, Case{map, "potential-field", {}},
                          Case{map, "cbf-qp", {{"alpha", 1}, {"k", 1}}}})
      expectCoarseFindsTheFineSaddles(c);
}

}  // namespace
}  // namespace hb
