// The 3-D stabilization / avoidance hybrid (controllers/avoidance_hybrid_controller3d.hpp)
// against a closed-form sphere field: applies() on ball maps and maps that break each
// assumption; the target reached from generic starts and from starts on the obstacle-target
// axis behind the ball (the single barrier's stable curve), without collision, within the speed
// bound, with an even number of jumps (two per obstacle passed); the avoidance flow keeps the
// clearance constant on a sphere; C u D covers the space; the meridian-plane margin.
#include "controllers/avoidance_hybrid_controller3d.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

EnvironmentSpec3d separated() {
  EnvironmentSpec3d e = ballMap();
  e.obstacles.push_back(sphere("north", Eigen::Vector3d(0.5, 2.6, 0.3), 0.5));
  e.obstacles.push_back(sphere("low", Eigen::Vector3d(-1.0, -0.8, -2.6), 0.6));
  return e;
}

std::shared_ptr<const AvoidanceHybridController3d> make(const EnvironmentSpec3d& e) {
  return std::static_pointer_cast<const AvoidanceHybridController3d>(
      makeAvoidanceHybrid3d(e, field(e), AvoidanceHybrid3dParameters{}));
}

TEST(AvoidanceHybrid3d, ReachesTheTargetFromGenericAndAxisStarts) {
  for (const EnvironmentSpec3d& e : {ballMap(), separated()}) {
    ASSERT_FALSE(avoidanceHybrid3dApplies(e)) << *avoidanceHybrid3dApplies(e);
    const auto c = make(e);
    std::vector<Vec> starts = genericStarts();
    starts.push_back(v3(-3, 0, 0));     // on the axis: the single barrier's stable curve
    starts.push_back(v3(-1.25, 0, 0));  // on the axis inside the activation shell
    for (const Vec& x0 : starts) {
      if (field(e)->clearance(Eigen::Vector3d(x0[0], x0[1], x0[2])).distance <= 0.05) continue;
      const SimulationResult r = run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " " << e.obstacles.size();
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
      EXPECT_EQ(r.j % 2, 0);
      EXPECT_LE(r.j, 2 * static_cast<int>(e.obstacles.size()));
    }
  }
}

TEST(AvoidanceHybrid3d, AvoidanceSlidesAlongTheSphereAndSetsCoverTheSpace) {
  const EnvironmentSpec3d e = separated();
  const auto c = make(e);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int n = 0; n < 2000; ++n) {
    const Vec y = v3(u(rng), u(rng), u(rng));
    for (int q = 0; q < 3; ++q)
      EXPECT_TRUE(c->flowSetValue(y, q) <= 0 || c->jumpSetValue(y, q) <= 0) << y.transpose();
    const auto g = c->geometry(Eigen::Vector3d(y[0], y[1], y[2]));
    if (g.obstacle < 0 || g.clearance < 0) continue;
    Vec v(3);
    for (int q = 1; q <= 2; ++q) {
      c->control(y, q, v);
      EXPECT_NEAR(v.dot(Vec(g.normal)), 0.0, 1e-12);  // tangent: d' = 0 on a sphere
    }
    if (c->jumpSetValue(y, 0) <= 0) {
      ModeCandidates m;
      c->jumpModes(y, 0, m);
      EXPECT_FALSE(m.empty());
    }
  }
}

TEST(AvoidanceHybrid3d, MarginIsTheMeridianPlaneClosedForm) {
  const EnvironmentSpec3d e = ballMap();
  const auto c = make(e);
  const double m2 = jumpMargin(Point2(3, 0), Point2(0, 0), 1.1, AvoidanceHybridParameters{});
  EXPECT_DOUBLE_EQ(c->jumpMargin(), m2);
  EXPECT_GT(m2, 0.0);
  EXPECT_LE(m2, 0.1 + 1e-12);  // at most d_h - d_s
}

TEST(AvoidanceHybrid3d, AppliesRefusesWithTheReason) {
  EnvironmentSpec3d e = ballMap();
  ObstacleSpec3d box = sphere("crate", Eigen::Vector3d(-2.5, 2.5, 0), 0.3);
  box.kind = ObstacleKind3d::kBox;
  e.obstacles.push_back(box);
  EXPECT_NE(avoidanceHybrid3dApplies(e)->find("'crate' is not a sphere"), std::string::npos);
  e = ballMap();
  e.obstacles.push_back(sphere("close", Eigen::Vector3d(0, 1.9, 0), 0.4));
  EXPECT_NE(avoidanceHybrid3dApplies(e)->find("apart"), std::string::npos);
  e = ballMap();
  e.target = Eigen::Vector3d(1.3, 0, 0);
  EXPECT_NE(avoidanceHybrid3dApplies(e)->find("release_distance"), std::string::npos);
  e = ballMap();
  AvoidanceHybrid3dParameters p;
  p.auxiliaryAngle = 80;
  EXPECT_NE(avoidanceHybrid3dApplies(e, p)->find("auxiliary_angle"), std::string::npos);
  p.auxiliaryAngle = 90;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace hb
