// Noise models: bounds, hold times, determinism and the adversaries' switching rules.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nearest_saddle_noise.hpp"
#include "core/noise_model.hpp"
#include "test_systems.hpp"

namespace hb {
namespace {

using testing::Rotation;
using testing::v2;

TEST(RandomNoise, StaysInTheBallIsHeldAndIsSeeded) {
  const Rotation sys(1.0);
  for (int kind = 0; kind < 2; ++kind) {
    auto make = [&]() -> std::unique_ptr<NoiseModel> {
      if (kind == 0) return std::make_unique<UniformBallNoise>(0.3, 0.1);
      return std::make_unique<ClippedGaussianNoise>(0.3, 0.1);
    };
    auto a = make(), b = make(), c = make();
    a->reset(v2(0, 0), 0, 42, sys);
    b->reset(v2(0, 0), 0, 42, sys);
    c->reset(v2(0, 0), 0, 43, sys);
    double maxNorm = 0, sumNorm = 0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    bool differs = false;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(a->nextChangeTime(), 0.1 * (k + 1));
      ASSERT_EQ(a->value(), b->value());
      differs |= a->value() != c->value();
      maxNorm = std::max(maxNorm, a->value().norm());
      sumNorm += a->value().norm();
      mean += a->value().head<2>();
      const double t = a->nextChangeTime();
      a->onTimeEvent(t, v2(0, 0), 0);
      b->onTimeEvent(t, v2(0, 0), 0);
      c->onTimeEvent(t, v2(0, 0), 0);
    }
    EXPECT_TRUE(differs);
    EXPECT_LE(maxNorm, 0.3 + 1e-15);
    EXPECT_LT((mean / n).norm(), 0.01);
    if (kind == 0) {
      // Uniform in a disk of radius R: E|e| = 2R/3.
      EXPECT_NEAR(sumNorm / n, 0.2, 0.003);
      EXPECT_GT(maxNorm, 0.299);
    }
  }
}

TEST(BinaryNoise, AlternatesSignEveryTau) {
  const Rotation sys(1.0);
  BinaryNoise noise(0.08, 0.5, v2(0, 2));
  noise.reset(v2(0, 0), 0, 1, sys);
  for (int k = 0; k < 6; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(noise.value()[0], 0.0, 1e-15);
    EXPECT_NEAR(noise.value()[1], sign * 0.08, 1e-15);
    EXPECT_DOUBLE_EQ(noise.nextChangeTime(), 0.5 * (k + 1));
    noise.onTimeEvent(noise.nextChangeTime(), v2(0, 0), 0);
  }
}

TEST(SeparatrixAdversary, PushesAcrossTheBoundaryWithHysteresis) {
  const Rotation sys(1.0);
  auto m = std::make_shared<HyperplaneBoundary>(v2(0, 0), v2(1, 0));
  SeparatrixAdversary noise(1e-3, m);
  noise.reset(v2(2e-4, 1), 0, 1, sys);
  // s(x) > 0: e points to the other side, so the measurement y1 = x1 - eps < 0.
  EXPECT_DOUBLE_EQ(noise.value()[0], -1e-3);
  EXPECT_TRUE(noise.hasStateEvent());
  // No switch until s(x) <= -eps/2.
  EXPECT_GT(noise.stateEventValue(v2(-4.9e-4, 1)), 0.0);
  EXPECT_LE(noise.stateEventValue(v2(-5e-4, 1)), 0.0);
  noise.onStateEvent(1.0, v2(-5e-4, 1), 0);
  EXPECT_DOUBLE_EQ(noise.value()[0], 1e-3);
  EXPECT_GT(noise.stateEventValue(v2(4.9e-4, 1)), 0.0);
  EXPECT_LE(noise.stateEventValue(v2(5e-4, 1)), 0.0);
  EXPECT_EQ(noise.switches(), 1);
}

// Two saddles: A at the origin with the boundary {x2 = 0}, B at (4, 1) with {x1 = 4}; the
// decision point is the state itself.
std::vector<NearestSaddleNoise::Part> separatrixPair(double eps) {
  std::vector<NearestSaddleNoise::Part> parts;
  parts.push_back({v2(0, 0), std::make_unique<SeparatrixAdversary>(
                                 eps, std::make_shared<HyperplaneBoundary>(v2(0, 0), v2(0, 1)))});
  parts.push_back({v2(4, 1), std::make_unique<SeparatrixAdversary>(
                                 eps, std::make_shared<HyperplaneBoundary>(v2(4, 1), v2(1, 0)))});
  return parts;
}

void identity(const Vec& x, Vec& z) {
  z = x;
}

TEST(NearestSaddleNoise, TheAdversaryOfTheSaddleNearestTheStateIsInForce) {
  const Rotation sys(1.0);
  const double eps = 1e-3;
  NearestSaddleNoise noise(separatrixPair(eps), identity, 0.5 * eps);
  noise.reset(v2(0.5, 2e-4), 0, 1, sys);
  EXPECT_EQ(noise.active(), 0);
  EXPECT_DOUBLE_EQ(noise.value()[1], -eps);  // A's: across {x2 = 0}
  EXPECT_DOUBLE_EQ(noise.value()[0], 0.0);
  // A's own hysteresis still applies while A is nearest.
  EXPECT_GT(noise.stateEventValue(v2(0.5, -4.9e-4)), 0.0);
  EXPECT_LE(noise.stateEventValue(v2(0.5, -5e-4)), 0.0);
  noise.onStateEvent(1.0, v2(0.5, -5e-4), 0);
  EXPECT_EQ(noise.active(), 0);
  EXPECT_DOUBLE_EQ(noise.value()[1], eps);
  // Far along, B is nearer: B's adversary takes over on the side of {x1 = 4} the state is on.
  const Vec nearB = v2(3.0, 0.5);
  EXPECT_LE(noise.stateEventValue(nearB), 0.0);
  noise.onStateEvent(2.0, nearB, 0);
  EXPECT_EQ(noise.active(), 1);
  EXPECT_EQ(noise.handovers(), 1);
  EXPECT_DOUBLE_EQ(noise.value()[0], eps);  // s_B < 0: pushed to x1 > 4
  EXPECT_DOUBLE_EQ(noise.value()[1], 0.0);
  EXPECT_EQ(noise.switches(), 2);
  // Back towards A, B stays in force until A is nearer by the hysteresis eps / 2.
  const Vec mid = v2(2.0, 0.5);  // |mid - A| = |mid - B| = sqrt(4.25)
  EXPECT_GT(noise.stateEventValue(mid), 0.0);
  EXPECT_GT(noise.stateEventValue(v2(2.0 - 0.2 * eps, 0.5)), 0.0);
  EXPECT_LE(noise.stateEventValue(v2(2.0 - 0.4 * eps, 0.5)), 0.0);
}

TEST(NearestSaddleNoise, PartsKeepInStepAndRefuseBadInput) {
  const Rotation sys(1.0);
  std::vector<NearestSaddleNoise::Part> parts;
  parts.push_back({v2(0, 0), std::make_unique<BinaryNoise>(0.1, 0.5, v2(0, 1))});
  parts.push_back({v2(4, 0), std::make_unique<BinaryNoise>(0.1, 0.5, v2(1, 0))});
  NearestSaddleNoise noise(std::move(parts), identity, 0.05);
  noise.reset(v2(1, 0), 0, 1, sys);
  EXPECT_DOUBLE_EQ(noise.nextChangeTime(), 0.5);
  noise.onTimeEvent(0.5, v2(1, 0), 0);
  EXPECT_DOUBLE_EQ(noise.value()[1], -0.1);
  // B's binary noise flipped with A's while it was not in force: it comes in at -eps.
  noise.onStateEvent(0.7, v2(3, 0), 0);
  EXPECT_EQ(noise.active(), 1);
  EXPECT_DOUBLE_EQ(noise.value()[0], -0.1);
  EXPECT_DOUBLE_EQ(noise.nextChangeTime(), 1.0);

  EXPECT_THROW(NearestSaddleNoise({}, identity, 0.1), std::invalid_argument);
  EXPECT_THROW(NearestSaddleNoise(separatrixPair(1e-3), identity, 0.0), std::invalid_argument);
  EXPECT_THROW(NearestSaddleNoise(separatrixPair(1e-3), identity, NAN), std::invalid_argument);
  EXPECT_THROW(NearestSaddleNoise(separatrixPair(1e-3), nullptr, 0.1), std::invalid_argument);
  auto mixed = separatrixPair(1e-3);
  mixed[1].model = std::make_unique<BinaryNoise>(2e-3, 0.5, v2(1, 0));
  EXPECT_THROW(NearestSaddleNoise(std::move(mixed), identity, 0.1), std::invalid_argument);
}

// A system whose jump set in mode q is {y1 >= 1} (q = 0) or {y1 <= -1} (q = 1).
class HalfPlanes final : public HybridSystem {
 public:
  int dimension() const override { return 2; }
  int numModes() const override { return 2; }
  void flowMap(const Vec&, int, const Vec&, Vec& d) const override { d = Vec::Zero(2); }
  double flowSetValue(const Vec&, int) const override { return -1; }
  double jumpSetValue(const Vec& y, int q) const override { return q == 0 ? 1 - y[0] : 1 + y[0]; }
};

TEST(ModeAwareAdversary, AimsAtTheCurrentModesJumpSetAndReaimsAtJumps) {
  const HalfPlanes sys;
  ModeAwareAdversary noise(0.2, 0.1);
  noise.reset(v2(0.3, 0.4), 0, 1, sys);
  EXPECT_NEAR(noise.value()[0], 0.2, 1e-8);
  EXPECT_NEAR(noise.value()[1], 0.0, 1e-8);
  noise.onJump(0.05, v2(0.3, 0.4), 1);
  EXPECT_NEAR(noise.value()[0], -0.2, 1e-8);
  EXPECT_DOUBLE_EQ(noise.nextChangeTime(), 0.1);
}

}  // namespace
}  // namespace hb
