// The simulator on systems whose solutions are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "core/simulator.hpp"
#include "test_systems.hpp"

namespace hb {
namespace {

using testing::BouncingBall;
using testing::LambdaSystem;
using testing::Rotation;
using testing::Timer;
using testing::v2;

SimulationOptions quiet(double horizon) {
  SimulationOptions o;
  o.horizon = horizon;
  return o;
}

TEST(BouncingBall, JumpTimesMatchClosedFormAndZenoIsChattering) {
  const BouncingBall ball(0.8);
  ZeroNoise noise;
  const double h0 = 1.0;
  SimulationOptions o = quiet(10.0);
  o.chattering = {50, 1e-3};
  const SimulationResult r = Simulator(o).run(ball, noise, v2(h0, 0.0), 0, {}, 1);

  const double g = ball.g(), e = ball.e();
  const double t1 = std::sqrt(2 * h0 / g);
  const double v1 = g * t1;
  const double tZeno = t1 + 2 * e * v1 / (g * (1 - e));
  const auto& jumps = r.arc.jumpTimes();
  ASSERT_GE(jumps.size(), 30u);
  double tk = t1, vk = v1;
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_NEAR(jumps[k], tk, 1e-8) << "jump " << k + 1;
    vk *= e;
    tk += 2 * vk / g;
  }
  // The jumps accumulate at tZeno; chattering is declared once 51 of them fit in 1 ms.
  EXPECT_EQ(r.outcome, Outcome::kChattering);
  EXPECT_LT(r.t, tZeno);
  EXPECT_GT(r.t, tZeno - 5e-3);
  EXPECT_LT(r.t, 10.0);
}

TEST(BouncingBall, WithoutChatteringLimitTheJumpLimitStopsIt) {
  const BouncingBall ball(0.5);
  ZeroNoise noise;
  SimulationOptions o = quiet(10.0);
  o.chattering = {1000000, 1e-12};
  o.maxJumps = 40;
  const SimulationResult r = Simulator(o).run(ball, noise, v2(1.0, 0.0), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kJumpLimit);
  EXPECT_EQ(r.j, 40);
}

TEST(Timer, JumpsExactlyEveryPeriodWithBothIntegrators) {
  for (IntegratorKind kind : {IntegratorKind::kRK4, IntegratorKind::kDormandPrince}) {
    const double T = 0.37;
    const Timer timer(T);
    ZeroNoise noise;
    SimulationOptions o = quiet(37.05);
    o.integrator.kind = kind;
    o.integrator.step = 0.05;
    Vec x0(1);
    x0 << 0.0;
    const SimulationResult r = Simulator(o).run(timer, noise, x0, 0, {}, 1);
    EXPECT_EQ(r.outcome, Outcome::kTimeout);
    ASSERT_EQ(r.arc.jumpTimes().size(), 100u);
    for (std::size_t k = 0; k < 100; ++k)
      EXPECT_NEAR(r.arc.jumpTimes()[k], (k + 1) * T, 1e-9 * (k + 1));
    const auto lengths = r.arc.flowLengths(r.t);
    ASSERT_EQ(lengths.size(), 101u);
    for (std::size_t k = 0; k < 100; ++k) EXPECT_NEAR(lengths[k], T, 1e-9);
  }
}

TEST(Timer, ArcHasTwoSamplesPerJumpOnTheHybridTimeDomain) {
  const Timer timer(0.5);
  ZeroNoise noise;
  Vec x0(1);
  x0 << 0.0;
  const SimulationResult r = Simulator(quiet(1.2)).run(timer, noise, x0, 0, {}, 1);
  ASSERT_EQ(r.j, 2);
  int jumpPairs = 0;
  const auto& s = r.arc.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_GE(s[i].t, s[i - 1].t);
    EXPECT_GE(s[i].j, s[i - 1].j);
    if (s[i].j == s[i - 1].j + 1) {
      ++jumpPairs;
      EXPECT_EQ(s[i].t, s[i - 1].t);
      EXPECT_NEAR(s[i - 1].x[0], 0.5, 1e-9);
      EXPECT_EQ(s[i].x[0], 0.0);
    }
  }
  EXPECT_EQ(jumpPairs, 2);
}

double rotationError(IntegratorKind kind, double step) {
  const Rotation rot(1.0);
  ZeroNoise noise;
  SimulationOptions o = quiet(2.0);
  o.integrator.kind = kind;
  o.integrator.step = step;
  o.recordArc = false;
  const Vec x0 = v2(1.0, 0.5);
  const SimulationResult r = Simulator(o).run(rot, noise, x0, 0, {}, 1);
  return (r.x - rot.exact(x0, 2.0)).norm();
}

TEST(Integrators, Rk4HasObservedOrderFour) {
  const double e1 = rotationError(IntegratorKind::kRK4, 0.1);
  const double e2 = rotationError(IntegratorKind::kRK4, 0.05);
  const double e3 = rotationError(IntegratorKind::kRK4, 0.025);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  EXPECT_NEAR(p1, 4.0, 0.15);
  EXPECT_NEAR(p2, 4.0, 0.15);
}

TEST(Integrators, DormandPrinceMeetsItsTolerance) {
  for (double rtol : {1e-6, 1e-9}) {
    const Rotation rot(3.0);
    ZeroNoise noise;
    SimulationOptions o = quiet(5.0);
    o.integrator.kind = IntegratorKind::kDormandPrince;
    o.integrator.rtol = rtol;
    o.integrator.atol = rtol * 1e-2;
    o.integrator.maxStep = 1.0;
    o.recordArc = false;
    const Vec x0 = v2(1.0, 0.0);
    const SimulationResult r = Simulator(o).run(rot, noise, x0, 0, {}, 1);
    const double err = (r.x - rot.exact(x0, 5.0)).norm();
    EXPECT_LT(err, 200 * rtol) << "rtol " << rtol;
    EXPECT_GT(err, 0.0);
    // Adaptive steps: far fewer than a fixed step of the same accuracy would need.
    EXPECT_LT(r.stats.steps, 2000);
  }
}

// x' = 1 on C = {x <= 1}, D = {x >= 2}: at x = 1 the state is in neither set.
TEST(Semantics, LeavingCOutsideDIsNoSolution) {
  const LambdaSystem sys(
      1, 1, [](const Vec&, int, const Vec&, Vec& d) { d = Vec::Ones(1); },
      [](const Vec& y, int) { return y[0] - 1.0; }, [](const Vec& y, int) { return 2.0 - y[0]; },
      [](const Vec& x, int q, const Vec&, JumpCandidates& out) { out.add(x, q, 0); });
  ZeroNoise noise;
  const SimulationResult r = Simulator(quiet(5.0)).run(sys, noise, Vec::Zero(1), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kNoSolution);
  EXPECT_NEAR(r.t, 1.0, 1e-9);
  EXPECT_GT(r.x[0], 1.0);
}

// Two modes, x' = 1 everywhere; C = {x <= 2}, D = {x >= 1} for q = 0 (overlap [1, 2]);
// the jump moves to mode 1 where C is everything and D empty.
LambdaSystem overlapSystem() {
  return LambdaSystem(
      1, 2, [](const Vec&, int, const Vec&, Vec& d) { d = Vec::Ones(1); },
      [](const Vec& y, int q) { return q == 0 ? y[0] - 2.0 : -1.0; },
      [](const Vec& y, int q) {
        return q == 0 ? 1.0 - y[0] : std::numeric_limits<double>::infinity();
      },
      [](const Vec& x, int, const Vec&, JumpCandidates& out) { out.add(x, 1, 0); });
}

TEST(Semantics, PriorityDecidesWhereCAndDOverlap) {
  const LambdaSystem sys = overlapSystem();
  ZeroNoise noise;
  SimulationOptions o = quiet(5.0);
  o.priority = Priority::kJumpsFirst;
  SimulationResult r = Simulator(o).run(sys, noise, Vec::Zero(1), 0, {}, 1);
  ASSERT_EQ(r.arc.jumpTimes().size(), 1u);
  EXPECT_NEAR(r.arc.jumpTimes()[0], 1.0, 1e-9);  // entry into D located
  o.priority = Priority::kFlowsFirst;
  r = Simulator(o).run(sys, noise, Vec::Zero(1), 0, {}, 1);
  ASSERT_EQ(r.arc.jumpTimes().size(), 1u);
  EXPECT_NEAR(r.arc.jumpTimes()[0], 2.0, 1e-9);  // exit from C located
}

TEST(Semantics, RandomPriorityIsSeededAndTakesBothBranches) {
  const LambdaSystem sys = overlapSystem();
  SimulationOptions o = quiet(5.0);
  o.priority = Priority::kRandom;
  // Start inside C n D so that the coin is tossed at t = 0.
  const Vec x0 = Vec::Constant(1, 1.5);
  int jumpedAtStart = 0;
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    ZeroNoise n1, n2;
    const auto a = Simulator(o).run(sys, n1, x0, 0, {}, seed);
    const auto b = Simulator(o).run(sys, n2, x0, 0, {}, seed);
    ASSERT_EQ(a.arc.jumpTimes(), b.arc.jumpTimes());
    ASSERT_EQ(a.arc.jumpTimes().size(), 1u);
    if (a.arc.jumpTimes()[0] == 0.0)
      ++jumpedAtStart;
    else
      EXPECT_NEAR(a.arc.jumpTimes()[0], 0.5, 1e-9);
  }
  EXPECT_GT(jumpedAtStart, 16);
  EXPECT_LT(jumpedAtStart, 48);
}

TEST(Semantics, JumpPolicyLeastScoreOrSeededRandom) {
  // Jump at x >= 0 into mode 1, 2 or 3 with scores 3, 1, 2; afterwards no more jumps.
  const LambdaSystem sys(
      1, 4, [](const Vec&, int, const Vec&, Vec& d) { d = Vec::Ones(1); },
      [](const Vec&, int) { return -1.0; },
      [](const Vec& y, int q) { return q == 0 ? -y[0] : std::numeric_limits<double>::infinity(); },
      [](const Vec& x, int, const Vec&, JumpCandidates& out) {
        out.add(x, 1, 3.0);
        out.add(x, 2, 1.0);
        out.add(x, 3, 2.0);
      });
  SimulationOptions o = quiet(0.1);
  ZeroNoise noise;
  EXPECT_EQ(Simulator(o).run(sys, noise, Vec::Zero(1), 0, {}, 1).q, 2);
  o.jumpPolicy = JumpPolicy::kRandom;
  std::array<int, 4> seen{};
  for (std::uint64_t s = 0; s < 300; ++s)
    ++seen[Simulator(o).run(sys, noise, Vec::Zero(1), 0, {}, s).q];
  EXPECT_EQ(seen[0], 0);
  for (int q = 1; q < 4; ++q) EXPECT_GT(seen[q], 60) << q;
}

TEST(Semantics, NonFiniteStateEndsTheSolution) {
  // x' = x^2 from 1 blows up at t = 1.
  const LambdaSystem sys(
      1, 1, [](const Vec& x, int, const Vec&, Vec& d) { d = x.array().square().matrix(); },
      [](const Vec&, int) { return -1.0; },
      [](const Vec&, int) { return std::numeric_limits<double>::infinity(); },
      [](const Vec&, int, const Vec&, JumpCandidates&) {});
  ZeroNoise noise;
  SimulationOptions o = quiet(5.0);
  o.integrator.step = 0.01;
  const SimulationResult r = Simulator(o).run(sys, noise, Vec::Ones(1), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kNonFinite);
  EXPECT_LT(r.t, 1.1);
}

TEST(Semantics, TerminalSetEntryIsLocatedAndMinimumTracked) {
  const Rotation rot(1.0);
  const GoalBalls goal({v2(0.0, 1.0)}, 0.1);
  ZeroNoise noise;
  const SimulationResult r = Simulator(quiet(10.0)).run(rot, noise, v2(1.0, 0.0), 0, {&goal}, 1);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  // The unit circle meets the ball of radius 0.1 around (0, 1) at angle pi/2 - 2 asin(0.05).
  EXPECT_NEAR(r.t, M_PI / 2 - 2 * std::asin(0.05), 1e-8);
  EXPECT_LE(r.minTerminalValue[0], 0.0);
  EXPECT_GT(r.minTerminalValue[0], -1e-8);
}

TEST(Semantics, TimeoutAtTheHorizon) {
  const Rotation rot(1.0);
  ZeroNoise noise;
  const SimulationResult r = Simulator(quiet(3.3)).run(rot, noise, v2(1.0, 0.0), 0, {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_DOUBLE_EQ(r.t, 3.3);
}

TEST(Semantics, NoiseChangesRestartTheIntegrator) {
  // x' = y = x + e with binary noise of hold 0.25: the arc must have samples at every change.
  const LambdaSystem sys(
      1, 1, [](const Vec&, int, const Vec& y, Vec& d) { d = -y; },
      [](const Vec&, int) { return -1.0; },
      [](const Vec&, int) { return std::numeric_limits<double>::infinity(); },
      [](const Vec&, int, const Vec&, JumpCandidates&) {});
  BinaryNoise noise(0.1, 0.25, Vec::Ones(1));
  SimulationOptions o = quiet(1.0);
  o.integrator.step = 0.1;
  const SimulationResult r = Simulator(o).run(sys, noise, Vec::Ones(1), 0, {}, 1);
  EXPECT_EQ(r.stats.noiseSwitches, 4);  // at 0.25, 0.5, 0.75, 1.0
  // Closed form: on each hold e is constant and x - (-e) decays like exp(-t).
  double x = 1.0, e = 0.1;
  for (int k = 0; k < 4; ++k) {
    x = -e + (x + e) * std::exp(-0.25);
    e = -e;
  }
  EXPECT_NEAR(r.x[0], x, 1e-6);
  int changes = 0;
  const auto& s = r.arc.samples();
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i].t == s[i - 1].t && s[i].e[0] != s[i - 1].e[0]) ++changes;
  EXPECT_EQ(changes, 4);
}

}  // namespace
}  // namespace hb
