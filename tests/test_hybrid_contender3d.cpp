// The hybrid and single-barrier contenders on a 3-D map (ContenderContext with map3d and
// fields3d, map null) built by buildMapFields over FCL's ObstacleField: both apply, neither
// mistakes the map for Example 5.1, the hybrid is the two-mode construction with the map's
// hysteresis, and the FCL fields give the closed-form fields' saddle.
#include <gtest/gtest.h>

#include <cmath>

#include "construction/hybrid_construction3d.hpp"
#include "contenders/builtin_contenders.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "tests/sphere_field3d.hpp"

namespace hb {
namespace {

EnvironmentSpec ballMap() {
  EnvironmentSpec e;
  e.name = "ex52_ball";
  e.file = "ex52_ball_3d.yaml";
  e.boundsLo = Eigen::Vector3d(-1, -1.5, -1.5);
  e.boundsHi = Eigen::Vector3d(4, 1.5, 1.5);
  e.target = Eigen::Vector3d(3, 0, 0);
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

struct Fixture3d {
  EnvironmentSpec env = ballMap();
  MapFields fields = buildMapFields(env);
  ContenderContext context() const {
    ContenderContext c;
    c.map = &env;
    c.fields = &fields;
    return c;
  }
};

const Fixture3d& fixture() {
  static const Fixture3d f;
  return f;
}

TEST(HybridContender3d, AppliesAndBuildsTheTwoModeConstruction) {
  const auto c = fixture().context();
  const auto type = hybridContender();
  EXPECT_EQ(type->applies(c), std::nullopt);
  const Parameters p(type->parameters(), {});
  const ContenderBuild b = type->build(c, p);
  const auto* h = dynamic_cast<const HybridLyapunovController*>(b.controller.get());
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->numModes(), 2);  // not Example 5.1's two targets: V_q are barriers in R^3
  EXPECT_DOUBLE_EQ(h->parameters().mu, 1.1);
  EXPECT_DOUBLE_EQ(h->parameters().lambda, 0.09);
  Vec far(3);
  far << 3.0, 0.0, 0.0;
  EXPECT_NEAR(h->lyapunov(far, 0), 0.0, 1e-12);
  Vec inside(3);
  inside << 1.0, 0.0, 0.0;
  EXPECT_TRUE(std::isinf(h->lyapunov(inside, 1)));
}

TEST(SingleBarrierContender3d, AppliesAndDescendsTheBarrier) {
  const auto c = fixture().context();
  const auto type = singleBarrierContender();
  EXPECT_EQ(type->applies(c), std::nullopt);
  const ContenderBuild b = type->build(c, Parameters(type->parameters(), {}));
  Vec y(3), u(3);
  y << 2.0, 0.5, -0.5;
  b.controller->control(y, 0, u);
  ASSERT_EQ(u.size(), 3);
  // Outside the barrier's support u = -(y - x_t).
  EXPECT_NEAR(u[0], 1.0, 1e-9);
  EXPECT_NEAR(u[1], -0.5, 1e-9);
  EXPECT_NEAR(u[2], 0.5, 1e-9);
  // Inside the ball: drive straight out (escape), bounded.
  y << 1.01, 0.0, 0.0;
  b.controller->control(y, 0, u);
  EXPECT_GT(u[0], 0.0);
  EXPECT_NEAR(u.norm(), 1.0, 1e-9);
}

TEST(MapFields, FclFieldsGiveTheClosedFormSaddleAndAValidConstruction) {
  const Fixture3d& f = fixture();
  const MapFields closed = buildMapFields3dWith(f.env, test::makeShapeField);
  ASSERT_EQ(f.fields.singleBarrierCriticalNd.size(), closed.singleBarrierCriticalNd.size());
  for (std::size_t i = 0; i < closed.singleBarrierCriticalNd.size(); ++i)
    EXPECT_LT(
        (f.fields.singleBarrierCriticalNd[i].position - closed.singleBarrierCriticalNd[i].position)
            .norm(),
        1e-6);
  ASSERT_EQ(f.fields.walls[0].size(), 1u);
  const HybridValidity3d v = checkHybridConstruction3d(f.env, f.fields);
  for (const auto& r : v.reasons) ADD_FAILURE() << r;
  EXPECT_TRUE(v.valid);
}

}  // namespace
}  // namespace hb
