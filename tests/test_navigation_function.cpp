// Rimon-Koditschek navigation function (controllers/navigation_function.hpp) on the sphere world
// environments/maps/sphere_disk.yaml: the log-domain value and gradient against a long double
// direct formula and finite differences up to kappa = 1e4; the published property (above the
// kappa threshold the target is the only minimum and every other critical point a
// non-degenerate saddle, one per obstacle) and its failure at kappa = 1 (a spurious minimum);
// the gradient flow from the map's starts; where it applies; parameter validation. In R^3 (the
// ball inscribed in a 3-D map's bounds, tests/sphere_world3d.hpp): phi = 0 at the target and
// -> 1 on every boundary, values in [0, 1), gradient against central differences, grad psi
// parallel to grad phi, the target reached from generic starts with positive clearance within
// the speed bound, and applies() refusing non-sphere worlds.
#include "controllers/navigation_function.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>

#include "analysis/critical_points.hpp"
#include "controllers/gradient_controller.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/rng.hpp"
#include "core/simulator.hpp"
#include "core/single_integrator.hpp"
#include "core/terminal_set.hpp"
#include "environments/environment_loader.hpp"
#include "environments/hazard_sets.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

const EnvironmentSpec& sphereDisk() {
  static const EnvironmentSpec env = hb::testing::shippedMap("sphere_disk");
  return env;
}

// phi and grad phi in long double (64-bit mantissa, exponents to 1e4932: gamma^kappa and beta
// stay representable up to kappa = 1000 on this map), without logarithms. `naive`: the quotient
// rule on gamma / s^(1/kappa), s = gamma^kappa + beta, an independent derivation, but its two
// terms cancel when gamma^kappa >> beta, so it is a reference only for small kappa. Otherwise
// the cancellation-free form grad phi = (beta / s) [grad gamma / s^(1/kappa) - (phi / kappa)
// grad beta / beta], valid at every kappa (and checked against finite differences below).
struct Reference {
  long double phi;
  long double gx, gy;
};

Reference reference(const NavigationFunction& f, double x, double y, bool naive) {
  using L = long double;
  const L k = f.kappa();
  const L ex = x - f.target()[0], ey = y - f.target()[1];
  const L gamma = ex * ex + ey * ey;
  const SphereBall& w = f.workspace();
  const L wx = x - w.center[0], wy = y - w.center[1];
  L beta = L(w.radius) * w.radius - (wx * wx + wy * wy);
  L dbx = -2 * wx / beta, dby = -2 * wy / beta;  // sum grad beta_i / beta_i
  for (const SphereBall& o : f.obstacles()) {
    const L ox = x - o.center[0], oy = y - o.center[1];
    const L b = ox * ox + oy * oy - L(o.radius) * o.radius;
    beta *= b;
    dbx += 2 * ox / b;
    dby += 2 * oy / b;
  }
  const L s = powl(gamma, k) + beta;
  const L root = powl(s, 1 / k);
  const L phi = gamma / root;
  const L dgx = 2 * ex, dgy = 2 * ey;
  if (naive) {
    const L c = gamma / k / (s * root), kg = k * powl(gamma, k - 1);
    return {phi, dgx / root - c * (kg * dgx + beta * dbx),
            dgy / root - c * (kg * dgy + beta * dby)};
  }
  const L m = beta / s;
  return {phi, m * (dgx / root - phi / k * dbx), m * (dgy / root - phi / k * dby)};
}

// Points in the free space, seeded.
std::vector<Vec> freePoints(const NavigationFunction& f, int n) {
  Rng rng(7);
  std::vector<Vec> out;
  while (static_cast<int>(out.size()) < n) {
    const Vec q = v2(rng.uniform(-10, 10), rng.uniform(-10, 10));
    if (f.domainClearance(q) > 1e-3) out.push_back(q);
  }
  return out;
}

// Relative accuracy: ~1e-16 away from the boundary; near it beta_i = (d - r)(d + r) inherits the
// rounding of d = |q - q_i| (relative 1e-16 d / (d - r): 1e-13 at a clearance of 1e-3 m),
// which bounds any double evaluation from the same input.
TEST(NavigationFunction, MatchesTheDirectFormulaInLongDouble) {
  for (double kappa : {1.0, 2.0, 5.0, 20.0, 100.0, 1000.0}) {
    const auto f = makeNavigationFunctionPotential(sphereDisk(), kappa);
    double worstValue = 0, worstGradient = 0;
    for (const Vec& q : freePoints(*f, 400)) {
      Vec g(2);
      const double phi = f->valueAndGradient(q, g);
      ASSERT_TRUE(std::isfinite(phi)) << kappa;
      for (bool naive : {false, true}) {
        if (naive && kappa > 5) continue;
        const Reference r = reference(*f, q[0], q[1], naive);
        worstValue = std::max(worstValue, double(std::abs((phi - r.phi) / r.phi)));
        const long double gn = std::hypot(r.gx, r.gy);
        if (gn < 1e-290L) {  // flat to below double's range: only |g| ~ 0 can be asked
          EXPECT_LT(g.norm(), 1e-280);
          continue;
        }
        worstGradient = std::max(worstGradient, double(std::hypot(g[0] - r.gx, g[1] - r.gy) / gn));
      }
    }
    EXPECT_LT(worstValue, 1e-11) << "kappa " << kappa;
    EXPECT_LT(worstGradient, 1e-10) << "kappa " << kappa;
    std::printf("kappa %g: worst relative error value %.3g, gradient %.3g\n", kappa, worstValue,
                worstGradient);
  }
}

// At large kappa the direct formula overflows double (gamma^kappa ~ 1e2600 at kappa 1000) and
// would give 0/0 or inf/inf; the log-domain gradient agrees with central differences of the
// log-domain value.
TEST(NavigationFunction, GradientMatchesFiniteDifferencesAtLargeKappa) {
  for (double kappa : {1000.0, 10000.0}) {
    const auto f = makeNavigationFunctionPotential(sphereDisk(), kappa);
    int checked = 0;
    // At large kappa phi differs from 1 (to double precision) only where gamma^kappa <~ beta,
    // i.e. within about 1 m of the target here: the points are drawn there.
    Rng rng(11);
    for (int n = 0; n < 200; ++n) {
      const double a = rng.uniform(0, 2 * M_PI), r = 1.5 * std::sqrt(rng.uniform());
      const Vec q = v2(6 + r * std::cos(a), r * std::sin(a));
      Vec g(2);
      const double phi = f->valueAndGradient(q, g);
      ASSERT_TRUE(std::isfinite(phi) && phi > 0 && phi <= 1) << q.transpose();
      ASSERT_TRUE(std::isfinite(g[0]) && std::isfinite(g[1]));
      const double h = 1e-6;
      const Vec fd = v2((f->value(q + v2(h, 0)) - f->value(q - v2(h, 0))) / (2 * h),
                        (f->value(q + v2(0, h)) - f->value(q - v2(0, h))) / (2 * h));
      // Where phi is flat to below the differences' rounding, there is nothing to compare.
      if (g.norm() < 1e-6) continue;
      EXPECT_LT((fd - g).norm(), 1e-5 * g.norm() + 1e-9)
          << "kappa " << kappa << " at " << q.transpose();
      ++checked;
    }
    EXPECT_GT(checked, 50) << kappa;
    std::printf("kappa %g: %d of 200 points with |grad phi| >= 1e-6 agree\n", kappa, checked);
  }
}

TEST(NavigationFunction, ZeroAtTheTargetOneOnTheBoundaryInfiniteOutside) {
  const auto f = makeNavigationFunctionPotential(sphereDisk(), 50);
  Vec g(2);
  EXPECT_EQ(f->valueAndGradient(v2(6, 0), g), 0.0);
  EXPECT_EQ(g.norm(), 0.0);
  EXPECT_NEAR(f->value(v2(2 + 1.2 + 1e-9, 0)), 1.0, 1e-6);  // obstacle 'mid'
  EXPECT_NEAR(f->value(v2(0, 10 - 1e-9)), 1.0, 1e-6);       // workspace circle
  EXPECT_EQ(f->value(v2(2, 0)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(f->value(v2(9, 9)), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(f->domainClearance(v2(-1, 0)), 3 - 1.2, 1e-12);
}

// Critical points of phi on sphere_disk, searched on its shape psi (same points, same kinds; see
// NavigationFunctionShape), over the whole workspace disk.
std::vector<CriticalPoint> criticalPoints(double kappa) {
  const auto phi = makeNavigationFunctionPotential(sphereDisk(), kappa);
  const NavigationFunctionShape psi(phi);
  CriticalPointOptions o;
  o.lo = Eigen::Vector2d(-10, -10);
  o.hi = Eigen::Vector2d(10, 10);
  o.gridPerAxis = 80;
  o.randomSeeds = 400;
  auto inside = [phi](const Eigen::Vector2d& p) {
    return phi->domainClearance(v2(p.x(), p.y())) > 1e-6;
  };
  return findCriticalPoints(psi, inside, o);
}

int count(const std::vector<CriticalPoint>& pts, CriticalKind kind) {
  return static_cast<int>(std::count_if(pts.begin(), pts.end(),
                                        [kind](const CriticalPoint& c) { return c.kind == kind; }));
}

// Index of the obstacle whose boundary is nearest to p.
int nearestObstacle(const EnvironmentSpec& env, const Eigen::Vector2d& p) {
  int best = -1;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
    const double di = (p - env.obstacles[i].center).norm() - env.obstacles[i].radius;
    if (di < d) {
      d = di;
      best = static_cast<int>(i);
    }
  }
  return best;
}

// Rimon and Koditschek's theorem, measured: above the threshold the target is the only minimum,
// and the other critical points are non-degenerate saddles, one per obstacle (4 on this map),
// with no maximum. On sphere_disk the property starts between kappa 5.1 and 5.2 (next test).
TEST(NavigationFunction, AboveTheThresholdTheTargetIsTheOnlyMinimumAndOneSaddlePerObstacle) {
  const EnvironmentSpec& env = sphereDisk();
  for (double kappa : {5.2, 6.0, 10.0, 20.0, 100.0}) {
    const std::vector<CriticalPoint> pts = criticalPoints(kappa);
    ASSERT_EQ(count(pts, CriticalKind::kMinimum), 1) << kappa;
    EXPECT_EQ(count(pts, CriticalKind::kMaximum), 0) << kappa;
    EXPECT_EQ(count(pts, CriticalKind::kDegenerate), 0) << kappa;
    ASSERT_EQ(count(pts, CriticalKind::kSaddle), static_cast<int>(env.obstacles.size())) << kappa;
    const auto phi = makeNavigationFunctionPotential(env, kappa);
    std::set<int> owners;
    for (const CriticalPoint& c : pts) {
      Vec g(2);
      phi->valueAndGradient(v2(c.position.x(), c.position.y()), g);
      if (c.kind == CriticalKind::kMinimum) {
        EXPECT_LT((c.position - Eigen::Vector2d(6, 0)).norm(), 1e-8) << kappa;
        continue;
      }
      // Non-degenerate: both eigenvalues well away from zero relative to the larger.
      EXPECT_LT(c.eigenvalues[0], -1e-4 * c.eigenvalues[1]) << kappa;
      owners.insert(nearestObstacle(env, c.position));
      // A critical point of phi itself: grad phi vanishes to rounding there.
      EXPECT_LT(g.norm(), 1e-9) << kappa << " at " << c.position.transpose();
      std::printf(
          "kappa %g: saddle at (%.6f, %.6f) next to '%s', eigenvalues of psi %.4g, %.4g\n", kappa,
          c.position.x(), c.position.y(),
          env.obstacles[static_cast<std::size_t>(nearestObstacle(env, c.position))].name.c_str(),
          c.eigenvalues[0], c.eigenvalues[1]);
    }
    EXPECT_EQ(owners.size(), env.obstacles.size()) << "one saddle per obstacle, kappa " << kappa;
  }
}

// Below the threshold phi is not a navigation function on this map: a spurious minimum west of
// the obstacles (with one more saddle beside it) at kappa = 1 (and a second by the north rim),
// 2 and 5, and still at 5.1.
TEST(NavigationFunction, BelowTheThresholdThereIsASpuriousMinimum) {
  for (double kappa : {1.0, 2.0, 5.0, 5.1}) {
    const std::vector<CriticalPoint> pts = criticalPoints(kappa);
    int spurious = 0;
    for (const CriticalPoint& c : pts) {
      if (c.kind != CriticalKind::kMinimum) continue;
      if ((c.position - Eigen::Vector2d(6, 0)).norm() < 1e-6) continue;
      ++spurious;
      EXPECT_LT(c.position.x(), 0) << kappa;  // on the far side of the obstacles from the target
      std::printf("kappa %g: spurious minimum at (%.6f, %.6f)\n", kappa, c.position.x(),
                  c.position.y());
    }
    EXPECT_GE(spurious, 1) << kappa;  // kappa 1: two, the second by the north rim
  }
}

// At kappa = 1000 the saddles sit within millimetres of the obstacles; a search in a small box
// around each obstacle still finds exactly one saddle there and no minimum.
TEST(NavigationFunction, AtKappaThousandEachObstacleHasOneSaddle) {
  const EnvironmentSpec& env = sphereDisk();
  const auto phi = makeNavigationFunctionPotential(env, 1000);
  const NavigationFunctionShape psi(phi);
  for (const ObstacleSpec& ob : env.obstacles) {
    CriticalPointOptions o;
    o.lo = ob.center.array() - (ob.radius + 0.1);
    o.hi = ob.center.array() + (ob.radius + 0.1);
    o.gridPerAxis = 120;
    o.randomSeeds = 400;
    auto inside = [phi](const Eigen::Vector2d& p) {
      return phi->domainClearance(v2(p.x(), p.y())) > 1e-9;
    };
    const auto pts = findCriticalPoints(psi, inside, o);
    EXPECT_EQ(count(pts, CriticalKind::kSaddle), 1) << ob.name;
    EXPECT_EQ(pts.size(), 1u) << ob.name;
    for (const CriticalPoint& c : pts)
      std::printf("kappa 1000: %s at (%.6f, %.6f), clearance %.3g m from '%s'\n", toString(c.kind),
                  c.position.x(), c.position.y(), (c.position - ob.center).norm() - ob.radius,
                  ob.name.c_str());
  }
}

// ---- the gradient flow -------------------------------------------------------------------------

SimulationResult run(const std::shared_ptr<const Controller>& c, const Vec& x0, double horizon) {
  const EnvironmentSpec& env = sphereDisk();
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2, 2.0), c);
  const GoalBalls goal({v2(env.target.x(), env.target.y())}, 0.05);
  const WorkspaceExit exit(env);
  SimulationOptions o;
  o.horizon = horizon;
  o.recordArc = false;
  ZeroNoise noise;
  return Simulator(o).run(loop, noise, x0, 0, {&goal, &exit}, 1);
}

// From every named start of the map, without noise, the normalised flow (the default, 1 m/s)
// reaches the target, inside the free space all along (phi < 1 would be violated otherwise: the
// flow decreases phi, which is 1 on the boundary).
TEST(NavigationFunctionFlow, ReachesTheTargetFromTheMapsStarts) {
  const EnvironmentSpec& env = sphereDisk();
  for (double kappa : {6.0, 10.0, 100.0}) {
    NavigationFunctionParameters p;
    p.kappa = kappa;
    const auto c = makeNavigationFunction(env, p);
    const auto phi = makeNavigationFunctionPotential(env, kappa);
    for (const NamedStart& s : env.starts) {
      const Vec x0 = v2(s.position.x(), s.position.y());
      const SimulationResult r = run(c, x0, 60);
      EXPECT_EQ(r.outcome, Outcome::kReached) << s.name << " kappa " << kappa;
      EXPECT_GT(r.minTerminalValue[1], 0.0) << s.name;  // never left the disk
      EXPECT_LT(r.t, 30.0) << s.name;
    }
  }
  // The plain gradient flow u = -grad phi (speed 0) descends phi along the same paths, but
  // hardly moves: from behind_mid at kappa 6, phi = 1 - 1e-9 and the flow covers about 4 cm in
  // 600 s. This is why the contender's default is the normalised flow.
  NavigationFunctionParameters plain;
  plain.kappa = 6;
  plain.speed = 0;
  const auto phi = makeNavigationFunctionPotential(env, plain.kappa);
  const Vec x0 = v2(-1, 0.3);
  const SimulationResult r = run(makeNavigationFunction(env, plain), x0, 600);
  EXPECT_LT(phi->value(r.x), phi->value(x0));
  EXPECT_LT((r.x - v2(6, 0)).norm(), (x0 - v2(6, 0)).norm());
  std::printf(
      "plain gradient flow, kappa 6, from behind_mid: %s after %.1f s at (%.3f, %.3f), "
      "phi %.3g -> %.3g\n",
      std::string(toString(r.outcome)).c_str(), r.t, r.x[0], r.x[1], phi->value(x0),
      phi->value(r.x));
}

// ---- where it applies -------------------------------------------------------------------------

std::string reason(const std::string& yaml) {
  const auto why = navigationFunctionApplies(parseEnvironment(yaml, "m.yaml"));
  return why ? *why : "";
}

TEST(NavigationFunctionApplies, OnlyToSphereWorlds) {
  EXPECT_FALSE(navigationFunctionApplies(sphereDisk()).has_value());
  const std::string head = "name: m\nbounds: {lo: [-5, -5], hi: [5, 5]}\ntarget: [3, 0]\n";
  const std::string disk = "workspace: {type: circle, center: [0, 0], radius: 5}\n";
  EXPECT_EQ(reason(head), "not a sphere world: the map has no workspace disk");
  EXPECT_EQ(
      reason(head + disk + "obstacles:\n  - {name: b, type: box, center: [0, 0], size: [1, 1]}\n"),
      "not a sphere world: obstacle 'b' is not a circle");
  EXPECT_EQ(
      reason(head + disk +
             "obstacles:\n  - {name: a, type: circle, center: [0, 0], radius: 1}\n"
             "  - {name: b, type: circle, center: [2, 0], radius: 1}\n"),
      "not a sphere world: obstacles 'a' and 'b' (grown by the vehicle radius) overlap or touch");
  // Disjoint, but not once grown by the vehicle radius.
  EXPECT_EQ(
      reason(head + "vehicle_radius: 0.1\n" + disk +
             "obstacles:\n  - {name: a, type: circle, center: [0, 0], radius: 1}\n"
             "  - {name: b, type: circle, center: [2.1, 0], radius: 1}\n"),
      "not a sphere world: obstacles 'a' and 'b' (grown by the vehicle radius) overlap or touch");
  EXPECT_EQ(
      reason(head + disk + "obstacles:\n  - {name: a, type: circle, center: [4, 0], radius: 1}\n"),
      "not a sphere world: obstacle 'a' (grown by the vehicle radius) touches or crosses the "
      "workspace circle");
  EXPECT_EQ(reason(head + disk +
                   "obstacles:\n  - {name: a, type: circle, center: [3, 0], radius: 0.5}\n"),
            "the target is not in the free space (inside an obstacle or on a boundary)");
  EXPECT_EQ(reason("name: m\nbounds: {lo: [-5, -5], hi: [5, 5]}\ntarget: [5, 0]\n" + disk),
            "the target is not in the free space (inside an obstacle or on a boundary)");
  // The factory refuses with the same reason.
  try {
    makeNavigationFunction(parseEnvironment(head, "m.yaml"), {});
    ADD_FAILURE() << "accepted a map without a workspace disk";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "not a sphere world: the map has no workspace disk");
  }
}

std::string refusal(const NavigationFunctionParameters& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(NavigationFunctionParameters, ValidateNamesTheField) {
  NavigationFunctionParameters p;
  EXPECT_EQ(refusal(p), "");
  p.kappa = 0;
  EXPECT_EQ(refusal(p), "kappa: must be > 0 (got 0)");
  p.kappa = -1;
  EXPECT_EQ(refusal(p), "kappa: must be > 0 (got -1)");
  p.kappa = std::nan("");
  EXPECT_EQ(refusal(p), "kappa: must be > 0 (got nan)");
  p.kappa = 1e5;
  EXPECT_EQ(refusal(p), "kappa: must be <= 10000 (got 100000)");
  p.kappa = 1e4;
  EXPECT_EQ(refusal(p), "");
  p.speed = -0.5;
  EXPECT_EQ(refusal(p), "speed: must be >= 0 m/s (got -0.5)");
  p.speed = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(p), "speed: must be <= 1000 m/s (got inf)");
  p.speed = 0;
  EXPECT_EQ(refusal(p), "");
  EXPECT_THROW(makeNavigationFunction(sphereDisk(), NavigationFunctionParameters{-2, 1}),
               std::invalid_argument);
}

// ---- the workspace disk as a terminal set ---------------------------------------------------

TEST(WorkspaceDiskExit, LeavingTheDiskByTheVehicleRadiusIsLeftWorkspace) {
  EnvironmentSpec env = sphereDisk();
  env.vehicleRadius = 0.5;
  const WorkspaceExit exit(env);
  EXPECT_EQ(exit.outcome(), Outcome::kLeftWorkspace);
  EXPECT_NEAR(exit.value(v2(0, 0)), 9.5, 1e-6);
  EXPECT_NEAR(exit.value(v2(0, 9)), 0.5, 1e-6);
  EXPECT_LT(exit.value(v2(9.6, 0)), 0.0);    // the vehicle's disk pokes out of the workspace
  EXPECT_LT(exit.value(v2(7.5, 7.5)), 0.0);  // inside the box, outside the disk
  const WorkspaceExit box(env.boundsLo, env.boundsHi);
  EXPECT_GT(box.value(v2(7.5, 7.5)), 0.0);  // the box alone does not see it
}

// ---- R^3: sphere worlds in the ball inscribed in a 3-D map's bounds ----

using namespace hb::test3d;

TEST(NavigationFunctionIn3d, ZeroAtTheTargetOneOnEveryBoundary) {
  const EnvironmentSpec e = ballMap(true);
  for (const double kappa : {2.0, 10.0, 100.0}) {
    const auto phi = makeNavigationFunctionPotential(e, kappa);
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
        const Eigen::Vector3d p = b.center.head<3>() + (b.radius + 1e-12) * d;
        const Eigen::Vector3d p9 = b.center.head<3>() + (b.radius + 1e-9) * d;
        const Vec q = v3(p.x(), p.y(), p.z());
        EXPECT_NEAR(phi->value(q), 1.0, 1e-7) << kappa;
        EXPECT_LE(1 - phi->value(q), 1e-2 * (1 - phi->value(v3(p9.x(), p9.y(), p9.z()))) + 1e-15);
        const Eigen::Vector3d in = b.center.head<3>() + (b.radius - 1e-9) * d;
        EXPECT_EQ(phi->value(v3(in.x(), in.y(), in.z())), INFINITY);
      }
      const SphereBall& w = phi->workspace();
      const Eigen::Vector3d p = w.center.head<3>() + (w.radius - 1e-12) * d;
      const Eigen::Vector3d p9 = w.center.head<3>() + (w.radius - 1e-9) * d;
      if (phi->domainClearance(v3(p9.x(), p9.y(), p9.z())) > 0) {
        const double gap = 1 - phi->value(v3(p.x(), p.y(), p.z()));
        EXPECT_LT(gap, 1e-4);
        EXPECT_LE(gap, 1e-2 * (1 - phi->value(v3(p9.x(), p9.y(), p9.z()))) + 1e-15);
      }
    }
  }
}

TEST(NavigationFunctionIn3d, GradientMatchesFiniteDifferencesAndShapeHasItsDirection) {
  const EnvironmentSpec e = ballMap(true);
  const auto phi = makeNavigationFunctionPotential(e, 4.0);
  const NavigationFunctionShape psi(phi);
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

TEST(NavigationFunctionIn3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec e = ballMap(forest);
    NavigationFunctionParameters p;
    p.kappa = 10.0;
    p.speed = 1.0;
    const auto c = makeNavigationFunction(e, p);
    for (const Vec& x0 : genericStarts()) {
      const SimulationResult r = test3d::run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
    }
  }
}

TEST(NavigationFunctionIn3d, RefusesWhatIsNotASphereWorld) {
  EnvironmentSpec e = ballMap();
  EXPECT_FALSE(navigationFunctionApplies(e));
  SolidSpec box = sphere("crate", Eigen::Vector3d(-2, 0, 0), 0.3);
  box.kind = SolidKind::kBox;
  box.halfExtents = Eigen::Vector3d::Constant(0.3);
  e.solids.push_back(box);
  ASSERT_TRUE(navigationFunctionApplies(e));
  EXPECT_NE(navigationFunctionApplies(e)->find("'crate' is not a sphere"), std::string::npos);
  e = ballMap();
  e.solids.push_back(sphere("touching", Eigen::Vector3d(0, 1.5, 0), 0.4));
  EXPECT_NE(navigationFunctionApplies(e)->find("overlap or touch"), std::string::npos);
  e = ballMap();
  e.solids.push_back(sphere("rim", Eigen::Vector3d(0, 3.5, 0), 0.4));
  EXPECT_NE(navigationFunctionApplies(e)->find("workspace ball"), std::string::npos);
  e = ballMap();
  e.target = Eigen::Vector3d(3.9, 3.9, 0);  // in the box, outside its inscribed ball
  EXPECT_NE(navigationFunctionApplies(e)->find("target"), std::string::npos);
  EXPECT_THROW(makeNavigationFunction(e, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hb
