// Example 5.1 of the paper: regulation to A = {(-1, 0), (1, 0)} by the switching rule and by the
// hybrid controller H_c (mu = 2, lambda = 0.7, gamma = 0.5), with and without noise.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "experiment/tolerance_sweep.hpp"
#include "experiment/trial.hpp"
#include "test_systems.hpp"

namespace hb {
namespace {

using testing::v2;

Problem problem(const std::string& kind) {
  ControllerSpec spec;
  spec.kind = kind;
  if (kind == "hybrid") {
    spec.params.set("mu", 2.0);
    spec.params.set("lambda", 0.7);
    spec.params.set("gamma", 0.5);
  }
  return makeExample51(spec);
}

TrialSpec trial(const Vec& start, const std::string& noise, double eps, double horizon = 20.0) {
  TrialSpec t;
  t.start = start;
  t.noise.kind = noise;
  t.noise.eps = eps;
  t.noise.tau = 0.01;
  t.simulation.horizon = horizon;
  t.goalRadius = std::max(0.05, 2 * eps);
  return t;
}

int nearestTarget(const Vec& x) {
  return x[0] < 0 ? 0 : 1;
}

// Half the gap between the boundaries of D_c^1 and D_c^2 on the x1 axis: the Apollonius circle
// |x - A1|^2 = c |x - A2|^2 (c = mu - lambda) crosses the axis at (sqrt c - 1) / (sqrt c + 1).
double halfJumpMargin(double mu, double lambda) {
  const double k = std::sqrt(mu - lambda);
  return (k - 1) / (k + 1);
}

TEST(Example51Switching, ConvergesWithoutNoiseToTheTargetOfItsSide) {
  const Problem p = problem("switching");
  for (double x1 : {0.0005, -0.0005, 0.7, -1.5}) {
    const TrialResult r = runTrial(p, trial(v2(x1, 1.0), "zero", 0.0));
    EXPECT_EQ(r.sim.outcome, Outcome::kReached) << x1;
    EXPECT_EQ(nearestTarget(r.sim.x), x1 >= 0 ? 1 : 0) << x1;
  }
}

TEST(Example51Switching, Theorem26AdversaryHoldsItAtTheDecisionBoundary) {
  const Problem p = problem("switching");
  const double eps = 1e-3;
  const TrialResult r = runTrial(p, trial(v2(0.0005, 1.0), "separatrix", eps));
  EXPECT_EQ(r.sim.outcome, Outcome::kTimeout);
  EXPECT_DOUBLE_EQ(r.sim.t, 20.0);
  double maxAbsX1 = 0.0;
  for (const ArcSample& s : r.sim.arc.samples()) maxAbsX1 = std::max(maxAbsX1, std::abs(s.x[0]));
  EXPECT_LE(maxAbsX1, eps);               // within eps of M = {x1 = 0} over the whole horizon
  EXPECT_LE(maxAbsX1, 0.5 * eps + 1e-9);  // in fact inside the hysteresis band
  // Far from both targets: it slides down M to the origin, halfway between them.
  EXPECT_GT(r.sim.minTerminalValue[0], 0.9);
  // Piecewise constant noise with finitely many switches, many of them.
  EXPECT_GT(r.sim.stats.noiseSwitches, 1000);
}

TEST(Example51Hybrid, Theorem26AdversaryDoesNotStopIt) {
  const Problem p = problem("hybrid");
  const TrialResult r = runTrial(p, trial(v2(0.0005, 1.0), "separatrix", 1e-3));
  EXPECT_EQ(r.sim.outcome, Outcome::kReached);
  EXPECT_EQ(r.sim.j, 0);
  EXPECT_LT(r.sim.t, 5.0);
}

TEST(Example51Hybrid, ReachesATargetFromRandomStartsUnderNoiseBelowItsMargin) {
  const Problem p = problem("hybrid");
  Rng rng(2024);
  for (const std::string noise : {"uniform", "gaussian", "binary", "mode-aware"}) {
    for (int i = 0; i < 25; ++i) {
      const Vec x0 = v2(rng.uniform(-2, 2), rng.uniform(-2, 2));
      TrialSpec t = trial(x0, noise, 0.05);
      t.mode = rng.below(2);  // either initial mode, also the "wrong" one
      t.seed = 100 + static_cast<std::uint64_t>(i);
      const TrialResult r = runTrial(p, t);
      EXPECT_EQ(r.sim.outcome, Outcome::kReached) << noise << " from " << x0.transpose();
    }
  }
}

TEST(Example51Hybrid, ModeAwareAdversaryAboveHalfTheJumpMarginMakesItChatter) {
  const Problem p = problem("hybrid");
  const double half = halfJumpMargin(2.0, 0.7);
  TrialSpec below = trial(v2(0, 0), "mode-aware", half - 2e-3);
  below.mode = 0;
  EXPECT_EQ(runTrial(p, below).sim.outcome, Outcome::kReached);
  TrialSpec above = trial(v2(0, 0), "mode-aware", half + 2e-3);
  above.mode = 0;
  const TrialResult r = runTrial(p, above);
  EXPECT_EQ(r.sim.outcome, Outcome::kChattering);
  EXPECT_EQ(r.sim.t, 0.0);  // the mode toggles at once: a Zeno solution at t = 0
}

TEST(Example51Hybrid, SetsAtTheTargetsAndJumpMap) {
  const Problem p = problem("hybrid");
  const Controller& c = *p.controller;
  // At A_q in mode q: in C (C_c^b) but, by the documented choice, not in D.
  EXPECT_LE(c.flowSetValue(v2(-1, 0), 0), 0.0);
  EXPECT_GT(c.jumpSetValue(v2(-1, 0), 0), 0.0);
  // Near A_2 in mode 1: in D; Q_c offers mode 2 only, scored by V_2.
  EXPECT_LE(c.jumpSetValue(v2(0.9, 0), 0), 0.0);
  ModeCandidates q;
  c.jumpModes(v2(0.9, 0), 0, q);
  ASSERT_EQ(q.size(), 1);
  EXPECT_EQ(q[0].q, 1);
  EXPECT_NEAR(q[0].score, 0.01, 1e-12);
  // The overlap band: D_c^1 starts where V_1 = 1.3 V_2, C_c^1 ends where V_1 = 2 V_2.
  const Vec inBand = v2(0.1, 0);  // V_1/V_2 = 1.21/0.81 = 1.49
  EXPECT_LE(c.jumpSetValue(inBand, 0), 0.0);
  EXPECT_LE(c.flowSetValue(inBand, 0), 0.0);
}

TEST(Example51Hybrid, RestingAtItsTargetDoesNotJump) {
  const Problem p = problem("hybrid");
  ZeroNoise noise;
  SimulationOptions o;
  o.horizon = 5.0;
  const SimulationResult r = Simulator(o).run(*p.system, noise, v2(-1.0 + 1e-9, 0), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.j, 0);
}

// The mode-aware sweep of the hybrid from both modes at x1 in {-0.03, 0, 0.03} on the x1 axis
// (and `extra` starts), over a 0.01 grid to 0.1 refined to `refine`, in a `horizon` s trial.
struct ModeAwareSweep {
  Problem p = problem("hybrid");
  TrialSpec base;
  std::vector<StartPoint> starts;
  ToleranceSweepOptions o;
  ModeAwareSweep(double horizon, double refine) {
    base = trial(v2(0, 0), "mode-aware", 0.0, horizon);
    base.goalRadius = 0.2;
    for (double x1 : {-0.03, 0.0, 0.03})
      for (int q = 0; q < 2; ++q) starts.push_back({v2(x1, 0.0), q});
    o.epsMax = 0.1;
    o.epsStep = 0.01;
    o.refine = refine;
    o.threads = 2;
  }
  ToleranceResult run(const std::vector<StartPoint>& from) const {
    return ToleranceSweep(p, base, from, o).run("mode-aware");
  }
};

TEST(Example51Hybrid, MeasuredModeAwareToleranceIsHalfTheJumpMargin) {
  const ModeAwareSweep sweep(10.0, 1e-4);
  const ToleranceResult r = sweep.run(sweep.starts);
  EXPECT_DOUBLE_EQ(r.gridTolerance, 0.06);
  EXPECT_DOUBLE_EQ(r.firstFailure, 0.07);
  EXPECT_NEAR(r.tolerance, halfJumpMargin(2.0, 0.7), 2e-4);
  EXPECT_EQ(r.trials, 6);
  EXPECT_EQ(r.nominalTrials, 6);
}

// A start the contender fails without noise is counted out, not scored as a noise-induced
// failure: one 1e6 m away cannot reach the target in a 7 s horizon (it takes 7.7 s), and the
// tolerance of the others stays half the jump margin.
TEST(Example51Hybrid, TheToleranceIsScoredOverTheTrialsThatSucceedWithoutNoise) {
  ModeAwareSweep sweep(7.0, 1e-3);
  const StartPoint far{v2(0.0, 1e6), -1};
  sweep.starts.push_back(far);
  const ToleranceResult r = sweep.run(sweep.starts);
  EXPECT_EQ(r.trials, 7);
  EXPECT_EQ(r.nominalTrials, 6);
  ASSERT_FALSE(r.rows.empty());
  EXPECT_EQ(r.rows.front().eps, 0.0);
  EXPECT_EQ(r.rows.front().successes, 6);  // the nominal row holds every trial
  EXPECT_EQ(r.rows.back().trials, 6);      // the noisy rows the nominal ones
  EXPECT_NEAR(r.tolerance, halfJumpMargin(2.0, 0.7), 1e-3);
  // With no nominal trial there is nothing to score.
  const ToleranceResult none = sweep.run({far});
  EXPECT_EQ(none.nominalTrials, 0);
  EXPECT_EQ(none.rows.size(), 1u);
  EXPECT_TRUE(toleranceJson(none).at("tolerance").is_null());
}

}  // namespace
}  // namespace hb
