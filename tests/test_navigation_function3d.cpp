// Rimon and Koditschek's navigation function on 3-D sphere worlds
// (controllers/navigation_function3d.hpp): phi = 0 at the target and -> 1 on every boundary
// (obstacle spheres and the workspace ball), values in [0, 1), gradient against central
// differences, grad psi parallel to grad phi, the target reached from generic starts with
// positive clearance within the speed bound, and applies() refusing non-sphere worlds.
#include "controllers/navigation_function3d.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

TEST(NavigationFunction3d, ZeroAtTheTargetOneOnEveryBoundary) {
  const EnvironmentSpec3d e = ballMap(true);
  for (const double kappa : {2.0, 10.0, 100.0}) {
    const auto phi = makeNavigationFunction3dPotential(e, kappa);
    EXPECT_EQ(phi->value(v3(3, 0, 0)), 0.0);
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    for (int n = 0; n < 50; ++n) {
      Eigen::Vector3d d(g(rng), g(rng), g(rng));
      d.normalize();
      for (const SphereBall& b : phi->obstacles()) {
        // 1 - phi = O(distance to the boundary): 1e-12 m from it phi is 1 within 1e-7, and a
        // thousandfold closer than 1e-9 m gives about a thousandth of the gap (the workspace
        // sphere, where the other factors of beta are large: 1e-4).
        const Eigen::Vector3d p = b.center + (b.radius + 1e-12) * d;
        const Eigen::Vector3d p9 = b.center + (b.radius + 1e-9) * d;
        const Vec q = v3(p.x(), p.y(), p.z());
        EXPECT_NEAR(phi->value(q), 1.0, 1e-7) << kappa;
        EXPECT_LE(1 - phi->value(q), 1e-2 * (1 - phi->value(v3(p9.x(), p9.y(), p9.z()))) + 1e-15);
        const Eigen::Vector3d in = b.center + (b.radius - 1e-9) * d;
        EXPECT_EQ(phi->value(v3(in.x(), in.y(), in.z())), INFINITY);
      }
      const SphereBall& w = phi->workspace();
      const Eigen::Vector3d p = w.center + (w.radius - 1e-12) * d;
      const Eigen::Vector3d p9 = w.center + (w.radius - 1e-9) * d;
      if (phi->domainClearance(v3(p9.x(), p9.y(), p9.z())) > 0) {
        const double gap = 1 - phi->value(v3(p.x(), p.y(), p.z()));
        EXPECT_LT(gap, 1e-4);
        EXPECT_LE(gap, 1e-2 * (1 - phi->value(v3(p9.x(), p9.y(), p9.z()))) + 1e-15);
      }
    }
  }
}

TEST(NavigationFunction3d, GradientMatchesFiniteDifferencesAndShapeHasItsDirection) {
  const EnvironmentSpec3d e = ballMap(true);
  const auto phi = makeNavigationFunction3dPotential(e, 4.0);
  const NavigationFunctionShape3d psi(phi);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  int checked = 0;
  while (checked < 100) {
    const Vec q = v3(u(rng), u(rng), u(rng));
    if (phi->domainClearance(q) < 0.05) continue;
    Vec g(3), gp(3), fd(3);
    const double v = phi->valueAndGradient(q, g);
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
    psi.valueAndGradient(q, gp);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Vec a = q, b = q;
      a[i] += h;
      b[i] -= h;
      fd[i] = (phi->value(a) - phi->value(b)) / (2 * h);
    }
    EXPECT_LT((fd - g).norm(), 1e-6 * (1 + g.norm())) << q.transpose();
    EXPECT_GT(g.normalized().dot(gp.normalized()), 1 - 1e-9);
    ++checked;
  }
}

TEST(NavigationFunction3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec3d e = ballMap(forest);
    NavigationFunctionParameters p;
    p.kappa = 10.0;
    p.speed = 1.0;
    const auto c = makeNavigationFunction3d(e, p);
    for (const Vec& x0 : genericStarts()) {
      const SimulationResult r = run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
    }
  }
}

TEST(NavigationFunction3d, RefusesWhatIsNotASphereWorld) {
  EnvironmentSpec3d e = ballMap();
  EXPECT_FALSE(navigationFunction3dApplies(e));
  ObstacleSpec3d box = sphere("crate", Eigen::Vector3d(-2, 0, 0), 0.3);
  box.kind = ObstacleKind3d::kBox;
  box.halfExtents = Eigen::Vector3d::Constant(0.3);
  e.obstacles.push_back(box);
  ASSERT_TRUE(navigationFunction3dApplies(e));
  EXPECT_NE(navigationFunction3dApplies(e)->find("'crate' is not a sphere"), std::string::npos);
  e = ballMap();
  e.obstacles.push_back(sphere("touching", Eigen::Vector3d(0, 1.5, 0), 0.4));
  EXPECT_NE(navigationFunction3dApplies(e)->find("overlap or touch"), std::string::npos);
  e = ballMap();
  e.obstacles.push_back(sphere("rim", Eigen::Vector3d(0, 3.5, 0), 0.4));
  EXPECT_NE(navigationFunction3dApplies(e)->find("workspace ball"), std::string::npos);
  e = ballMap();
  e.target = Eigen::Vector3d(3.9, 3.9, 0);  // in the box, outside its inscribed ball
  EXPECT_NE(navigationFunction3dApplies(e)->find("target"), std::string::npos);
  EXPECT_THROW(makeNavigationFunction3d(e, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hb
