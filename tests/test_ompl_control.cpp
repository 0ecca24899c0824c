// OMPL control planners for the unicycle (planners/ompl_control_planner.hpp): the closed-form
// propagation against an integration of the plant's dynamics, plans from the maps' starts
// within the iteration budget whose every propagated state is valid and whose controls stay in
// the unicycle's bounds and reproduce the states, reproducibility under a seed, the supervisor's
// dispatch (a control plan starts from the measured heading), and the contenders' refusal of
// plants other than the unicycle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "construction/map_fields.hpp"
#include "contenders/contender_registry.hpp"
#include "core/unicycle.hpp"
#include "environments/environment_loader.hpp"
#include "planners/ompl_control_planner.hpp"
#include "planners/plan_supervisor.hpp"
#include "tests/test_support.hpp"

using namespace hb;

namespace {

struct Map {
  EnvironmentSpec env;
  MapFields fields;
  PlanningContext ctx;
};

Map loadMap(const std::string& name) {
  Map m;
  m.env = hb::testing::shippedMap(name);
  m.fields = buildMapFields(m.env);
  m.ctx = makePlanningContext(m.env, m.fields.obstacles);
  return m;
}

// Small budgets: the test runs under ASan in CI too. A cap far above what they need.
PlannerSpec controlSpec(const std::string& name, long iterations) {
  PlannerSpec s;
  s.family = PlannerFamily::kControl;
  s.name = name;
  s.iterationBudget = iterations;
  s.timeBudget = 60.0;
  s.unicycle = {0.0, 1.0, 4.0};  // no reverse, 1 m/s, 4 rad/s
  return s;
}

// Iterations per planner (planners/README.md has the success rates over seeds that led to
// them): RRT and KPIECE1 stop at their first solution, so a generous budget costs only the
// plans that need it; SST is anytime and uses its whole budget.
long budgetFor(const std::string& name) {
  if (name == "RRT") return 10000;
  if (name == "KPIECE1") return 100000;
  return 3000;
}

const std::vector<std::string> kPlanners = {"RRT", "KPIECE1", "SST"};

// The start of a map's start point, facing +x.
UnicycleState startState(const Map& m, std::size_t i) {
  const Point2 p = m.env.starts.at(i).position;
  return {p[0], p[1], 0.0};
}

void expectValidPlan(const Map& m, const PlannerSpec& spec, const UnicycleState& start,
                     const ControlPlanResult& r, const std::string& what) {
  ASSERT_EQ(r.result.status, PlanStatus::kExact) << what << ": " << r.result.failure;
  EXPECT_FALSE(r.result.timeCapHit) << what;
  ASSERT_FALSE(r.controls.empty()) << what;
  ASSERT_EQ(r.controls.size(), r.steps.size()) << what;
  // Every propagated state is valid, and the controls, integrated step by step in closed form
  // from the start, give those states (so the states are the unicycle's, not interpolations).
  UnicycleState x = start;
  std::size_t k = 0;
  EXPECT_LT((r.states.at(0) - start).head<2>().norm(), 1e-12) << what;
  for (std::size_t i = 0; i < r.controls.size(); ++i) {
    const UnicycleControl& u = r.controls[i];
    EXPECT_GE(u[0], spec.unicycle.minSpeed) << what;
    EXPECT_LE(u[0], spec.unicycle.maxSpeed) << what;
    EXPECT_LE(std::abs(u[1]), spec.unicycle.maxTurnRate) << what;
    EXPECT_GE(r.steps[i], 1) << what;
    EXPECT_LE(r.steps[i], static_cast<int>(maxControlSteps(spec))) << what;
    for (int j = 0; j < r.steps[i]; ++j) {
      x = unicycleArc(x, u[0], u[1], r.step);
      ASSERT_LT(++k, r.states.size()) << what;
      EXPECT_LT((r.states[k] - x).head<2>().norm(), 1e-9) << what << " state " << k;
      EXPECT_LT(std::abs(std::remainder(r.states[k][2] - x[2], 2 * M_PI)), 1e-9) << what;
    }
  }
  EXPECT_EQ(k + 1, r.states.size()) << what;
  for (const UnicycleState& s : r.states)
    EXPECT_TRUE(isValidPoint(m.ctx, spec, Point2(s[0], s[1]))) << what << " at " << s.transpose();
  EXPECT_LE((r.states.back().head<2>() - m.ctx.goal).norm(), goalTolerance(m.ctx, spec)) << what;
  // The tracked path: from the start to the goal, segments within the spacing, clear.
  const std::vector<Vec>& p = r.result.path;
  EXPECT_LT((p.front() - start.head<2>()).norm(), 1e-12) << what;
  EXPECT_LT((p.back() - m.ctx.goal).norm(), 1e-12) << what;
  for (std::size_t i = 1; i < p.size(); ++i)
    EXPECT_LE((p[i] - p[i - 1]).norm(), 0.01 * m.ctx.extent() + 1e-12) << what;
  EXPECT_GT(r.result.minClearance, 0.0) << what;
}

}  // namespace

TEST(OmplControl, ArcMatchesTheUnicycleDynamics) {
  // A circle at constant (v, omega) and a straight line, against RK4 on the plant's dynamics.
  const Unicycle plant(2.0, 3.0, true);
  for (const UnicycleControl& u : {UnicycleControl(1.5, 2.0), UnicycleControl(-1.0, -0.5),
                                   UnicycleControl(0.7, 0.0), UnicycleControl(0.0, 1.0)}) {
    const UnicycleState s0(0.3, -0.2, 0.9);
    const double t = 2.0;
    Vec x(3), k1, k2, k3, k4, uu(2);
    x << s0[0], s0[1], s0[2];
    uu << u[0], u[1];
    const int n = 20000;
    const double h = t / n;
    for (int i = 0; i < n; ++i) {
      plant.dynamics(x, uu, k1);
      plant.dynamics(x + 0.5 * h * k1, uu, k2);
      plant.dynamics(x + 0.5 * h * k2, uu, k3);
      plant.dynamics(x + h * k3, uu, k4);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const UnicycleState a = unicycleArc(s0, u[0], u[1], t);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], x[i], 1e-9) << u.transpose();
  }
  // The chord form near omega = 0 joins the straight line continuously.
  const UnicycleState s0(0, 0, 0.4);
  EXPECT_NEAR((unicycleArc(s0, 1, 1e-7, 1) - unicycleArc(s0, 1, 0, 1)).norm(), 0, 2e-7);
}

TEST(OmplControl, EveryPlannerPlansFromTheStartsOfPaperEx52) {
  const Map m = loadMap("paper_ex52");
  for (const std::string& name : kPlanners) {
    const PlannerSpec spec = controlSpec(name, budgetFor(name));
    for (std::size_t i = 0; i < m.env.starts.size(); ++i) {
      const UnicycleState start = startState(m, i);
      const ControlPlanResult r = planControl(m.ctx, spec, start, 7 + i);
      expectValidPlan(m, spec, start, r, name + " from " + m.env.starts[i].name);
    }
  }
}

TEST(OmplControl, EveryPlannerPlansThroughForest20) {
  const Map m = loadMap("forest20");
  for (const std::string& name : kPlanners) {
    PlannerSpec spec = controlSpec(name, budgetFor(name));
    for (std::size_t i : {std::size_t{0}, m.env.starts.size() / 2}) {
      const UnicycleState start = startState(m, i);
      const ControlPlanResult r = planControl(m.ctx, spec, start, 11 + i);
      expectValidPlan(m, spec, start, r, name + " from " + m.env.starts[i].name);
    }
  }
}

TEST(OmplControl, ReverseAndHeadingAreHonoured) {
  // With reverse the speeds may be negative, never beyond the bound; a start facing away from
  // the goal still plans (the first control turns or backs up).
  const Map m = loadMap("paper_ex52");
  PlannerSpec spec = controlSpec("RRT", budgetFor("RRT"));
  spec.unicycle = {-0.5, 0.5, 1.0};
  const UnicycleState start(0.0, 0.2, M_PI);
  const ControlPlanResult r = planControl(m.ctx, spec, start, 3);
  expectValidPlan(m, spec, start, r, "RRT with reverse");
  EXPECT_NEAR(std::remainder(r.states.front()[2] - M_PI, 2 * M_PI), 0.0, 1e-12);
}

TEST(OmplControl, SameSeedSamePathForEveryPlanner) {
  // Every control planner is single-threaded with every RNG seeded: the path depends only on
  // the seed (an iteration budget, never the clock, ends the plan). An RNG left to OMPL's
  // process-wide seed sequence would draw other seeds in the second plan. Another seed gives
  // another path, so the comparison is not vacuous.
  const Map m = loadMap("paper_ex52");
  const UnicycleState start = startState(m, 0);
  for (const std::string& name : kPlanners) {
    const PlannerSpec spec = controlSpec(name, budgetFor(name));
    const ControlPlanResult a = planControl(m.ctx, spec, start, 2);
    const ControlPlanResult b = planControl(m.ctx, spec, start, 2);
    const ControlPlanResult c = planControl(m.ctx, spec, start, 3);
    ASSERT_EQ(a.result.status, PlanStatus::kExact) << name;
    ASSERT_EQ(c.result.status, PlanStatus::kExact) << name;
    EXPECT_EQ(a.result.path, b.result.path) << name;
    EXPECT_EQ(a.states, b.states) << name;
    EXPECT_EQ(a.controls, b.controls) << name;
    EXPECT_NE(a.result.path, c.result.path) << name;
    // Three at once, as a suite's worker threads plan: nothing is drawn from OMPL's shared
    // seed sequence that would make concurrent plans swap seeds.
    std::vector<ControlPlanResult> concurrent(3);
    std::vector<std::thread> threads;
    for (auto& r : concurrent)
      threads.emplace_back([&, name] { r = planControl(m.ctx, spec, start, 2); });
    for (auto& t : threads) t.join();
    for (const auto& r : concurrent) EXPECT_EQ(r.result.path, a.result.path) << name;
  }
}

TEST(OmplControl, InvalidStartsAndSpecs) {
  const Map m = loadMap("paper_ex52");
  PlannerSpec spec = controlSpec("RRT", 100);
  spec.startRepair = 0.0;  // refuse every invalid start
  const ControlPlanResult inside = planControl(m.ctx, spec, UnicycleState(1, 0.07, 0), 1);
  EXPECT_EQ(inside.result.status, PlanStatus::kNone);  // 0.035 m from the disk
  EXPECT_EQ(inside.result.failure, "start_invalid");
  spec.startRepair = PlannerSpec().startRepair;
  const ControlPlanResult outside = planControl(m.ctx, spec, UnicycleState(9, 0, 0), 1);
  EXPECT_EQ(outside.result.failure, "start_invalid");
  spec.name = "RRTConnect";  // geometric only
  EXPECT_THROW(planControl(m.ctx, spec, startState(m, 0), 1), std::invalid_argument);
  spec.name = "RRT";
  spec.unicycle.maxTurnRate = INFINITY;
  EXPECT_THROW(planControl(m.ctx, spec, startState(m, 0), 1), std::invalid_argument);
  spec.unicycle = {-0.3, 1.0, 1.0};
  EXPECT_THROW(planControl(m.ctx, spec, startState(m, 0), 1), std::invalid_argument);
  spec.unicycle = {0.0, 1.0, 1.0};
  // A control spec is not for the geometric plan(), and a control plan needs a planar map.
  EXPECT_THROW(plan(m.ctx, spec, m.env.starts.front().position, 1), std::invalid_argument);
  PlanningContext spatial = m.ctx;
  spatial.lo = Vec::Constant(3, -1.0);
  spatial.hi = Vec::Constant(3, 1.0);
  spatial.goal = Vec::Zero(3);
  EXPECT_THROW(planControl(spatial, spec, startState(m, 0), 1), std::invalid_argument);
  spec.family = PlannerFamily::kGeometric;
  EXPECT_THROW(planControl(m.ctx, spec, startState(m, 0), 1), std::invalid_argument);
}

TEST(OmplControl, AStartInsideTheMarginIsRepairedKeepingItsHeading) {
  // 0.035 m from the disk (margin 0.05): the plan starts 0.015 m further out, with the measured
  // heading, and the tracked path at the measured position.
  const Map m = loadMap("paper_ex52");
  const PlannerSpec spec = controlSpec("RRT", budgetFor("RRT"));
  const UnicycleState measured(1, 0.035355339059327376 + 0.035, 2.0);
  const ControlPlanResult r = planControl(m.ctx, spec, measured, 3);
  ASSERT_EQ(r.result.status, PlanStatus::kExact) << r.result.failure;
  EXPECT_NEAR(r.result.startRepair, 0.015 + 1e-6 * m.ctx.extent(), 1e-9);
  ASSERT_FALSE(r.states.empty());
  EXPECT_NEAR(r.states.front()[1], measured[1] + r.result.startRepair, 1e-9);
  EXPECT_EQ(r.states.front()[2], measured[2]);
  EXPECT_EQ(r.result.path.front(), Vec(measured.head<2>()));
}

TEST(OmplControl, SupervisorPlansFromTheMeasuredHeading) {
  // The supervisor's first plan of a control spec is planControl from the measured (x, y,
  // theta) with the plan seed: the heading y[2] is used (another heading, another plan).
  const Map m = loadMap("paper_ex52");
  auto ctx = std::make_shared<const PlanningContext>(m.ctx);
  const PlannerSpec spec = controlSpec("RRT", budgetFor("RRT"));
  PathTracker tracker(spec.tracker, TrackedPath({ctx->goal}));
  PlanSupervisor sup(ctx, spec, tracker, 5);
  Vec y(3);
  y << 0.0, 0.2, 1.0;
  const Supervisor::Action a = sup.onEvent(0.0, y, y, 0);
  EXPECT_EQ(a.kind, Supervisor::Action::Kind::kSetMode);
  ASSERT_EQ(sup.record().status, "exact");
  const std::uint64_t seed = PlanSupervisor::planSeed(5, 0);
  const PlanResult same = planControl(*ctx, spec, UnicycleState(0.0, 0.2, 1.0), seed).result;
  const PlanResult turned = planControl(*ctx, spec, UnicycleState(0.0, 0.2, -2.0), seed).result;
  EXPECT_EQ(tracker.path().points(), same.path);
  EXPECT_NE(tracker.path().points(), turned.path);
}

TEST(OmplControl, ContendersAreRegisteredReproducibleAndRefuseOtherPlants) {
  const Map m = loadMap("paper_ex52");
  ContenderContext c;
  c.map = &m.env;
  c.fields = &m.fields;  // the default vehicle: the single integrator
  for (const std::string& name : kPlanners) {
    const std::string kind = "ompl-control:" + name;
    const ContenderType* t = ContenderRegistry::global().find(kind);
    ASSERT_NE(t, nullptr) << kind;
    EXPECT_EQ(t->family(), "ompl-control");
    EXPECT_EQ(t->irreproducible(), "") << kind;  // SameSeedSamePathForEveryPlanner measures it
    try {
      buildContender(kind, {}, c);
      ADD_FAILURE() << kind << " built for a single integrator";
    } catch (const NotApplicable& e) {
      EXPECT_NE(e.reason().find("unicycle"), std::string::npos) << e.what();
      EXPECT_NE(e.reason().find("single_integrator"), std::string::npos) << e.what();
    }
  }
}

TEST(OmplControl, ContenderPlansWithTheUnicyclesBounds) {
  // On a unicycle the contender builds a control spec with the vehicle's bounds: the speed the
  // tracker drives at, v >= 0 without reverse, and plan_turn_rate where the turn rate is
  // unbounded.
  const Map m = loadMap("paper_ex52");
  ContenderContext c;
  c.map = &m.env;
  c.fields = &m.fields;
  c.vehicle.plant = "unicycle";
  c.vehicle.maxSpeed = 2.0;
  c.vehicle.settings.set("reverse", 0);
  ParameterValues v;
  v.set("plan_turn_rate", 3.0);
  const ContenderBuild a = buildContender("ompl-control:SST", v, c);
  EXPECT_EQ(a.plannerSpec.family, PlannerFamily::kControl);
  EXPECT_EQ(a.plannerSpec.name, "SST");
  EXPECT_EQ(a.plannerSpec.unicycle.minSpeed, 0.0);
  EXPECT_EQ(a.plannerSpec.unicycle.maxSpeed, 2.0);
  EXPECT_EQ(a.plannerSpec.unicycle.maxTurnRate, 3.0);
  c.vehicle.settings.set("reverse", 1);
  c.vehicle.settings.set("max_turn_rate", 5.0);
  v.set("max_speed", 1.5);
  const ContenderBuild b = buildContender("ompl-control:RRT", v, c);
  EXPECT_EQ(b.plannerSpec.unicycle.minSpeed, -1.5);
  EXPECT_EQ(b.plannerSpec.unicycle.maxSpeed, 1.5);
  EXPECT_EQ(b.plannerSpec.unicycle.maxTurnRate, 5.0);
  EXPECT_NO_THROW(validate(b.plannerSpec));
  // The geometric planners' objective does not apply to a control path.
  ParameterValues bad;
  bad.setChoice("objective", "length");
  EXPECT_THROW(buildContender("ompl-control:RRT", bad, c), ParameterError);
}

// Not a check: the success counts and planning times of planners/README.md (run with
// --gtest_also_run_disabled_tests --gtest_filter='*SuccessRates'; about a minute).
TEST(OmplControl, DISABLED_SuccessRates) {
  for (const std::string map : {"paper_ex52", "forest20", "sphere_world", "hysteresis_rl"}) {
    const Map m = loadMap(map);
    for (const std::string& name : kPlanners) {
      for (long it : {1000L, 3000L, 10000L, 30000L}) {
        if (name == "SST" && it > 10000) continue;
        const PlannerSpec spec = controlSpec(name, it);
        int ok = 0, n = 0;
        double t = 0, len = 0;
        for (std::size_t i = 0; i < m.env.starts.size(); ++i) {
          for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const ControlPlanResult r = planControl(m.ctx, spec, startState(m, i), seed);
            ++n;
            t += r.result.planningTime;
            if (r.result.status == PlanStatus::kExact) {
              ++ok;
              len += r.result.pathLength;
            }
          }
        }
        std::printf("%s %s it=%ld exact %d/%d mean time %.4f s mean len %.3f\n", map.c_str(),
                    name.c_str(), it, ok, n, t / n, ok ? len / ok : 0.0);
        std::fflush(stdout);
      }
    }
  }
}
