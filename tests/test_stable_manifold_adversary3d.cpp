// StableManifoldAdversary (the Theorem 2.6 adversary in R^n): in 2-D with one unstable direction
// it is SeparatrixAdversary (same noise, same events, same arc); in R^3 it holds the
// single-barrier gradient flow of a ball near its saddle (unstable plane, k = 2) for the whole
// horizon, while without noise the same start offset in the unstable plane reaches the target.
#include "core/stable_manifold_adversary.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "analysis/critical_points_nd.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "controllers/gradient_controller.hpp"
#include "core/closed_loop.hpp"
#include "core/simulator.hpp"
#include "tests/sphere_field3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

// V = (y^2 - x^2) / 2 + (x^4) / 4: saddle at the origin, unstable along x, minima at x = +-1.
class PlanarSaddle final : public LyapunovFunction {
 public:
  double value(const Vec& x) const override {
    return 0.5 * (x[1] * x[1] - x[0] * x[0]) + 0.25 * std::pow(x[0], 4);
  }
  void gradient(const Vec& x, Vec& g) const override {
    g.resize(2);
    g << -x[0] + std::pow(x[0], 3), x[1];
  }
};

SimulationResult simulate(const HybridSystem& sys, NoiseModel& noise, const Vec& x0,
                          const std::vector<Vec>& goal, double horizon) {
  SimulationOptions o;
  o.horizon = horizon;
  const GoalBalls g(goal, 0.05);
  return Simulator(o).run(sys, noise, x0, 0, {&g}, 7);
}

TEST(StableManifoldAdversary, ReducesToSeparatrixAdversaryIn2d) {
  const auto v = std::make_shared<PlanarSaddle>();
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2),
                        std::make_shared<GradientController>("g", v));
  const Vec s = v2(0, 0), n = v2(1, 0);
  for (const double x0 : {0.01, -0.02, 0.0}) {
    StableManifoldAdversary a(0.05, s, Eigen::MatrixXd(n));
    SeparatrixAdversary b(0.05, std::make_shared<HyperplaneBoundary>(s, n));
    const auto ra = simulate(loop, a, v2(x0, 0.8), {v2(1, 0), v2(-1, 0)}, 10.0);
    const auto rb = simulate(loop, b, v2(x0, 0.8), {v2(1, 0), v2(-1, 0)}, 10.0);
    EXPECT_EQ(ra.outcome, Outcome::kTimeout);  // held: the 2-D Theorem 2.6
    EXPECT_EQ(ra.outcome, rb.outcome);
    EXPECT_EQ(ra.x, rb.x);
    EXPECT_EQ(ra.stats.noiseSwitches, rb.stats.noiseSwitches);
    EXPECT_GT(ra.stats.noiseSwitches, 0);
    ASSERT_EQ(ra.arc.samples().size(), rb.arc.samples().size());
    for (std::size_t i = 0; i < ra.arc.samples().size(); ++i)
      ASSERT_EQ(ra.arc.samples()[i].e, rb.arc.samples()[i].e);
  }
}

TEST(StableManifoldAdversary, RejectsBadBases) {
  Vec s = Vec::Zero(3);
  EXPECT_THROW(StableManifoldAdversary(0.1, s, Eigen::MatrixXd(3, 0)), std::invalid_argument);
  EXPECT_THROW(StableManifoldAdversary(0.1, s, Eigen::MatrixXd::Identity(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(StableManifoldAdversary(0.1, s, Eigen::MatrixXd::Constant(3, 1, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(StableManifoldAdversary(-0.1, s, Eigen::MatrixXd::Identity(3, 1)),
               std::invalid_argument);
}

struct BallWorld {
  Eigen::Vector3d target{0.2, -0.1, 0.3};
  std::shared_ptr<const BarrierLyapunov> v = std::make_shared<BarrierLyapunov>(
      target,
      std::make_shared<test::SphereField3d>(
          std::vector<test::Ball>{{Eigen::Vector3d(2.5, 0.7, -0.4), 0.6}}),
      Barrier(1.0));
  ClosedLoop loop{std::make_shared<SingleIntegrator>(3),
                  std::make_shared<GradientController>("single-barrier", v)};
  CriticalPointNd saddle = [this] {
    CriticalPointOptionsNd o;
    o.lo = Vec::Constant(3, -2.0);
    o.hi = Vec::Constant(3, 5.0);
    for (const auto& p : findCriticalPointsNd(*v, {}, o))
      if (p.kind == CriticalKind::kSaddle) return p;
    ADD_FAILURE() << "no saddle";
    return CriticalPointNd{};
  }();
  Vec goal() const {
    Vec g(3);
    g << target[0], target[1], target[2];
    return g;
  }
};

TEST(StableManifoldAdversary, HoldsTheBallsSingleBarrierIn3d) {
  const BallWorld w;
  const Eigen::MatrixXd u = w.saddle.unstableBasis();
  ASSERT_EQ(u.cols(), 2);
  const Eigen::VectorXd stable = w.saddle.stableBasis().col(0);
  const double eps = 0.05;
  // Offsets in the unstable plane (below eps) and along the stable curve's tangent.
  const std::vector<Eigen::VectorXd> offsets = {0.01 * u.col(0), 0.02 * u.col(1),
                                                0.015 * (u.col(0) - u.col(1)).normalized(),
                                                0.3 * stable + 0.01 * u.col(1)};
  for (const auto& off : offsets) {
    const Vec x0 = w.saddle.position + Vec(off);
    StableManifoldAdversary adv(eps, w.saddle.position, u);
    const auto held = simulate(w.loop, adv, x0, {w.goal()}, 20.0);
    EXPECT_EQ(held.outcome, Outcome::kTimeout) << off.transpose();
    EXPECT_LT((held.x - w.saddle.position).norm(), 2 * eps) << off.transpose();
    EXPECT_GT(held.stats.noiseSwitches, 0);
    ZeroNoise none;
    const auto free = simulate(w.loop, none, x0, {w.goal()}, 20.0);
    EXPECT_EQ(free.outcome, Outcome::kReached) << off.transpose();
  }
}

}  // namespace
}  // namespace hb
