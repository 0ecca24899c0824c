// OMPL planning in R^3 (planners/ompl_planner3d.hpp) on a closed-form sphere field: a valid path
// from behind the ball to the target (every tracked point and the densely sampled segments clear
// by the margin, inside the bounds, ends at start and goal), the same seed giving the same path
// bit for bit for RRTConnect, RRTstar and InformedRRTstar under an iteration budget, invalid
// starts named, and a plan-and-track trial (runPlanAndTrack3d) reaching the target within the
// speed bound without collision.
#include "planners/ompl_planner3d.hpp"

#include <gtest/gtest.h>

#include "planners/plan_supervisor3d.hpp"
#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

PlannerSpec spec(const std::string& name) {
  PlannerSpec s;
  s.name = name;
  s.iterationBudget = 3000;
  s.timeBudget = 30.0;
  s.clearanceMargin = 0.05;
  return s;
}

TEST(OmplPlanner3d, ValidPathAroundTheBallSameSeedSamePath) {
  const EnvironmentSpec3d e = ballMap(true);
  const PlanningContext3d ctx = makePlanningContext3d(e, field(e));
  const Point3 start(-3, 0.05, -0.02);
  for (const std::string name : {"RRTConnect", "RRTstar", "InformedRRTstar"}) {
    const PlanResult3d a = plan3d(ctx, spec(name), start, 42);
    ASSERT_EQ(a.status, PlanStatus::kExact) << name << " " << a.failure;
    ASSERT_GE(a.path.size(), 2u);
    EXPECT_EQ(a.path.front(), start);
    EXPECT_LT((a.path.back() - e.target).norm(), 1e-6);
    for (const Point3& p : a.path) EXPECT_TRUE(isValidPoint3d(ctx, spec(name), p)) << name;
    EXPECT_GT(pathClearance(*ctx.obstacles, a.path, 1e-3), 0.05 - 1e-9) << name;
    EXPECT_GT(a.minClearance, 0.05 - 1e-9);
    EXPECT_GT(a.pathLength, 6.0);  // longer than the blocked straight line
    const PlanResult3d b = plan3d(ctx, spec(name), start, 42);
    ASSERT_EQ(a.path.size(), b.path.size()) << name;
    for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << name;
  }
}

TEST(OmplPlanner3d, InvalidStartAndGoalAreNamed) {
  const EnvironmentSpec3d e = ballMap();
  const PlanningContext3d ctx = makePlanningContext3d(e, field(e));
  EXPECT_EQ(plan3d(ctx, spec("RRTConnect"), Point3(0, 0, 1.0), 1).failure, "start_invalid");
  EXPECT_EQ(plan3d(ctx, spec("RRTConnect"), Point3(5, 0, 0), 1).failure, "start_invalid");
  PlanningContext3d bad = ctx;
  bad.goal = Point3(0.5, 0, 0);
  EXPECT_EQ(plan3d(bad, spec("RRTConnect"), Point3(-3, 0, 0), 1).failure, "goal_invalid");
  PlannerSpec s = spec("NoSuchPlanner");
  EXPECT_THROW(plan3d(ctx, s, Point3(-3, 0, 0), 1), std::invalid_argument);
}

TEST(OmplPlanner3d, PlanAndTrackReachesTheTarget) {
  const EnvironmentSpec3d e = ballMap(true);
  auto ctx = std::make_shared<const PlanningContext3d>(makePlanningContext3d(e, field(e)));
  PlannerSpec s = spec("RRTConnect");
  s.tracker.maxSpeed = 0.8;
  for (const Vec& x0 : genericStarts()) {
    const Collision3d collision(field(e));
    const GoalBalls goal({v3(3, 0, 0)}, 0.05);
    SimulationOptions o;
    o.horizon = 60;
    ZeroNoise noise;
    PlanRecord rec;
    const SimulationResult r = runPlanAndTrack3d(ctx, s, std::make_shared<SingleIntegrator>(3, 0.8),
                                                 noise, x0, {&goal, &collision}, o, 9, &rec);
    EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose();
    EXPECT_EQ(rec.status, "exact");
    EXPECT_EQ(rec.homotopySwitches, 0);
    EXPECT_GT(r.minTerminalValue[1], 0.0);
    EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
  }
}

}  // namespace
}  // namespace hb
