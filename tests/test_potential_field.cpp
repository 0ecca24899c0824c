// Khatib's artificial potential field (controllers/potential_field.hpp): value and gradient
// against a closed form and finite differences; the local minimum inside the U of
// environments/maps/u_trap.yaml (Koren and Borenstein's limitation) found by the critical-point
// finder; a start grid in front of the U reaching the target only in part, every failure ending
// at that minimum; the paper's Example 5.2 map reached from its off-axis starts; validation.
// In R^3 (against a closed-form sphere field, tests/sphere_world3d.hpp): value and gradient
// against the closed form and central differences, the ball map's target reached from generic
// starts with positive clearance within the speed bound.
#include "controllers/potential_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "analysis/critical_points.hpp"
#include "controllers/gradient_controller.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/simulator.hpp"
#include "core/single_integrator.hpp"
#include "core/terminal_set.hpp"
#include "environments/environment_loader.hpp"
#include "environments/hazard_sets.hpp"
#include "environments/obstacle_field.hpp"
#include "tests/map_baselines.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

using test::potentialFieldController;
using test::potentialFieldOn;

EnvironmentSpec map(const std::string& name) {
  return hb::testing::shippedMap(name);
}

// A zero-noise run of the contender on env from x0 at the vehicle bound of 2 m/s.
SimulationResult run(const EnvironmentSpec& env, const std::shared_ptr<const Controller>& c,
                     const Vec& x0, double horizon = 60.0) {
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2, 2.0), c);
  const GoalBalls goal({v2(env.target.x(), env.target.y())}, 0.05);
  const CollisionSet collision(std::make_shared<ObstacleField>(env));
  const WorkspaceExit exit(env);
  SimulationOptions o;
  o.horizon = horizon;
  o.recordArc = false;
  ZeroNoise noise;
  return Simulator(o).run(loop, noise, x0, 0, {&goal, &collision, &exit}, 1);
}

TEST(PotentialField, ValueAndGradientOfOneDisk) {
  EnvironmentSpec env;
  ObstacleSpec disk;
  disk.name = "d";
  disk.center = Point2(1, 0);
  disk.radius = 0.5;
  env.obstacles = {disk};
  env.target = Point2(3, 0);
  PotentialFieldParameters p;
  p.kAtt = 2.0;
  p.eta = 0.3;
  p.rho0 = 1.0;
  const auto field = potentialFieldOn(env.target, env.obstacles, 0.1, p);  // vehicle radius 0.1
  const PotentialField& u = *field;                                        // vehicle radius 0.1
  for (const Vec& x : {v2(1, 0.9), v2(0.2, -0.3), v2(1.7, 0.4), v2(-2, 1)}) {
    const double rho = (x - v2(1, 0)).norm() - 0.6;
    const double rep = rho <= 1 ? 0.5 * 0.3 * std::pow(1 / rho - 1, 2) : 0.0;
    EXPECT_NEAR(u.value(x), 0.5 * 2.0 * (x - v2(3, 0)).squaredNorm() + rep, 1e-9);
    Vec g(2);
    u.valueAndGradient(x, g);
    const double h = 1e-6;
    const Vec fd = v2((u.value(x + v2(h, 0)) - u.value(x - v2(h, 0))) / (2 * h),
                      (u.value(x + v2(0, h)) - u.value(x - v2(0, h))) / (2 * h));
    EXPECT_LT((fd - g).norm(), 1e-6 * (1 + g.norm())) << x.transpose();
  }
  EXPECT_EQ(u.value(v2(1, 0.55)), std::numeric_limits<double>::infinity());  // within the radius
  EXPECT_NEAR(u.domainClearance(v2(1, 2)), 1.4, 1e-9);
}

// Khatib superposes the obstacles' potentials: between two disks both repel.
TEST(PotentialField, SumsOverObstacles) {
  EnvironmentSpec env;
  ObstacleSpec a;
  a.name = "a";
  a.center = Point2(0, 1);
  a.radius = 0.5;
  ObstacleSpec b = a;
  b.name = "b";
  b.center = Point2(0, -1.2);
  env.obstacles = {a, b};
  PotentialFieldParameters p;
  const auto field = potentialFieldOn(Point2(0, 0), env.obstacles, 0.0, p);
  const PotentialField& u = *field;
  const double ra = 0.5, rb = 0.7;  // clearances at the origin
  const double want = 0.5 * p.eta * (std::pow(1 / ra - 1, 2) + std::pow(1 / rb - 1, 2));
  EXPECT_NEAR(u.value(v2(0, 0)), want, 1e-12);
}

std::vector<CriticalPoint> criticalPoints(const EnvironmentSpec& env, const PotentialField& u) {
  CriticalPointOptions o;
  o.lo = env.boundsLo;
  o.hi = env.boundsHi;
  auto inside = [&u](const Eigen::Vector2d& p) {
    return u.domainClearance(v2(p.x(), p.y())) > 1e-6;
  };
  return findCriticalPoints(u, inside, o);
}

// The pocket of the U: [4, 5.5] x [-1.5, 1.5].
bool inPocket(const Eigen::Vector2d& p) {
  return p.x() > 4 && p.x() < 5.5 && std::abs(p.y()) < 1.5;
}

// Koren and Borenstein's local minimum: inside the concavity, attraction towards the target and
// the back wall's repulsion balance. The critical-point finder finds it (and the target, and
// two saddles off the U's outer corners), with the default parameters.
TEST(PotentialFieldTrap, CriticalPointFinderFindsTheLocalMinimumInTheU) {
  const EnvironmentSpec env = map("u_trap");
  const auto field = potentialFieldOn(env.target, env.obstacles, env.vehicleRadius, {});
  const PotentialField& u = *field;
  int minima = 0, trapped = 0;
  for (const CriticalPoint& c : criticalPoints(env, u)) {
    std::printf("u_trap: %s at (%.6f, %.6f), eigenvalues %.4g, %.4g\n",
                std::string(toString(c.kind)).c_str(), c.position.x(), c.position.y(),
                c.eigenvalues[0], c.eigenvalues[1]);
    if (c.kind != CriticalKind::kMinimum) continue;
    ++minima;
    if ((c.position - Eigen::Vector2d(9, 0)).norm() < 1e-6) continue;
    EXPECT_TRUE(inPocket(c.position)) << c.position.transpose();
    EXPECT_NEAR(c.position.y(), 0.0, 1e-6);  // on the U's axis of symmetry
    EXPECT_GT(c.eigenvalues[0], 0.0);
    ++trapped;
  }
  EXPECT_EQ(minima, 2);
  EXPECT_EQ(trapped, 1);
}

// A 5 x 17 grid of starts in front of the U's mouth (x in [-1, 1], y in [-4, 4], step 0.5),
// no noise, 2 m/s: the starts that enter the pocket's basin stay at the local minimum (timeout
// within 1e-3 m of it), the others reach the target; so the success rate is strictly between
// 0 and 1. Measured: 14 of 85 reach (16.5 %). Under the sanitizers (tests/sanitizer_build.hpp)
// every second row and column (3 x 9 starts, step 1 m): the same simulations on fewer starts.
TEST(PotentialFieldTrap, StartGridSucceedsOnlyInPartAndFailuresEndAtTheMinimum) {
  testing::noteReducedSweep("3 x 9 of the 5 x 17 starts");
  const int stride = testing::sweepSize(1, 2);
  const EnvironmentSpec env = map("u_trap");
  const auto field = potentialFieldOn(env.target, env.obstacles, env.vehicleRadius, {});
  const PotentialField& u = *field;
  Eigen::Vector2d trap(0, 0);
  for (const CriticalPoint& c : criticalPoints(env, u))
    if (c.kind == CriticalKind::kMinimum && inPocket(c.position)) trap = c.position;
  ASSERT_TRUE(inPocket(trap));
  const auto c = potentialFieldController(env, {});
  int reached = 0, n = 0;
  for (int i = 0; i <= 4; i += stride) {
    for (int k = 0; k <= 16; k += stride) {
      const Vec x0 = v2(-1 + 0.5 * i, -4 + 0.5 * k);
      const SimulationResult r = run(env, c, x0, 30.0);
      ++n;
      if (r.outcome == Outcome::kReached) {
        ++reached;
        continue;
      }
      EXPECT_EQ(r.outcome, Outcome::kTimeout) << x0.transpose();
      EXPECT_LT((Eigen::Vector2d(r.x[0], r.x[1]) - trap).norm(), 1e-3) << x0.transpose();
    }
  }
  const double rate = double(reached) / n;
  RecordProperty("success_rate", std::to_string(rate));
  std::printf("u_trap start grid: %d of %d reach the target (success rate %.3f)\n", reached, n,
              rate);
  EXPECT_GT(reached, 0);
  EXPECT_LT(reached, n);
}

// On the paper's Example 5.2 map the field reaches the target from the paper's starts off the
// axis y = 0 (x0_5 lies on it: the stable manifold of the field's saddle in front of the disk,
// where the gradient flow stops, as the single barrier's does).
TEST(PotentialFieldPaperMap, ReachesTheTargetFromTheOffAxisStarts) {
  const EnvironmentSpec env = map("paper_ex52");
  const auto c = potentialFieldController(env, {});
  int tried = 0;
  for (const NamedStart& s : env.starts) {
    if (s.position.y() == 0) continue;
    ++tried;
    const SimulationResult r = run(env, c, v2(s.position.x(), s.position.y()), 30.0);
    EXPECT_EQ(r.outcome, Outcome::kReached) << s.name;
    EXPECT_GT(r.minTerminalValue[1], 0.0) << s.name;  // never touched the disk
  }
  EXPECT_EQ(tried, 4);
  const auto field = potentialFieldOn(env.target, env.obstacles, env.vehicleRadius, {});
  const PotentialField& u = *field;
  int minima = 0;
  for (const CriticalPoint& p : criticalPoints(env, u)) minima += p.kind == CriticalKind::kMinimum;
  EXPECT_EQ(minima, 1);  // only the target: a convex obstacle has no trap
}

std::string refusal(const PotentialFieldParameters& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PotentialFieldParameters, ValidateNamesTheField) {
  PotentialFieldParameters p;
  EXPECT_EQ(refusal(p), "");
  p.kAtt = 0;
  EXPECT_EQ(refusal(p), "k_att: must be > 0 (got 0)");
  p.kAtt = 1;
  p.eta = -1;
  EXPECT_EQ(refusal(p), "eta: must be > 0 (got -1)");
  p.eta = 0.1;
  p.rho0 = std::nan("");
  EXPECT_EQ(refusal(p), "rho0: must be > 0 (got nan)");
  p.rho0 = 0;
  EXPECT_EQ(refusal(p), "rho0: must be > 0 (got 0)");
  p.rho0 = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(p), "rho0: must be <= 1000000 m (got inf)");
  p.rho0 = 1;
  p.kAtt = 1e4;
  EXPECT_EQ(refusal(p), "k_att: must be <= 1000 1/s (got 10000)");
  EXPECT_THROW(potentialFieldController(map("paper_ex52"), p), std::invalid_argument);
}

// ---- R^3 ----

using namespace hb::test3d;

TEST(PotentialFieldIn3d, ValueAndGradientOfOneBall) {
  const EnvironmentSpec e = ballMap();
  PotentialFieldParameters p;
  p.kAtt = 2.0;
  p.eta = 0.3;
  p.rho0 = 1.0;
  const PotentialField u(e.target, pieces(e), field(e), p);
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

TEST(PotentialFieldIn3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec e = ballMap(forest);
    const auto c = makePotentialField(e.target, pieces(e), field(e), PotentialFieldParameters{});
    for (const Vec& x0 : genericStarts()) {
      if (field(e)->clearance(x0).distance <= 0.05) continue;
      const SimulationResult r = test3d::run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
    }
  }
}

}  // namespace
}  // namespace hb
