// Contracts every dimension-neutral part keeps, written once and run on a planar and on a 3-D
// map (TEST_P over the dimension): one disk or one ball between the start and the target. FCL's
// field agrees with the closed form of one ball, the single barrier's V has the gradient its
// finite differences give, a zero-noise single-barrier trial reaches the target with V
// non-increasing along the arc, and the random noise models stay in the eps-ball of the state's
// dimension.
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "controllers/barrier_lyapunov.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/trial.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

constexpr double kRadius = 0.5;

// A point of the dimension: (a, b) in the plane, (a, b, c) in space.
Vec point(int n, double a, double b, double c) {
  return n == 2 ? hb::testing::v2(a, b) : hb::testing::v3(a, b, c);
}

// One obstacle of radius 0.5 centred at (1, 0[, 0]), the target at (3, 0[, 0]).
EnvironmentSpec oneBallMap(int n) {
  const std::string text =
      n == 2 ? "name: one_disk\nbounds: {lo: [-2, -2], hi: [4, 2]}\ntarget: [3, 0]\n"
               "obstacles:\n  - {name: o, type: circle, center: [1, 0], radius: 0.5}\n"
             : "name: one_ball\ndimension: 3\nbounds: {lo: [-2, -2, -2], hi: [4, 2, 2]}\n"
               "target: [3, 0, 0]\n"
               "obstacles:\n  - {name: o, type: sphere, center: [1, 0, 0], radius: 0.5}\n";
  return parseEnvironment(text, n == 2 ? "one_disk.yaml" : "one_ball.yaml");
}

class DimensionContract : public ::testing::TestWithParam<int> {
 protected:
  int n() const { return GetParam(); }
  Vec center() const { return point(n(), 1, 0, 0); }
  // A uniform point of the box [-2, 4] x [-2, 2]^(n-1).
  Vec sample(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> x(-2, 4), y(-2, 2);
    Vec p(n());
    p[0] = x(rng);
    for (int i = 1; i < n(); ++i) p[i] = y(rng);
    return p;
  }
};

TEST_P(DimensionContract, FclFieldMatchesTheClosedFormOfOneBall) {
  const EnvironmentSpec env = oneBallMap(n());
  const auto field = fclObstacleField(env);
  ASSERT_EQ(field->dimension(), n());
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const Vec x = sample(rng);
    const Vec r = x - center();
    if (r.norm() < 1e-3) continue;
    const Clearance c = field->clearance(x);
    ASSERT_EQ(c.gradient.size(), n());
    EXPECT_NEAR(c.distance, r.norm() - kRadius, 1e-6) << x.transpose();
    EXPECT_LT((c.gradient - r.normalized()).norm(), 1e-5) << x.transpose();
    EXPECT_LT((c.nearest - (center() + kRadius * r.normalized())).norm(), 1e-5) << x.transpose();
    EXPECT_EQ(c.obstacle, 0);
  }
}

TEST_P(DimensionContract, BarrierGradientMatchesFiniteDifferences) {
  const EnvironmentSpec env = oneBallMap(n());
  const BarrierLyapunov v(env.target, fclObstacleField(env), Barrier(1.0));
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    const Vec x = sample(rng);
    if ((x - center()).norm() < kRadius + 0.05) continue;  // inside or at the barrier's pole
    Vec g(n());
    v.gradient(x, g);
    const double h = 1e-6;
    for (int i = 0; i < n(); ++i) {
      Vec a = x, b = x;
      a[i] += h;
      b[i] -= h;
      const double fd = (v.value(a) - v.value(b)) / (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-4 * std::max(1.0, std::abs(fd))) << x.transpose() << " i=" << i;
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST_P(DimensionContract, SingleBarrierTrialReachesWithVNonIncreasing) {
  const EnvironmentSpec env = oneBallMap(n());
  ControllerSpec spec;
  spec.kind = "single-barrier";
  const Problem p = makeMapProblem(env, buildMapFields(env), spec, std::nullopt);
  TrialSpec t;
  t.start = point(n(), -1.0, 0.3, 0.2);
  t.simulation.horizon = 30.0;
  const TrialResult r = runTrial(p, t);
  EXPECT_EQ(r.sim.outcome, Outcome::kReached) << toString(r.sim.outcome);
  const BarrierLyapunov v(env.target, fclObstacleField(env), Barrier(1.0));
  const auto& samples = r.sim.arc.samples();
  ASSERT_GT(samples.size(), 10u);
  double previous = v.value(samples.front().x);
  for (const ArcSample& s : samples) {
    ASSERT_EQ(s.x.size(), n());
    const double now = v.value(s.x);
    EXPECT_LE(now, previous + 1e-9 * std::max(1.0, previous)) << "t=" << s.t;
    previous = now;
  }
}

TEST_P(DimensionContract, RandomNoiseStaysInTheEpsBallOfTheStatesDimension) {
  for (const char* kind : {"uniform", "gaussian"}) {
    NoiseSpec spec;
    spec.kind = kind;
    spec.eps = 0.01;
    spec.tau = 0.1;
    const Vec x0 = point(n(), 0, 0, 0);
    auto model = makeNoise(spec, NoiseContext{nullptr, x0, {}, {}});
    const EnvironmentSpec env = oneBallMap(n());
    ControllerSpec c;
    c.kind = "single-barrier";
    const Problem p = makeMapProblem(env, buildMapFields(env), c, std::nullopt);
    model->reset(x0, 0, 5, *p.system);
    double largest = 0;
    for (int k = 0; k < 500; ++k) {
      ASSERT_EQ(model->value().size(), n()) << kind;
      largest = std::max(largest, model->value().norm());
      model->onTimeEvent(model->nextChangeTime(), x0, 0);
    }
    EXPECT_LE(largest, spec.eps * (1 + 1e-12)) << kind;
    EXPECT_GT(largest, 0.5 * spec.eps) << kind;  // the draws fill the ball, not a point
  }
}

INSTANTIATE_TEST_SUITE_P(PlanarAndSpatial, DimensionContract, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::to_string(i.param) + "d";
                         });

}  // namespace
}  // namespace hb
