// The two-region hybrid construction in R^3 on Example 5.2 lifted to a ball (target (3, 0, 0),
// ball at (1, 0, 0) of radius 1/(20 sqrt 2), barrier width 1), over closed-form distances: one
// saddle behind the ball with an unstable plane; the walls W_1, W_2 share no free point; V_1, V_2
// have no critical point but the target in their regions (the numerical trap check); from the
// saddle starts (saddle + offsets along the stable curve and in the unstable plane) the hybrid
// controller reaches the target under the Theorem 2.6 adversary (StableManifoldAdversary) at the
// eps where the single barrier is held; same seed, same arc.
#include "construction/hybrid_construction3d.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "construction/blocking_walls3d.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "controllers/gradient_controller.hpp"
#include "core/simulator.hpp"
#include "core/stable_manifold_adversary.hpp"
#include "tests/sphere_field3d.hpp"

namespace hb {
namespace {

EnvironmentSpec ballMap(const Eigen::Vector3d& tilt = Eigen::Vector3d::Zero()) {
  EnvironmentSpec e;
  e.name = "ex52_ball";
  e.boundsLo = Eigen::Vector3d(-1, -1.5, -1.5);
  e.boundsHi = Eigen::Vector3d(4, 1.5, 1.5);
  e.target = Eigen::Vector3d(3, 0, 0) + tilt;
  SolidSpec ball;
  ball.name = "ball";
  ball.kind = SolidKind::kSphere;
  ball.center = Eigen::Vector3d(1, 0, 0);
  ball.radius = 1.0 / (20.0 * std::sqrt(2.0));
  e.solids = {ball};
  e.controller.barrierWidth = 1.0;
  e.controller.mu = 1.1;
  e.controller.lambda = 0.09;
  return e;
}

struct World {
  EnvironmentSpec env;
  MapFields fields;
  explicit World(EnvironmentSpec e)
      : env(std::move(e)), fields(buildMapFields3dWith(env, test::makeShapeField)) {}
  const CriticalPointNd& saddle() const {
    for (const auto& c : fields.singleBarrierCriticalNd)
      if (c.kind == CriticalKind::kSaddle) return c;
    throw std::logic_error("no saddle");
  }
  Vec goal() const {
    Vec g(3);
    g << env.target[0], env.target[1], env.target[2];
    return g;
  }
};

const World& ex52() {
  static const World w(ballMap());
  return w;
}

SimulationResult simulate(const Controller& c, NoiseModel& noise, const World& w, const Vec& x0,
                          std::uint64_t seed = 3) {
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(3),
                        std::shared_ptr<const Controller>(&c, [](const Controller*) {}));
  SimulationOptions o;
  o.horizon = 30.0;
  const GoalBalls g({w.goal()}, 0.1);  // beyond eps: y, not x, converges
  return Simulator(o).run(loop, noise, x0, c.initialMode(x0), {&g}, seed);
}

TEST(HybridConstruction3d, OneSaddleBehindTheBallAndAPairOfWalls) {
  const World& w = ex52();
  ASSERT_EQ(w.fields.singleBarrierCriticalNd.size(), 2u);
  const CriticalPointNd& s = w.saddle();
  EXPECT_EQ(s.morseIndex(), 2);
  EXPECT_NEAR(s.position[1], 0.0, 1e-8);
  EXPECT_NEAR(s.position[2], 0.0, 1e-8);
  EXPECT_LT(s.position[0], 1.0);  // behind the ball as seen from the target
  ASSERT_EQ(w.fields.walls[0].size(), 1u);
  ASSERT_EQ(w.fields.walls[1].size(), 1u);
  // The saddle lies in neither wall and both V_q are finite there.
  for (int q = 0; q < 2; ++q)
    EXPECT_GT(
        w.fields.regionComplement[q]->clearance(Eigen::Vector3d(s.position[0], 0, 0)).distance,
        0.0);
}

TEST(HybridConstruction3d, TrapCheckFindsOnlyTheTarget) {
  const World& w = ex52();
  const HybridValidity3d v = checkHybridConstruction3d(w.env, w.fields);
  for (const auto& r : v.reasons) ADD_FAILURE() << r;
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.uncovered, 0);
  for (int q = 0; q < 2; ++q) {
    ASSERT_EQ(v.critical[q].size(), 1u);
    EXPECT_LT((v.critical[q][0].position - w.goal()).norm(), 1e-6);
  }
}

TEST(HybridConstruction3d, AVehicleBallKeepsTheConstructionValid) {
  EnvironmentSpec e = ballMap();
  e.solids[0].radius = 0.2;
  e.vehicleRadius = 0.01;
  const World w(e);
  ASSERT_EQ(w.fields.walls[0].size(), 1u);
  const HybridValidity3d v = checkHybridConstruction3d(w.env, w.fields);
  for (const auto& r : v.reasons) ADD_FAILURE() << r;
  EXPECT_EQ(v.uncovered, 0);
}

TEST(HybridConstruction3d, WallsShareNoFreePoint) {
  // Dense samples around the apex: no free point lies in both walls.
  const World& w = ex52();
  const Eigen::Vector3d a =
      w.fields.obstacles->clearance(Eigen::Vector3d(w.saddle().position[0], 0, 0)).nearest;
  int both = 0;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = -20; k <= 20; ++k) {
        const Eigen::Vector3d x = a + 0.005 * Eigen::Vector3d(i, j, k);
        if (w.fields.obstacles->clearance(x).distance <= 0) continue;
        if (w.fields.regionComplement[0]->clearance(x).distance <= 0 &&
            w.fields.regionComplement[1]->clearance(x).distance <= 0)
          ++both;
      }
  EXPECT_EQ(both, 0);
}

// Offsets in the unstable plane below eps/2 (where the adversary holds the single barrier),
// along the stable curve's tangent, and both.
std::vector<Vec> saddleStarts(const CriticalPointNd& s, double eps) {
  const Eigen::MatrixXd u = s.unstableBasis();
  const Eigen::VectorXd st = s.stableBasis().col(0);
  return {s.position,
          s.position + Vec(0.2 * eps * u.col(0)),
          s.position + Vec(0.4 * eps * u.col(1)),
          s.position + Vec(0.3 * eps * (u.col(0) + u.col(1)).normalized()),
          s.position + Vec(0.2 * st),
          s.position + Vec(-0.2 * st + 0.2 * eps * u.col(1))};
}

// (eps, hysteresis): the paper's mu = 1.1, lambda = 0.09 (the map's) at its eps = 1e-3, and the
// default mu = 2, lambda = 0.7 at larger eps. (With the paper's margins and eps >= 5e-3 the
// on-axis starts chatter between the modes: measured, see contenders/README.md "3-D".)
struct AttackCase {
  double eps;
  bool paperHysteresis;
};
class HybridUnderAttack : public ::testing::TestWithParam<AttackCase> {};

TEST_P(HybridUnderAttack, ReachesTheTargetWhereTheSingleBarrierIsHeld) {
  const World& w = ex52();
  const CriticalPointNd& s = w.saddle();
  const double eps = GetParam().eps;
  const auto single = GradientController(
      "single-barrier",
      std::make_shared<BarrierLyapunov>(w.env.target, w.fields.obstacles, w.fields.barrier));
  const auto hybrid =
      makeHybrid3d(w.env, w.fields,
                   GetParam().paperHysteresis ? mapHysteresis(w.env, {}) : HysteresisParameters{});
  for (const Vec& x0 : saddleStarts(s, eps)) {
    StableManifoldAdversary a1(eps, s.position, s.unstableBasis());
    const auto held = simulate(single, a1, w, x0);
    EXPECT_EQ(held.outcome, Outcome::kTimeout) << x0.transpose();
    EXPECT_LT((held.x - s.position).norm(), 0.25) << x0.transpose();
    StableManifoldAdversary a2(eps, s.position, s.unstableBasis());
    const auto r = simulate(*hybrid, a2, w, x0);
    EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Eps, HybridUnderAttack,
                         ::testing::Values(AttackCase{1e-3, true}, AttackCase{1e-2, false},
                                           AttackCase{5e-2, false}));

TEST(HybridConstruction3d, SameSeedSameArc) {
  const World& w = ex52();
  const auto hybrid = makeHybrid3d(w.env, w.fields, HysteresisParameters{});
  const Vec x0 = saddleStarts(w.saddle(), 0.01)[1];
  auto run = [&] {
    StableManifoldAdversary a(0.01, w.saddle().position, w.saddle().unstableBasis());
    return simulate(*hybrid, a, w, x0, 11);
  };
  const auto r1 = run(), r2 = run();
  ASSERT_EQ(r1.arc.samples().size(), r2.arc.samples().size());
  for (std::size_t i = 0; i < r1.arc.samples().size(); ++i) {
    ASSERT_EQ(r1.arc.samples()[i].x, r2.arc.samples()[i].x);
    ASSERT_EQ(r1.arc.samples()[i].q, r2.arc.samples()[i].q);
  }
  EXPECT_EQ(r1.t, r2.t);
  EXPECT_EQ(r1.j, r2.j);
}

TEST(BlockingWalls3d, RejectsBadFrames) {
  const Eigen::Vector3d e = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::UnitX();
  EXPECT_THROW(blockingWalls3d("o", 1, e, b, b, 0.6, 1, 1, 0.01), std::invalid_argument);
  EXPECT_THROW(blockingWalls3d("o", 1, e, b, Eigen::Vector3d::UnitY(), 1.0, 1, 1, 0.01),
               std::invalid_argument);
  EXPECT_THROW(blockingWalls3d("o", 1, e, b, Eigen::Vector3d::UnitY(), 0.6, 1, 0, 0.01),
               std::invalid_argument);
}

}  // namespace
}  // namespace hb
