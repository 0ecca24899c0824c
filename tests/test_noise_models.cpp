// Noise models: bounds, hold times, determinism and the adversaries' switching rules.
#include <gtest/gtest.h>

#include <cmath>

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
