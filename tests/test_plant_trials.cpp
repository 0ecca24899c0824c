// Whole trials of the realised contenders on the plants, on the paper's Example 5.2 map: the
// realised single barrier on the unicycle reaches the target from every named start, collisions
// are the vehicle body's (not the look-ahead point's), the plant's input bounds hold along the
// recorded arcs, and trials are bit-for-bit the same on one thread and on two.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/simulator.hpp"
#include "core/unicycle.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

const EnvironmentSpec& paperMap() {
  static const EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  return env;
}

VehicleSpec vehicle(const std::string& plant, const std::string& realiser = "") {
  VehicleSpec v;
  v.plant = plant;
  v.maxSpeed = 2.0;
  v.realiser = realiser;
  if (plant == "unicycle") {
    v.settings.set("max_turn_rate", 4.0);
    v.settings.set("look_ahead", 0.05);
  }
  if (plant == "double_integrator") v.settings.set("max_accel", 4.0);
  return v;
}

// The problem of `kind` on paper_ex52 for vehicle `v`, built once per (plant, realiser, kind).
const Problem& problem(const VehicleSpec& v, const std::string& kind) {
  static std::map<std::string, Problem> cache;
  const std::string key = v.plant + "/" + v.realiser + "/" + kind;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const EnvironmentSpec& env = paperMap();
  ControllerSpec spec;
  spec.kind = kind;
  return cache.emplace(key, makeMapProblem(env, buildMapFields(contenderMap(env, v)), spec, v))
      .first->second;
}

// The four vehicles the plants suite runs.
std::vector<VehicleSpec> vehicles() {
  return {vehicle("single_integrator"), vehicle("unicycle", "look_ahead"),
          vehicle("unicycle", "heading"), vehicle("double_integrator")};
}

std::string label(const VehicleSpec& v) {
  return v.plant + (v.realiser.empty() ? "" : ":" + v.realiser);
}

TrialSpec noiseless(const Vec& start) {
  TrialSpec t;
  t.start = start;
  t.goalRadius = 0.1;
  t.simulation.horizon = 30.0;
  return t;
}

// Every named start off the symmetry axis y = 0 reaches the target. x0_5 = (0.2, 0) lies on
// the axis, the stable manifold of the single barrier's saddle: without noise the single
// integrator and the unicycle facing the target both stay on it and converge to the saddle (the
// paper uses x0_5 for the hybrid controller), so there the test asks for the single
// integrator's outcome.
TEST(PlantTrials, RealisedSingleBarrierOnTheUnicycleReachesTheTargetFromEveryStart) {
  const Problem& p = problem(vehicle("unicycle", "look_ahead"), "single-barrier");
  const Problem& si = problem(vehicle("single_integrator"), "single-barrier");
  ASSERT_EQ(p.plant->stateDim(), 3);
  ASSERT_EQ(paperMap().starts.size(), 5u);
  int reached = 0;
  for (const NamedStart& s : paperMap().starts) {
    const Vec x0 = p.startState(Vec(s.position));
    ASSERT_EQ(x0.size(), 3);
    EXPECT_NEAR((p.decisionPoint(x0) - Vec(s.position)).norm(), 0.0, 1e-12);
    TrialSpec t = noiseless(x0);
    t.simulation.recordArc = false;
    const TrialResult r = runTrial(p, t);
    // The body kept clear of the disk all the way (hazards[0]: the collision set).
    EXPECT_GT(r.sim.minTerminalValue.at(1), 0.0) << s.name;
    if (s.position.y() == 0.0) {
      t.start = si.startState(Vec(s.position));
      EXPECT_EQ(r.sim.outcome, runTrial(si, t).sim.outcome) << s.name;
      continue;
    }
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << s.name << " ended " << toString(r.sim.outcome);
    EXPECT_LE((r.sim.x.head(2) - p.environment.targets.front()).norm(), 0.1 + 1e-9) << s.name;
    ++reached;
  }
  EXPECT_EQ(reached, 4);
}

TEST(PlantTrials, CollisionIsTheBodysNotTheLookAheadPointsAtRest) {
  const Problem& p = problem(vehicle("unicycle", "look_ahead"), "single-barrier");
  ASSERT_FALSE(p.hazards.empty());
  const TerminalSet& collision = *p.hazards[0];
  // Body at the disk's centre facing +x: the look-ahead point, 0.05 m ahead, is 0.0146 m clear
  // of the 0.0354 m disk.
  Vec x(3);
  x << 1.0, 0.0, 0.0;
  const Vec z = p.decisionPoint(x);
  Vec zAsBody(3);
  zAsBody << z[0], z[1], 0.0;
  EXPECT_GT(collision.value(zAsBody), 0.01);  // the point alone would be free
  EXPECT_LT(collision.value(x), 0.0);         // the body is inside
}

TEST(PlantTrials, ABodyReversingIntoTheDiskCollidesWhileItsLookAheadPointIsFree) {
  const Problem& p = problem(vehicle("unicycle", "look_ahead"), "single-barrier");
  // The body 0.2 m above the disk facing +y, driven backwards at 1 m/s: it reaches the disk at
  // y = r = 0.0354 after 0.1646 s, when its look-ahead point is 0.05 m above it and free.
  struct Reverse final : Controller {
    std::string name() const override { return "reverse"; }
    void control(const Vec&, int, Vec& u) const override {
      u.resize(2);
      u << -1.0, 0.0;
    }
  };
  const ClosedLoop loop(p.plant, std::make_shared<Reverse>());
  std::vector<const TerminalSet*> terminals;
  for (const auto& h : p.hazards) terminals.push_back(h.get());
  SimulationOptions opt;
  opt.horizon = 1.0;
  ZeroNoise noise;
  Vec x0(3);
  x0 << 1.0, 0.2, M_PI / 2;
  const SimulationResult r = Simulator(opt).run(loop, noise, x0, 0, terminals, 1);
  const double radius = paperMap().obstacles.front().radius;
  ASSERT_EQ(r.outcome, Outcome::kCollision) << toString(r.outcome);
  EXPECT_NEAR(r.t, 0.2 - radius, 1e-6);
  EXPECT_NEAR(r.x[1], radius, 1e-6);
  EXPECT_GT(p.hazards[0]->value(p.decisionPoint(r.x)), 0.04);
}

// Chord speeds of consecutive flow samples: never above the plant's bounds (a chord is no
// longer than the arc, so the bound on the velocity bounds it).
void expectBoundsHold(const VehicleSpec& v, const HybridArc& arc, const std::string& what) {
  const auto& s = arc.samples();
  ASSERT_GT(s.size(), 10u) << what;
  const double tol = 1 + 1e-6;
  for (size_t k = 1; k < s.size(); ++k) {
    const double dt = s[k].t - s[k - 1].t;
    if (s[k].j != s[k - 1].j || dt < 1e-9) continue;
    const double speed = (s[k].x.head(2) - s[k - 1].x.head(2)).norm() / dt;
    ASSERT_LE(speed, v.maxSpeed * tol) << what << " t " << s[k].t;
    if (v.plant == "unicycle") {
      ASSERT_LE(std::abs(s[k].x[2] - s[k - 1].x[2]) / dt,
                v.settings.numbers().at("max_turn_rate") * tol)
          << what << " t " << s[k].t;
    }
    if (v.plant == "double_integrator") {
      ASSERT_LE((s[k].x.tail(2) - s[k - 1].x.tail(2)).norm() / dt,
                v.settings.numbers().at("max_accel") * tol)
          << what << " t " << s[k].t;
      ASSERT_LE(s[k].x.tail(2).norm(), v.maxSpeed * tol) << what << " t " << s[k].t;
    }
  }
}

TEST(PlantTrials, InputBoundsHoldAlongRecordedArcs) {
  for (const VehicleSpec& v : vehicles())
    for (const std::string kind : {"single-barrier", "hybrid"}) {
      const Problem& p = problem(v, kind);
      for (const NamedStart& s : paperMap().starts) {
        TrialSpec t = noiseless(p.startState(Vec(s.position)));
        t.noise.kind = "uniform";
        t.noise.eps = 0.005;
        if (v.plant == "unicycle") t.noise.channels = {{"heading", 0.02}};
        if (v.plant == "double_integrator") t.noise.channels = {{"velocity", 0.02}};
        const TrialResult r = runTrial(p, t);
        expectBoundsHold(v, r.sim.arc, label(v) + " " + kind + " " + s.name);
      }
    }
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(const Vec& a, const Vec& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!sameBits(a[i], b[i])) return false;
  return true;
}

void expectIdentical(const SimulationResult& a, const SimulationResult& b, const std::string& w) {
  EXPECT_EQ(a.outcome, b.outcome) << w;
  EXPECT_TRUE(sameBits(a.t, b.t)) << w;
  EXPECT_EQ(a.j, b.j) << w;
  EXPECT_EQ(a.q, b.q) << w;
  EXPECT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.e, b.e)) << w;
  ASSERT_EQ(a.minTerminalValue.size(), b.minTerminalValue.size()) << w;
  for (size_t i = 0; i < a.minTerminalValue.size(); ++i)
    EXPECT_TRUE(sameBits(a.minTerminalValue[i], b.minTerminalValue[i])) << w;
  EXPECT_EQ(a.stats.steps, b.stats.steps) << w;
  EXPECT_EQ(a.stats.rhsEvaluations, b.stats.rhsEvaluations) << w;
  EXPECT_EQ(a.stats.noiseSwitches, b.stats.noiseSwitches) << w;
  EXPECT_TRUE(sameBits(a.stats.pathLength, b.stats.pathLength)) << w;
  const auto &sa = a.arc.samples(), &sb = b.arc.samples();
  ASSERT_EQ(sa.size(), sb.size()) << w;
  for (size_t k = 0; k < sa.size(); ++k) {
    ASSERT_TRUE(sameBits(sa[k].t, sb[k].t) && sa[k].j == sb[k].j && sa[k].q == sb[k].q &&
                sameBits(sa[k].x, sb[k].x) && sameBits(sa[k].y, sb[k].y) &&
                sameBits(sa[k].e, sb[k].e))
        << w << " sample " << k;
  }
}

TEST(PlantTrials, TrialsAreBitIdenticalOnOneAndOnTwoThreads) {
  for (const VehicleSpec& v : vehicles()) {
    struct Job {
      const Problem* p;
      TrialSpec t;
      std::string what;
    };
    std::vector<Job> jobs;
    for (const std::string kind : {"single-barrier", "hybrid"}) {
      const Problem& p = problem(v, kind);
      for (const NamedStart& s : paperMap().starts)
        for (std::uint64_t seed : {3u, 4u}) {
          TrialSpec t = noiseless(p.startState(Vec(s.position)));
          t.simulation.horizon = 10.0;
          t.noise.kind = "uniform";
          t.noise.eps = 0.01;
          if (v.plant == "unicycle") t.noise.channels = {{"heading", 0.05}};
          if (v.plant == "double_integrator") t.noise.channels = {{"velocity", 0.05}};
          t.seed = seed;
          jobs.push_back({&p, t, label(v) + " " + kind + " " + s.name});
        }
    }
    std::vector<SimulationResult> one(jobs.size()), two(jobs.size());
    for (size_t i = 0; i < jobs.size(); ++i) one[i] = runTrial(*jobs[i].p, jobs[i].t).sim;
    auto worker = [&](size_t first) {
      for (size_t i = first; i < jobs.size(); i += 2) two[i] = runTrial(*jobs[i].p, jobs[i].t).sim;
    };
    std::thread a(worker, 0), b(worker, 1);
    a.join();
    b.join();
    for (size_t i = 0; i < jobs.size(); ++i) expectIdentical(one[i], two[i], jobs[i].what);
  }
}

}  // namespace
}  // namespace hb
