// Khatib's potential field in R^3 (controllers/potential_field3d.hpp) against a closed-form
// sphere field: value and gradient against the closed form and central differences, the ball
// map's target reached from generic starts with positive clearance within the speed bound.
#include "controllers/potential_field3d.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sphere_world3d.hpp"

namespace hb {
namespace {

using namespace hb::test3d;

TEST(PotentialField3d, ValueAndGradientOfOneBall) {
  const EnvironmentSpec3d e = ballMap();
  PotentialFieldParameters p;
  p.kAtt = 2.0;
  p.eta = 0.3;
  p.rho0 = 1.0;
  const PotentialField3d u(e.target, pieces(e), field(e), p);
  for (const Vec& x : {v3(0.3, 1.4, 0.2), v3(-1.2, -0.3, 0.5), v3(1.7, 0.4, -0.6), v3(-2, 1, 2)}) {
    const double rho = x.norm() - 1.1;
    const double rep = rho <= 1 ? 0.5 * 0.3 * std::pow(1 / rho - 1, 2) : 0.0;
    EXPECT_NEAR(u.value(x), 0.5 * 2.0 * (x - v3(3, 0, 0)).squaredNorm() + rep, 1e-9);
    Vec g(3);
    u.valueAndGradient(x, g);
    Vec fd(3);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Vec a = x, b = x;
      a[i] += h;
      b[i] -= h;
      fd[i] = (u.value(a) - u.value(b)) / (2 * h);
    }
    EXPECT_LT((fd - g).norm(), 1e-6 * (1 + g.norm())) << x.transpose();
  }
  EXPECT_EQ(u.value(v3(0, 1.05, 0)), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(u.domainClearance(v3(0, 2, 0)), 0.9, 1e-12);
}

TEST(PotentialField3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec3d e = ballMap(forest);
    const auto c = makePotentialField3d(e.target, pieces(e), field(e), PotentialFieldParameters{});
    for (const Vec& x0 : genericStarts()) {
      if (field(e)->clearance(Eigen::Vector3d(x0[0], x0[1], x0[2])).distance <= 0.05) continue;
      const SimulationResult r = run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
    }
  }
}

}  // namespace
}  // namespace hb
