// The hybrid controller on maps (one blocking-blade pair per saddle): with one pair it is the
// paper's H_c built from V_1, V_2 (checked against HybridLyapunovController on the same
// fields), and on a many-obstacle map it flips only the pair whose blade is nearest.
#include <gtest/gtest.h>

#include <filesystem>

#include "controllers/blade_hybrid_controller.hpp"
#include "core/rng.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

EnvironmentSpec map(const std::string& name) {
  return hb::testing::shippedMap(name);
}

TEST(BladeHybrid, WithOnePairItIsThePapersControllerOnVOneAndVTwo) {
  const EnvironmentSpec env = map("paper_ex52");
  const MapFields f = buildMapFields(env);
  ASSERT_EQ(f.wedges[0].size(), 1u);
  const HysteresisParameters h = mapHysteresis(env, {});
  const BladeHybridController blade(env.obstacles, {{f.wedges[0][0], f.wedges[1][0]}},
                                    env.vehicleRadius, env.target, f.barrier, h);
  std::vector<std::shared_ptr<const LyapunovFunction>> v;
  for (const auto& field : f.regionComplement)
    v.push_back(std::make_shared<BarrierLyapunov>(env.target, field, f.barrier));
  const HybridLyapunovController paper(v, h);
  ASSERT_EQ(blade.numModes(), 2);
  Rng rng(5);
  int inD = 0, inBand = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec y = v2(rng.uniform(-1, 4), rng.uniform(-1.5, 1.5));
    if (f.obstacles->clearance(Point2(y[0], y[1])).distance <= 0) continue;
    for (int q = 0; q < 2; ++q) {
      const double vq = paper.lyapunov(y, q);
      if (std::isfinite(vq))
        EXPECT_NEAR(blade.lyapunov(y, q), vq, 1e-9 * vq);
      else
        EXPECT_EQ(blade.lyapunov(y, q), vq);
      if (!std::isfinite(vq)) continue;
      const double hc = paper.flowSetValue(y, q), hd = paper.jumpSetValue(y, q);
      // Same sets: the sign functions agree in sign (and in value where a blade is nearest).
      EXPECT_EQ(blade.flowSetValue(y, q) <= 0, hc <= 0) << y.transpose() << " q" << q;
      EXPECT_EQ(blade.jumpSetValue(y, q) <= 0, hd <= 0) << y.transpose() << " q" << q;
      inD += hd <= 0;
      inBand += hd <= 0 && hc <= 0;
      Vec u1(2), u2(2);
      blade.control(y, q, u1);
      paper.control(y, q, u2);
      EXPECT_LT((u1 - u2).norm(), 1e-9 * (1 + u2.norm()));
    }
  }
  EXPECT_GT(inD, 100);    // the comparison covered the jump sets ...
  EXPECT_GT(inBand, 10);  // ... and their overlap with the flow sets
}

// On sphere_world (forest20's construction is refused: the trap search finds traps there, see
// tests/test_trap_search.cpp).
TEST(BladeHybrid, OnAMultiSaddleMapEachSaddleHasItsPairAndFlipsAreLocal) {
  const EnvironmentSpec env = map("sphere_world");
  const MapFields f = buildMapFields(env);
  ControllerSpec spec;
  spec.kind = "hybrid";
  const Problem p = makeMapProblem(env, f, spec);
  const auto& c = static_cast<const BladeHybridController&>(*p.controller);
  EXPECT_EQ(c.pairs(), static_cast<int>(p.saddles.size()));
  EXPECT_EQ(c.pairs(), 4);
  // Near a saddle its own pair is the one a jump flips, and a jump changes exactly one bit.
  for (const auto& s : p.saddles) {
    const int q = c.initialMode(s.saddle);
    const Vec y = s.saddle + 0.02 * s.boundary->normal(s.saddle);
    ModeCandidates out;
    for (int mode : {q, q ^ 1, q ^ (1 << 3)}) {
      c.jumpModes(y, mode, out);
      for (int i = 0; i < out.size(); ++i) {
        const int diff = out[i].q ^ mode;
        EXPECT_EQ(diff & (diff - 1), 0) << "one pair flipped";
        EXPECT_LT(out[i].score, c.lyapunov(y, mode));
      }
    }
  }
}

TEST(BladeHybrid, ReachesTheTargetFromSphereWorldsSaddleStartsUnderTheTheorem26Adversary) {
  const EnvironmentSpec env = map("sphere_world");
  const MapFields f = buildMapFields(env);
  ControllerSpec spec;
  spec.kind = "hybrid";
  const Problem hybrid = makeMapProblem(env, f, spec);
  spec.kind = "single-barrier";
  const Problem single = makeMapProblem(env, f, spec);
  int singleHeld = 0;
  for (std::size_t i = 0; i < hybrid.saddles.size(); ++i) {
    const auto& s = hybrid.saddles[i];
    Vec n = s.boundary->normal(s.saddle);
    const Vec start = s.saddle + 0.05 * Vec(v2(-n[1], n[0]));  // on the stable tangent
    TrialSpec t;
    t.start = start;
    t.noise.kind = "separatrix";
    t.noise.eps = 1e-3;
    t.simulation.horizon = 40;
    t.goalRadius = 0.1;
    const TrialResult h = runTrial(hybrid, t);
    EXPECT_EQ(h.sim.outcome, Outcome::kReached) << "saddle " << i;
    EXPECT_GT(h.sim.minTerminalValue[1], 0.0);
    singleHeld += runTrial(single, t).sim.outcome != Outcome::kReached;
  }
  EXPECT_GT(singleHeld, 0);  // the single barrier is held at some of them
}

}  // namespace
}  // namespace hb

namespace hb {
namespace {

// Every map shipped in environments/maps/ admits the hybrid construction, and from each of its
// named starts the hybrid controller reaches the target without noise and without collision.
// Under the sanitizers (tests/sanitizer_build.hpp) on three maps that take every branch: a valid
// construction run from its starts (paper_ex52, hysteresis_rl) and the refusal for a minimum of V
// (u_trap); the refusal for a trap found by simulation runs there on notch_trap and forest20 in
// tests/test_trap_search.cpp. forest20 alone is most of this test's cost.
TEST(BladeHybrid, RunsOnEveryShippedMap) {
  testing::noteReducedSweep("maps paper_ex52, hysteresis_rl, u_trap");
  int maps = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(hb::testing::sourcePath("environments/maps"))) {
    if (entry.path().extension() != ".yaml") continue;
    if (loadEnvironment(entry.path().string()).dimension() != 2)
      continue;  // 3-D maps: their own tests
    ++maps;
    if (!testing::sweptHere(entry.path().stem().string(),
                            {"paper_ex52", "hysteresis_rl", "u_trap"}))
      continue;
    const EnvironmentSpec env = loadEnvironment(entry.path().string());
    const MapFields f = buildMapFields(env);
    const HybridValidity v = checkHybridConstruction(env, f);
    // Refused, with the reason: forest20 (traps, tests/test_trap_search.cpp) and u_trap (the
    // U's pocket holds a minimum of V, as of Khatib's field: tests/test_potential_field.cpp).
    const std::string refusal = env.name == "forest20" ? "trap at"
                                : env.name == "u_trap" ? "has a minimum at (5.29"
                                                       : "";
    if (!refusal.empty()) {
      EXPECT_FALSE(v.valid);
      ASSERT_FALSE(v.reasons.empty());
      EXPECT_NE(v.reasons.front().find(refusal), std::string::npos) << v.reasons.front();
      continue;
    }
    EXPECT_TRUE(v.valid) << env.name << ": " << (v.reasons.empty() ? "" : v.reasons.front());
    ControllerSpec spec;
    spec.kind = "hybrid";
    const Problem p = makeMapProblem(env, f, spec);
    for (const NamedStart& s : env.starts) {
      TrialSpec t;
      t.start = v2(s.position.x(), s.position.y());
      t.simulation.horizon = 60;
      t.goalRadius = 0.1;
      const TrialResult r = runTrial(p, t);
      EXPECT_EQ(r.sim.outcome, Outcome::kReached) << env.name << " from " << s.name;
      EXPECT_GT(r.sim.minTerminalValue[1], 0.0) << env.name << " from " << s.name;
    }
  }
  EXPECT_EQ(maps, 9);
}

}  // namespace
}  // namespace hb
