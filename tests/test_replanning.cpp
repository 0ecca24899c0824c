// The simulator's sampled supervisor (planning events, stop, mode reset, path length), homotopy
// classes of planar paths, and replanning from the measured y every T seconds on Example 5.2
// from the saddle-point starts: does measurement noise flip the planner's choice between passing
// above and below the disk?
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <thread>

#include "bench/cli/problem_loader.hpp"
#include "core/closed_loop.hpp"
#include "core/simulator.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "planners/homotopy.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/test_support.hpp"
#include "tests/test_systems.hpp"

using namespace hb;

namespace {

using hb::testing::v2;

// u = (1, 0) in mode 0, (0, 1) in mode 1.
class TwoDirections final : public Controller {
 public:
  std::string name() const override { return "two"; }
  int numModes() const override { return 2; }
  void control(const Vec&, int q, Vec& u) const override { u = q == 0 ? v2(1, 0) : v2(0, 1); }
};

class ScriptedSupervisor final : public Supervisor {
 public:
  double nextEventTime() const override { return next_; }
  Action onEvent(double t, const Vec&, const Vec& y, int) override {
    times.push_back(t);
    ys.push_back(y);
    next_ = t + 1.0;
    Action a;
    if (times.size() == 2) {
      a.kind = Action::Kind::kSetMode;
      a.mode = 1;
    }
    if (times.size() == 4) a.kind = Action::Kind::kStop;
    return a;
  }
  std::vector<double> times;
  std::vector<Vec> ys;

 private:
  double next_ = 0.0;
};

}  // namespace

TEST(Supervisor, EventsAtTheirTimesModeResetAndStop) {
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2), std::make_shared<TwoDirections>());
  BinaryNoise noise(0.01, 10.0, v2(0, 1));
  SimulationOptions o;
  o.horizon = 10.0;
  ScriptedSupervisor s;
  const SimulationResult r = Simulator(o).run(loop, noise, v2(0, 0), 0, {}, 1, &s);
  ASSERT_EQ(s.times.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.times[static_cast<std::size_t>(k)], k, 1e-12);
  EXPECT_NEAR(s.ys[0][1], 0.01, 1e-15);  // the measured y(0) = x0 + e(0)
  EXPECT_EQ(r.outcome, Outcome::kNoPlan);
  EXPECT_NEAR(r.t, 3.0, 1e-12);
  EXPECT_NEAR(r.x[0], 1.0, 1e-9);  // mode 0 for 1 s, then mode 1 for 2 s
  EXPECT_NEAR(r.x[1], 2.0, 1e-9);
  EXPECT_NEAR(r.stats.pathLength, 3.0, 1e-9);
  EXPECT_EQ(r.j, 0);  // a supervisor's mode reset is not a jump of the hybrid system
}

TEST(Supervisor, PathLengthWithoutSupervisorIsTheDistanceTravelled) {
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2), std::make_shared<TwoDirections>());
  ZeroNoise noise;
  SimulationOptions o;
  o.horizon = 2.5;
  const SimulationResult r = Simulator(o).run(loop, noise, v2(0, 0), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.stats.pathLength, 2.5, 1e-9);
  EXPECT_EQ(r.stats.supervisorEvents, 0);
}

namespace {

// Paths from (0, 0) to (3, 0) passing the paper map's disk (centre (1, 0)) above or below.
std::vector<Point2> around(double side) {
  return {Point2(0, 0), Point2(0.9, 0.1 * side), Point2(1.1, 0.1 * side), Point2(3, 0)};
}

}  // namespace

TEST(Homotopy, AboveAndBelowTheDiskDiffer) {
  const std::vector<Point2> disk{Point2(1, 0)};
  EXPECT_FALSE(sameHomotopyClass(around(1), around(-1), disk));
  EXPECT_EQ(loopWindings(around(1), around(-1), disk)[0], -1);
  EXPECT_EQ(loopWindings(around(-1), around(1), disk)[0], 1);
  std::vector<Point2> higher = around(1);
  higher[1].y() = 0.5;
  higher.insert(higher.begin() + 2, Point2(1.0, 0.7));
  EXPECT_TRUE(sameHomotopyClass(around(1), higher, disk));
  EXPECT_TRUE(sameHomotopyClass(around(-1), around(-1), disk));
  // Nearby starts: the closing segment a' -> a does not change the class.
  std::vector<Point2> shifted = around(1);
  shifted[0] = Point2(0.01, 0.02);
  EXPECT_TRUE(sameHomotopyClass(around(1), shifted, disk));
  EXPECT_FALSE(sameHomotopyClass(around(-1), shifted, disk));
  // An obstacle far away is enclosed by neither.
  EXPECT_TRUE(sameHomotopyClass(around(1), around(-1), {Point2(1, 5)}));
  // A loop around the disk twice winds twice.
  std::vector<Point2> square{Point2(0, -1), Point2(2, -1), Point2(2, 1), Point2(0, 1)};
  std::vector<Point2> twice = square;
  twice.insert(twice.end(), square.begin(), square.end());
  EXPECT_EQ(windingNumber(twice, Point2(1, 0)), 2);
}

namespace {

// The side on which a path passes the disk at x = 1: +1 above, -1 below, 0 if it does not
// cross x = 1 (the vehicle is already past the disk).
int side(const std::vector<Vec>& path) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec a = path[i], b = path[i + 1];
    if ((a.x() - 1) * (b.x() - 1) > 0 || a.x() == b.x()) continue;
    const double y = a.y() + (b.y() - a.y()) * (1 - a.x()) / (b.x() - a.x());
    return y > 0 ? 1 : -1;
  }
  return 0;
}

}  // namespace

// Replanning every 0.1 s from y under binary and separatrix noise, from each saddle-point start:
// every trial ends reached or with a named outcome, the switch count is the number of recorded
// plans marked switched, and it equals the number of changes of the side at which consecutive
// plans pass the disk (recomputed from the recorded paths, independently of the winding
// numbers). The counts are printed: they are the finding reported in planners/README.md.
// Under the sanitizers (tests/sanitizer_build.hpp) from 5 of the 9 starts (the saddle and +-10 mm
// along and across) with seed 1 only: the same supervisor, planner and homotopy code on fewer
// repetitions (30 trials instead of 108).
TEST(Replanning, HomotopySwitchesFromTheSaddleStarts) {
  hb::testing::noteReducedSweep("5 of the 9 saddle starts, seed 1 only");
  const int startsPerSide = hb::testing::sweepSize(2, 1);
  const std::vector<std::uint64_t> seeds =
      hb::testing::sweepSize<std::vector<std::uint64_t>>({1, 2}, {1});
  const EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  const MapFields fields = buildMapFields(env);
  for (const char* planner : {"RRTConnect", "RRTstar"}) {
    ControllerSpec cs;
    cs.kind = std::string("ompl:") + planner;
    cs.params.set("plan_iterations", 500);
    cs.params.set("plan_time", 30);
    cs.params.set("replan_period", 0.1);
    const Problem p = makeMapProblem(env, fields, cs);
    int totalSwitches = 0, trials = 0, reached = 0, zeroNoiseSwitches = 0;
    // Binary noise across the map's saddle (a planner has no decision boundary of its own, so
    // the direction is given), uniform noise for the rest.
    const Vec across = p.saddles[0].boundary->normal(p.saddles[0].saddle);
    for (const NamedPoint& s : saddleStarts(p, 0.01, startsPerSide))
      for (const char* noise : {"zero", "binary", "uniform"})
        for (std::uint64_t seed : seeds) {
          TrialSpec t;
          t.start = s.x;
          t.noise.kind = noise;
          t.noise.direction = across;
          t.noise.eps = 1e-3;
          t.noise.tau = 0.05;
          t.seed = seed;
          t.simulation.recordArc = false;
          validate(p, t);
          const TrialResult r = runTrial(p, t);
          ++trials;
          ASSERT_TRUE(r.plan);
          const PlanRecord& rec = *r.plan;
          EXPECT_TRUE(r.sim.outcome == Outcome::kReached || r.sim.outcome == Outcome::kTimeout ||
                      r.sim.outcome == Outcome::kCollision)
              << toString(r.sim.outcome);
          reached += r.sim.outcome == Outcome::kReached;
          EXPECT_EQ(rec.replans + 1, static_cast<int>(rec.plans.size()));
          EXPECT_GT(rec.replans, 5);  // the trial lasts > 0.5 s
          int marked = 0, sideChanges = 0, last = 0;
          for (const PlanSummary& ps : rec.plans) {
            marked += ps.switched;
            const int sd = side(ps.result.path);
            if (sd != 0 && last != 0 && sd != last) ++sideChanges;
            if (sd != 0) last = sd;
          }
          EXPECT_EQ(rec.homotopySwitches, marked);
          EXPECT_EQ(rec.homotopySwitches, sideChanges) << planner << " " << s.name << " " << noise;
          totalSwitches += rec.homotopySwitches;
          if (std::string(noise) == "zero") zeroNoiseSwitches += rec.homotopySwitches;
        }
    std::printf("%s: %d trials, %d reached, %d homotopy switches (%d of them without noise)\n",
                planner, trials, reached, totalSwitches, zeroNoiseSwitches);
    EXPECT_EQ(reached, trials) << planner;
  }
}

// A whole replanning trial depends only on its seed: the same trial run twice and twice more
// concurrently (sharing one const Problem) gives the same arc, outcome and plans (for planners
// that are reproducible: not BIT*, PRM, PRM*; see planners/README.md).
TEST(Replanning, TrialsAreDeterministicAcrossThreads) {
  const EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  const MapFields fields = buildMapFields(env);
  for (const char* planner : {"RRTConnect", "RRTstar"}) {
    ControllerSpec cs;
    cs.kind = std::string("ompl:") + planner;
    cs.params.set("plan_iterations", 400);
    cs.params.set("plan_time", 30);
    cs.params.set("replan_period", 0.25);
    const Problem p = makeMapProblem(env, fields, cs);
    TrialSpec t;
    t.start = v2(0.6008449, 0.0);
    t.noise.kind = "uniform";
    t.noise.eps = 1e-3;
    t.seed = 77;
    const TrialResult a = runTrial(p, t);
    std::array<TrialResult, 3> c;
    {
      std::vector<std::thread> threads;
      for (auto& r : c) threads.emplace_back([&] { r = runTrial(p, t); });
      for (auto& th : threads) th.join();
    }
    for (const TrialResult& b : c) {
      EXPECT_EQ(a.sim.outcome, b.sim.outcome) << planner;
      EXPECT_EQ(a.sim.t, b.sim.t) << planner;
      EXPECT_EQ(a.sim.x, b.sim.x) << planner;
      EXPECT_EQ(a.sim.j, b.sim.j) << planner;
      EXPECT_EQ(a.sim.arc.samples().size(), b.sim.arc.samples().size()) << planner;
      EXPECT_EQ(a.plan->homotopySwitches, b.plan->homotopySwitches) << planner;
      ASSERT_EQ(a.plan->plans.size(), b.plan->plans.size()) << planner;
      for (std::size_t k = 0; k < a.plan->plans.size(); ++k)
        EXPECT_EQ(a.plan->plans[k].result.path, b.plan->plans[k].result.path) << planner << k;
    }
    EXPECT_EQ(a.sim.outcome, Outcome::kReached) << planner;
  }
}
