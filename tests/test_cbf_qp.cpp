// The CBF-QP safety filter (controllers/cbf_qp_controller.hpp) and the reproduction of Reis,
// Aguiar and Tabuada 2021 (tests/cbf_closed_forms.hpp) with the real FCL distances:
// parameters and their errors, the exactness of the pruning, the inside-obstacle and
// infeasible-QP behaviour, no allocation per evaluation, the boundary equilibrium (location,
// eigenvalues, the gain condition, its basin of attraction) and runs on the shipped maps. In R^3
// (against a closed-form sphere field, tests/sphere_world3d.hpp): every constraint satisfied by
// the QP's answer, the answer equal to the closed form with one active constraint and to the
// unpruned QP everywhere (isotropic and anisotropic K, with and without the nearest-first
// query), the ball map's target reached from generic starts with positive clearance and within
// the speed bound, the 3 x 3 gain and its validation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "controllers/cbf_qp_controller.hpp"
#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "tests/cbf_closed_forms.hpp"

#include "allocation_counter.hpp"
#include "tests/map_baselines.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

using test::cbfQpOn;

EnvironmentSpec map(const std::string& name) {
  return hb::testing::shippedMap(name);
}

CbfQpParameters isotropic(double k, double alpha = 1.0) {
  CbfQpParameters p;
  p.k = k;
  p.alpha = alpha;
  return p;
}

CbfQpParameters full(double kxx, double kxy, double kyy, double alpha = 1.0) {
  CbfQpParameters p;
  p.kxx = kxx;
  p.kxy = kxy;
  p.kyy = kyy;
  p.alpha = alpha;
  return p;
}

std::string errorOf(const CbfQpParameters& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A Problem on the map whose controller is the CBF-QP (goal ball, collision with the true
// obstacles and the workspace exit come from makeMapProblem).
struct CbfMap {
  EnvironmentSpec env;
  MapFields fields;
  explicit CbfMap(const std::string& name) : env(map(name)), fields(buildMapFields(env)) {}
  Problem problem(const CbfQpParameters& p, const std::optional<VehicleSpec>& v = {}) const {
    ControllerSpec s;
    s.kind = "single-barrier";
    Problem pr = makeMapProblem(env, fields, s, v);
    pr.controller = cbfQpOn(env, p);
    pr.system = std::make_shared<ClosedLoop>(pr.plant, pr.controller);
    return pr;
  }
};

TrialResult run(const Problem& p, const Point2& start, double horizon = 30.0) {
  TrialSpec t;
  t.start = Vec(2);
  t.start << start.x(), start.y();
  t.noise.kind = "zero";
  t.simulation.horizon = horizon;
  t.simulation.recordArc = false;
  t.goalRadius = 0.05;
  return runTrial(p, t);
}

Point2 at(const Vec& v) {
  return Point2(v[0], v[1]);
}

// ---- parameters ----

TEST(CbfQpParameters, ValidDefaultsAndGains) {
  EXPECT_EQ(errorOf({}), "");
  EXPECT_EQ(gainMatrix({}), Eigen::Matrix2d::Identity());
  EXPECT_EQ(gainMatrix(isotropic(2.5)), 2.5 * Eigen::Matrix2d::Identity());
  Eigen::Matrix2d k;
  k << 1, 0.5, 0.5, 4;
  EXPECT_EQ(gainMatrix(full(1, 0.5, 4)), k);
  EXPECT_EQ(errorOf(full(1, 0.5, 4)), "");
}

TEST(CbfQpParameters, ErrorsNameTheFieldAndTheRange) {
  CbfQpParameters p;
  p.alpha = -1;
  EXPECT_EQ(errorOf(p).rfind("alpha: must be > 0 (got -1; allowed range (0, 1000] 1/s)", 0), 0u)
      << errorOf(p);
  p.alpha = NAN;
  EXPECT_EQ(errorOf(p).rfind("alpha: must be finite", 0), 0u);
  EXPECT_EQ(errorOf(isotropic(0)).rfind("k: must be > 0 (got 0", 0), 0u);
  EXPECT_EQ(errorOf(isotropic(1e4)).rfind("k: must be <= 1000", 0), 0u);
  CbfQpParameters both = full(1, 0, 1);
  both.k = 1;
  EXPECT_EQ(errorOf(both).rfind("k: give either k or", 0), 0u);
  CbfQpParameters partial;
  partial.kxx = 1;
  partial.kxy = 0;
  EXPECT_EQ(errorOf(partial).rfind("kyy: missing", 0), 0u);
  EXPECT_EQ(errorOf(full(-1, 0, 1))
                .rfind("kxx: K = [[kxx, kxy], [kxy, kyy]] must be positive "
                       "definite",
                       0),
            0u);
  const std::string indefinite = errorOf(full(1, 2, 1));
  EXPECT_EQ(indefinite.rfind("kyy: K = [[kxx, kxy], [kxy, kyy]] must be positive definite", 0), 0u)
      << indefinite;
  EXPECT_NE(indefinite.find("got -3"), std::string::npos) << indefinite;
  EXPECT_EQ(errorOf(full(1, 0, INFINITY)).rfind("kyy: must be finite", 0), 0u);
  CbfQpParameters esc;
  esc.escapeSpeed = -2;
  EXPECT_EQ(errorOf(esc).rfind("escape_speed: must be a finite number in [0, 1000]", 0), 0u);
  EXPECT_THROW(cbfQpOn(map("paper_ex52"), full(1, 2, 1)), std::invalid_argument);
}

// ---- the filter ----

TEST(CbfQp, FarFromObstaclesItIsTheNominal) {
  const EnvironmentSpec env = map("forest20");
  // A slow nominal (|u_nom| = 1.1 m/s) at the north-west corner: the nearest tree is 1.5 m away,
  // so alpha h > |u_nom| for every tree and no constraint can bind: one broadphase query cut off
  // at |u_nom| / alpha says so, and no tree is queried on its own.
  const auto cHolder = cbfQpOn(env, isotropic(0.1));
  const CbfQpController& c = *cHolder;
  const Point2 y(0, 4.5);
  const CbfQpStep s = c.step(y);
  EXPECT_EQ(s.outcome, CbfQpOutcome::kFiltered);
  EXPECT_EQ(s.activeCount, 0);
  EXPECT_EQ(s.queried, 1);
  EXPECT_NEAR((s.u - (-c.gain() * (y - env.target))).norm(), 0.0, 1e-12);
}

// The pruning never changes the answer: pruned and unpruned QP agree at random points of maps
// with disks, boxes, convex and non-convex polygons, inside obstacles included.
TEST(CbfQp, PruningIsExact) {
  for (const char* name : {"forest20", "clutter", "sphere_world", "narrow_gap"}) {
    const EnvironmentSpec env = map(name);
    for (const CbfQpParameters& p : {isotropic(1.0), isotropic(3.0, 0.3), full(1, 0.4, 5, 2)}) {
      const auto cHolder = cbfQpOn(env, p);
      const CbfQpController& c = *cHolder;
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> ux(env.boundsLo.x(), env.boundsHi.x()),
          uy(env.boundsLo.y(), env.boundsHi.y());
      int pruned = 0, binding = 0;
      for (int i = 0; i < 400; ++i) {
        const Point2 y(ux(rng), uy(rng));
        const CbfQpStep a = c.step(y), b = c.stepUnpruned(y);
        ASSERT_EQ(a.outcome, b.outcome) << name << " at " << y.transpose();
        EXPECT_LE((a.u - b.u).norm(), 1e-9 * (1 + b.u.norm())) << name << " at " << y.transpose();
        pruned += a.queried < b.queried;
        binding += b.activeCount > 0;
      }
      EXPECT_GT(pruned, 0) << name;    // the pruning does skip obstacles
      EXPECT_GT(binding, 20) << name;  // and constraints do bind at many of the points
    }
  }
}

// Each active constraint holds with equality, every constraint holds (grad h . u >= -alpha h),
// and u is the projection of u_nom: u - u_nom is a non-negative combination of the active
// gradients (checked through the unpruned QP's KKT on forest20 near trees).
TEST(CbfQp, ConstraintsHoldAtTheAnswer) {
  const EnvironmentSpec env = map("forest20");
  const auto cHolder = cbfQpOn(env, isotropic(1.0, 2.0));
  const CbfQpController& c = *cHolder;
  std::vector<ObstacleField> one;
  for (const ObstacleSpec& o : env.obstacles) one.emplace_back(std::vector<ObstacleSpec>{o}, 0.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), dist(0.01, 0.6);
  for (int i = 0; i < 300; ++i) {
    const ObstacleSpec& o = env.obstacles[static_cast<std::size_t>(i) % env.obstacles.size()];
    const double a = ang(rng);
    const Point2 y = o.center + (o.radius + dist(rng)) * Point2(std::cos(a), std::sin(a));
    const CbfQpStep s = c.step(y);
    ASSERT_EQ(s.outcome, CbfQpOutcome::kFiltered);
    for (std::size_t j = 0; j < one.size(); ++j) {
      const ClearanceQuery q = one[j].planarQuery(y);
      EXPECT_GE(q.gradient.dot(s.u), -2.0 * q.distance - 1e-9);
    }
    for (int j = 0; j < s.activeCount; ++j) {
      const ClearanceQuery q = one[static_cast<std::size_t>(s.active[j])].planarQuery(y);
      EXPECT_NEAR(q.gradient.dot(s.u), -2.0 * q.distance, 1e-9);
    }
  }
}

// Inside an obstacle (noise can put y there) the QP still answers: it asks for an outward
// speed of at least alpha times the depth.
TEST(CbfQp, InsideAnObstacleItDrivesOutAtAlphaTimesTheDepth) {
  const EnvironmentSpec env = map("reis_disk");  // disk (2, 0), r = 1, target (4, 0)
  const auto cHolder = cbfQpOn(env, isotropic(1.0, 1.5));
  const CbfQpController& c = *cHolder;
  const Point2 y(1.6, 0.3);  // depth 1 - 0.5 = 0.5
  const CbfQpStep s = c.step(y);
  EXPECT_EQ(s.outcome, CbfQpOutcome::kFiltered);
  EXPECT_NEAR(s.leastClearance, -0.5, 1e-9);
  const Point2 n = (y - Point2(2, 0)).normalized();
  EXPECT_NEAR(n.dot(s.u), 1.5 * 0.5, 1e-9);  // active: exactly alpha * depth outward
  ASSERT_EQ(s.activeCount, 1);
}

// Inside two overlapping disks whose outward directions oppose, no u satisfies both: the
// controller names the outcome, counts it, and drives out of the deeper disk at the escape speed.
TEST(CbfQp, InfeasibleQpEscapesAndIsCounted) {
  EnvironmentSpec env;
  env.name = "overlap";
  env.boundsLo = Point2(-3, -3);
  env.boundsHi = Point2(3, 3);
  env.target = Point2(2.5, 0);
  ObstacleSpec a, b;
  a.kind = b.kind = ObstacleKind::kCircle;
  a.center = Point2(-0.5, 0);
  b.center = Point2(0.5, 0);
  a.radius = 0.7;
  b.radius = 0.8;  // deeper at the midpoint: 0.3 against 0.2
  env.obstacles = {a, b};
  CbfQpParameters p;
  p.escapeSpeed = 1.25;
  const auto cHolder = cbfQpOn(env, p);
  const CbfQpController& c = *cHolder;
  c.resetCounts();
  const CbfQpStep s = c.step(Point2(0, 0));
  EXPECT_EQ(s.outcome, CbfQpOutcome::kInfeasible);
  EXPECT_STREQ(toString(s.outcome), "infeasible");
  EXPECT_EQ(s.leastObstacle, 1);
  EXPECT_NEAR((s.u - Point2(-1.25, 0)).norm(), 0.0, 1e-9);  // out of disk b, towards -x
  EXPECT_EQ(c.outcomeCounts()[static_cast<int>(CbfQpOutcome::kInfeasible)], 1);
  // Outside both: feasible again and counted as filtered.
  EXPECT_EQ(c.step(Point2(0, 1.5)).outcome, CbfQpOutcome::kFiltered);
  EXPECT_EQ(c.outcomeCounts()[static_cast<int>(CbfQpOutcome::kFiltered)], 1);
  // Without an escape speed the vehicle's bound is used, 1 m/s when unbounded.
  EXPECT_DOUBLE_EQ(cbfQpOn(env, CbfQpParameters{})->escapeSpeed(), 1.0);
  env.vehicle.maxSpeed = 2.0;
  EXPECT_DOUBLE_EQ(cbfQpOn(env, CbfQpParameters{})->escapeSpeed(), 2.0);
}

TEST(CbfQp, NonFiniteMeasurementGivesNonFiniteInput) {
  const auto c = cbfQpOn(map("paper_ex52"), {});
  Vec y(2), u(2);
  y << NAN, 0;
  c->control(y, 0, u);
  EXPECT_FALSE(u.allFinite());
}

TEST(CbfQp, ControlAllocatesNothing) {
  const EnvironmentSpec env = map("forest20");
  const auto c = cbfQpOn(env, full(1, 0.2, 3));
  Vec y(2), u(2);
  y << 3.0, -0.1;       // by a tree
  c->control(y, 0, u);  // FCL's one-time static tables
  const long before = hb::testing::allocationCount();
  for (int i = 0; i < 200; ++i) {
    y[0] = 2.9 + 0.001 * i;
    c->control(y, 0, u);
  }
  EXPECT_EQ(hb::testing::allocationCount() - before, 0);
}

// ---- Reis, Aguiar, Tabuada 2021 on reis_disk (disk (2, 0), r = 1, target (4, 0)) ----

DiskCbfProblem reisDisk(const Eigen::Matrix2d& k, double alpha = 1.0) {
  DiskCbfProblem d;
  d.centre = Point2(2, 0);
  d.radius = 1.0;
  d.goal = Point2(4, 0);
  d.gain = k;
  d.alpha = alpha;
  return d;
}

Eigen::Matrix2d diag(double a, double b) {
  Eigen::Matrix2d k = Eigen::Matrix2d::Zero();
  k(0, 0) = a;
  k(1, 1) = b;
  return k;
}

Point2 controllerU(const Controller& c, const Point2& x) {
  Vec y(2), u(2);
  y << x.x(), x.y();
  c.control(y, 0, u);
  return at(u);
}

// Central differences of the controller's u (FCL distances). Near x* the constraint is active on
// both sides of the boundary, so u is smooth there. Step 1e-4: FCL's nearest points (GJK on the
// cylinder) carry errors of ~1e-10 m, which a 1e-6 step turns into 2e-4 relative errors of the
// curvature term lambda / r; with 1e-4 they are ~1e-6 and the truncation error ~1e-8.
Eigen::Matrix2d finiteDifferenceJacobian(const Controller& c, const Point2& x) {
  const double h = 1e-4;
  Eigen::Matrix2d j;
  for (int k = 0; k < 2; ++k) {
    Point2 d = Point2::Zero();
    d[k] = h;
    j.col(k) = (controllerU(c, x + d) - controllerU(c, x - d)) / (2 * h);
  }
  return j;
}

TEST(ReisEquilibrium, ClosedFormIsAZeroOfTheController) {
  const EnvironmentSpec env = map("reis_disk");
  for (const Eigen::Matrix2d& k : {diag(1, 1), diag(1, 5), diag(2, 0.5)}) {
    const BoundaryEquilibrium e = axisEquilibrium(reisDisk(k, 1.3));
    EXPECT_NEAR((e.position - Point2(1, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(e.multiplier, 3.0 * k(0, 0), 1e-12);  // k_e (D + r)
    CbfQpParameters p = full(k(0, 0), 0, k(1, 1), 1.3);
    const auto cHolder = cbfQpOn(env, p);
    const CbfQpController& c = *cHolder;
    EXPECT_LE(controllerU(c, e.position).norm(), 1e-6);
    EXPECT_GT(controllerU(c, e.position + Point2(0, 0.05)).norm(), 1e-3);  // an isolated zero
  }
  // A gain not aligned with the axis: the equilibria move off it; each is still a zero.
  Eigen::Matrix2d k;
  k << 1.0, 0.8, 0.8, 3.0;
  const std::vector<BoundaryEquilibrium> eq = boundaryEquilibria(reisDisk(k));
  ASSERT_FALSE(eq.empty());
  const auto cHolder = cbfQpOn(env, full(1.0, 0.8, 3.0));
  const CbfQpController& c = *cHolder;
  for (const BoundaryEquilibrium& e : eq) {
    EXPECT_GT(std::abs(e.position.y()), 1e-3);
    EXPECT_LE(controllerU(c, e.position).norm(), 1e-6) << e.position.transpose();
  }
}

TEST(ReisEquilibrium, EigenvaluesMatchTheControllersJacobian) {
  const EnvironmentSpec env = map("reis_disk");
  for (const Eigen::Matrix2d& k : {diag(1, 1), diag(1, 5), diag(0.5, 4)}) {
    const DiskCbfProblem d = reisDisk(k, 1.3);
    const BoundaryEquilibrium e = axisEquilibrium(d);
    const auto cHolder = cbfQpOn(env, full(k(0, 0), 0, k(1, 1), 1.3));
    const CbfQpController& c = *cHolder;
    const Eigen::Matrix2d j = finiteDifferenceJacobian(c, e.position);
    EXPECT_LE((j - e.jacobian).norm(), 1e-5) << j << "\nvs\n" << e.jacobian;
    // Eigenvalues: -alpha across (x), k_e (D + r)/r - k_t along (y); J is diagonal here.
    EXPECT_NEAR(j(0, 0), -1.3, 1e-5);
    EXPECT_NEAR(j(1, 1), 3.0 * k(0, 0) - k(1, 1), 1e-5);
    EXPECT_NEAR(e.normalEigenvalue, -1.3, 1e-15);
    EXPECT_NEAR(e.tangentialEigenvalue, 3.0 * k(0, 0) - k(1, 1), 1e-12);
    // The squared barrier h = |x - c|^2 - r^2 (the paper's) has the same Jacobian there.
    Eigen::Matrix2d js;
    for (int a = 0; a < 2; ++a) {
      Point2 dx = Point2::Zero();
      dx[a] = 1e-6;
      js.col(a) = (diskFilterVelocity(d, e.position + dx, DiskBarrier::kSquared) -
                   diskFilterVelocity(d, e.position - dx, DiskBarrier::kSquared)) /
                  2e-6;
    }
    EXPECT_LE((js - e.jacobian).norm(), 1e-6);
    EXPECT_LE(diskFilterVelocity(d, e.position, DiskBarrier::kSquared).norm(), 1e-12);
  }
  // An off-axis equilibrium of a rotated gain: the general closed form against the controller.
  Eigen::Matrix2d k;
  k << 1.0, 0.8, 0.8, 3.0;
  const BoundaryEquilibrium e = boundaryEquilibria(reisDisk(k)).front();
  const auto cHolder = cbfQpOn(env, full(1.0, 0.8, 3.0));
  const CbfQpController& c = *cHolder;
  EXPECT_LE((finiteDifferenceJacobian(c, e.position) - e.jacobian).norm(), 1e-5);
}

TEST(ReisEquilibrium, GainConditionDecidesStability) {
  const DiskCbfProblem iso = reisDisk(diag(1, 1));
  EXPECT_DOUBLE_EQ(criticalGainRatio(iso), 3.0);              // 1 + D / r
  EXPECT_FALSE(axisEquilibrium(iso).asymptoticallyStable());  // saddle: k D / r = 2
  EXPECT_NEAR(axisEquilibrium(iso).tangentialEigenvalue, 2.0, 1e-12);
  EXPECT_FALSE(axisEquilibrium(reisDisk(diag(1, 2.9))).asymptoticallyStable());
  EXPECT_TRUE(axisEquilibrium(reisDisk(diag(1, 3.1))).asymptoticallyStable());
  EXPECT_TRUE(axisEquilibrium(reisDisk(diag(1, 5))).asymptoticallyStable());
  // On paper_ex52 (D = 2, r = 1/(20 sqrt 2)) the condition is k_t / k_e > 57.57.
  DiskCbfProblem ex52;
  ex52.centre = Point2(1, 0);
  ex52.radius = 1.0 / (20.0 * std::sqrt(2.0));
  ex52.goal = Point2(3, 0);
  EXPECT_NEAR(criticalGainRatio(ex52), 1.0 + 40.0 * std::sqrt(2.0), 1e-12);
}

// Simulated: with K = I only the axis start deadlocks (a saddle); with K = diag(1, 5), which
// satisfies k_t / k_e = 5 > 3, a set of starts of positive measure off the axis converges to the
// boundary equilibrium (1, 0).
TEST(ReisEquilibrium, AnisotropicGainCatchesAPositiveFractionOfStarts) {
  const CbfMap m("reis_disk");
  const Point2 xStar(1, 0);
  auto deadlocked = [&](const TrialResult& r) {
    return r.sim.outcome == Outcome::kTimeout && (at(r.sim.x) - xStar).norm() < 1e-2;
  };
  // K = I: the axis start stays on the axis and stops at x*; off-axis starts reach the goal.
  const Problem iso = m.problem(isotropic(1.0));
  EXPECT_TRUE(deadlocked(run(iso, Point2(-2, 0), 10.0)));
  // K = diag(1, 5).
  const Problem aniso = m.problem(full(1, 0, 5));
  int offAxis = 0, caught = 0, isoCaught = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 8; ++j) {
      const Point2 s(-2.0 + 0.3 * i, -1.0 + (2.0 / 7.0) * j);  // y never 0 on this grid
      ASSERT_GT(std::abs(s.y()), 0.1);
      ++offAxis;
      const TrialResult a = run(aniso, s, 20.0);
      EXPECT_NE(a.sim.outcome, Outcome::kCollision);
      caught += deadlocked(a);
      const TrialResult b = run(iso, s, 20.0);
      EXPECT_EQ(b.sim.outcome, Outcome::kReached) << s.transpose();
      isoCaught += deadlocked(b);
    }
  EXPECT_GT(caught, 0);
  EXPECT_GT(static_cast<double>(caught) / offAxis, 0.25);  // a positive fraction of the box
  EXPECT_EQ(isoCaught, 0);
  std::printf("reis_disk: K = diag(1, 5) catches %d of %d off-axis starts; K = I %d\n", caught,
              offAxis, isoCaught);
}

// The basin is a bounded set: over a box that also holds starts above and below the disk, some
// starts go round it (fraction < 1) and some deadlock (fraction > 0).
TEST(ReisEquilibrium, BasinIsAProperSubsetOfALargerBox) {
  const CbfMap m("reis_disk");
  const Problem aniso = m.problem(full(1, 0, 5));
  int starts = 0, caught = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 11; ++j) {
      const Point2 s(-2.0 + 0.5 * i, -2.5 + 0.5 * j);
      if ((s - Point2(2, 0)).norm() < 1.05 || s.y() == 0.0) continue;
      ++starts;
      const TrialResult r = run(aniso, s, 20.0);
      EXPECT_NE(r.sim.outcome, Outcome::kCollision) << s.transpose();
      caught += r.sim.outcome == Outcome::kTimeout && (at(r.sim.x) - Point2(1, 0)).norm() < 1e-2;
    }
  EXPECT_GT(caught, 0);
  EXPECT_LT(caught, starts);
  std::printf(
      "reis_disk: K = diag(1, 5) catches %d of %d off-axis starts in [-2, 3.5] x "
      "[-2.5, 2.5]\n",
      caught, starts);
}

// Noise does not free the stable equilibrium, and it makes it a collision: x* lies on the
// obstacle's boundary (h = 0), so measurement noise of 0.01 m held 0.01 s moves the true state
// across it. From starts that deadlock without noise none reaches the goal; each ends within
// 0.1 m of x*, in `collision` (the true obstacle, environments/hazard_sets.hpp) or `timeout`.
// With K = I the Theorem 2.6 adversary of the map (attacking the axis, the saddle's stable
// manifold) holds a start 5e-4 off the axis at the saddle, which without noise goes round.
TEST(ReisEquilibrium, NoiseTurnsTheDeadlockIntoContact) {
  const CbfMap m("reis_disk");
  auto noisy = [](const Point2& s, const char* kind, double eps, std::uint64_t seed) {
    TrialSpec t;
    t.start = Vec(2);
    t.start << s.x(), s.y();
    t.noise.kind = kind;
    t.noise.eps = eps;
    t.noise.tau = 0.01;
    t.simulation.horizon = 20.0;
    t.simulation.recordArc = false;
    t.goalRadius = 0.05;
    t.seed = seed;
    return t;
  };
  const Problem aniso = m.problem(full(1, 0, 5));
  int collisions = 0;
  for (int j = 0; j < 6; ++j) {
    const Point2 s(-2.0, -0.9 + 0.36 * j);
    const TrialResult r = runTrial(aniso, noisy(s, "uniform", 0.01, 100 + j));
    EXPECT_NE(r.sim.outcome, Outcome::kReached) << s.transpose();
    EXPECT_TRUE(r.sim.outcome == Outcome::kCollision || r.sim.outcome == Outcome::kTimeout);
    EXPECT_LE((at(r.sim.x) - Point2(1, 0)).norm(), 0.1) << s.transpose();
    collisions += r.sim.outcome == Outcome::kCollision;
  }
  std::printf("reis_disk, K = diag(1, 5), uniform noise 0.01: %d of 6 collide at x*\n", collisions);
  const Problem iso = m.problem(isotropic(1.0));
  const Point2 start(-2.0, 5e-4);
  EXPECT_EQ(run(iso, start, 20.0).sim.outcome, Outcome::kReached);
  const TrialResult r = runTrial(iso, noisy(start, "separatrix", 1e-3, 1));
  EXPECT_NE(r.sim.outcome, Outcome::kReached);
  EXPECT_LE((at(r.sim.x) - Point2(1, 0)).norm(), 1e-2);
  std::printf("reis_disk, K = I, separatrix adversary 1e-3: %s at (%g, %g)\n",
              std::string(toString(r.sim.outcome)).c_str(), r.sim.x[0], r.sim.x[1]);
}

// How each noise model moves the deadlock set: the 48 off-axis starts of [-2, -0.5] x [-1, 1]
// under every noise model at eps = 0.01 (held 0.01 s; the adversaries attack the axis), for
// K = I and K = diag(1, 5). Without noise K = diag(1, 5) catches all 48 and K = I none. The
// stable deadlock survives every noise model, as contact (x* is on the boundary): no start
// that it catches without noise reaches the goal with it.
TEST(ReisEquilibrium, EveryNoiseModelOnTheStartGrid) {
  const CbfMap m("reis_disk");
  for (const bool anisotropic : {false, true}) {
    const Problem p = m.problem(anisotropic ? full(1, 0, 5) : isotropic(1.0));
    for (const char* noise : {"zero", "uniform", "gaussian", "binary", "separatrix"}) {
      int reached = 0, collided = 0, stuck = 0, starts = 0;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 8; ++j) {
          TrialSpec t;
          t.start = Vec(2);
          t.start << -2.0 + 0.3 * i, -1.0 + (2.0 / 7.0) * j;
          t.noise.kind = noise;
          t.noise.eps = std::string(noise) == "zero" ? 0.0 : 0.01;
          t.noise.tau = 0.01;
          t.simulation.horizon = 20.0;
          t.simulation.recordArc = false;
          t.goalRadius = 0.05;
          t.seed = 1000 + static_cast<std::uint64_t>(8 * i + j);
          const TrialResult r = runTrial(p, t);
          ++starts;
          reached += r.sim.outcome == Outcome::kReached;
          collided += r.sim.outcome == Outcome::kCollision;
          stuck += r.sim.outcome == Outcome::kTimeout;
          EXPECT_NE(r.sim.outcome, Outcome::kNonFinite);
        }
      if (anisotropic) {
        EXPECT_EQ(reached, 0) << noise;
      }
      if (!anisotropic && std::string(noise) == "zero") {
        EXPECT_EQ(reached, starts);
      }
      std::printf("reis_disk %-14s %-10s reached %2d collision %2d timeout %2d of %d\n",
                  anisotropic ? "K=diag(1,5)" : "K=I", noise, reached, collided, stuck, starts);
    }
  }
}

// ---- shipped maps ----

// Every off-axis start reaches the target. x0_5 = (0.2, 0) lies on the axis, the stable
// manifold of the boundary saddle x* = (1 - r, 0) (the Reis equilibrium for K = I), and stays
// there: on the axis u has no y component at all (FCL's gradient is exactly (-1, 0)), so the
// solution stops at x* although its tangential eigenvalue is k D / r = 56.6 /s.
TEST(CbfQpMaps, ReachesTheTargetOnPaperEx52FromEveryOffAxisStart) {
  const CbfMap m("paper_ex52");
  const Point2 xStar(1.0 - 1.0 / (20.0 * std::sqrt(2.0)), 0.0);
  for (const std::optional<VehicleSpec>& v :
       {std::optional<VehicleSpec>{},
        std::optional<VehicleSpec>{VehicleSpec::singleIntegrator(2.0)}}) {
    const Problem p = m.problem({}, v);
    for (const NamedStart& s : m.env.starts) {
      const TrialResult r = run(p, s.position);
      if (s.position.y() != 0.0) {
        EXPECT_EQ(r.sim.outcome, Outcome::kReached) << s.name;
      } else {
        EXPECT_EQ(r.sim.outcome, Outcome::kTimeout) << s.name;
        EXPECT_LE((at(r.sim.x) - xStar).norm(), 1e-3) << s.name;
      }
    }
  }
}

TEST(CbfQpMaps, NeverCollidesOnClutterAndForest) {
  for (const char* name : {"clutter", "forest20"}) {
    const CbfMap m(name);
    for (const CbfQpParameters& par : {isotropic(1.0), full(1, 0, 4, 2)}) {
      const Problem p = m.problem(par, VehicleSpec::singleIntegrator(2.0));
      for (const NamedStart& s : m.env.starts) {
        const TrialResult r = run(p, s.position, 30.0);
        EXPECT_NE(r.sim.outcome, Outcome::kCollision) << name << " " << s.name;
        EXPECT_NE(r.sim.outcome, Outcome::kNonFinite) << name << " " << s.name;
        ASSERT_FALSE(r.sim.minTerminalValue.empty());
      }
    }
  }
}

// ---- R^3 ----

using namespace hb::test3d;

CbfQpParameters full3(double xx, double xy, double xz, double yy, double yz, double zz) {
  CbfQpParameters p;
  p.kxx = xx;
  p.kxy = xy;
  p.kxz = xz;
  p.kyy = yy;
  p.kyz = yz;
  p.kzz = zz;
  return p;
}

// The controller the contender builds on a 3-D map (no nearest-first field), or with one.
std::shared_ptr<const CbfQpController> make3(const EnvironmentSpec& e, CbfQpParameters p,
                                             bool nearestFirst = false) {
  return std::make_shared<CbfQpController>(e.target, pieces(e), nearestFirst ? field(e) : nullptr,
                                           p);
}

TEST(CbfQpIn3d, AnswerSatisfiesEveryConstraintAndEqualsTheUnprunedQp) {
  const EnvironmentSpec e = ballMap(true);
  const auto f = pieces(e);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4, 4);
  int checked = 0, active = 0, pruned = 0;
  CbfQpParameters anisotropic = full3(1.5, 0.3, -0.2, 2.0, 0.4, 0.8);
  anisotropic.alpha = 2.0;
  for (const CbfQpParameters& p :
       {isotropic(1.5, 0.5), isotropic(1.5, 1.0), isotropic(1.5, 4.0), anisotropic}) {
    for (const bool nearestFirst : {false, true}) {
      const auto c = make3(e, p, nearestFirst);
      for (int n = 0; n < 200; ++n) {
        const Vec y = v3(u(rng), u(rng), u(rng));
        if (field(e)->clearance(y).distance <= 0) continue;
        const CbfQpStep s = c->step(y);
        ASSERT_EQ(s.outcome, CbfQpOutcome::kFiltered);
        for (const ObstaclePiece& piece : f) {
          const Clearance h = piece.field->clearance(y);
          EXPECT_GE(h.gradient.dot(s.u), -p.alpha * h.distance - 1e-9) << y.transpose();
        }
        const CbfQpStep all = c->stepUnpruned(y);
        EXPECT_LT((all.u - s.u).norm(), 1e-9) << y.transpose();
        EXPECT_LE(s.queried, all.queried + (nearestFirst ? 1 : 0));
        pruned += s.queried < all.queried;
        active += s.activeCount > 0;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1400);
  EXPECT_GT(active, 40);   // the constraints did bind somewhere
  EXPECT_GT(pruned, 400);  // and the cones skipped obstacles
}

TEST(CbfQpIn3d, OneActiveConstraintIsTheProjectionOntoItsHalfSpace) {
  const EnvironmentSpec e = ballMap();
  const auto c = make3(e, isotropic(1.0, 2.0));
  const Eigen::Vector3d y(-1.5, 0.4, 0.3);  // behind the ball: u_nom points into it
  const Eigen::Vector3d n = y.normalized();
  const double h = y.norm() - 1.1;
  const Eigen::Vector3d un = -(y - e.target);
  ASSERT_LT(n.dot(un), -2.0 * h);  // violated by u_nom
  const Eigen::Vector3d expected = un + (-2.0 * h - n.dot(un)) * n;
  const CbfQpStep s = c->step(toVec(y));
  EXPECT_EQ(s.activeCount, 1);
  EXPECT_LT((s.u - expected).norm(), 1e-12);
}

// Far from the obstacles the answer is the anisotropic nominal -K (y - x_goal).
TEST(CbfQpIn3d, FarFromObstaclesItIsTheAnisotropicNominal) {
  const EnvironmentSpec e = ballMap();
  const CbfQpParameters p = full3(1, 0.2, 0.1, 2, -0.3, 0.5);
  const auto c = make3(e, p);
  Eigen::Matrix3d k;
  k << 1, 0.2, 0.1, 0.2, 2, -0.3, 0.1, -0.3, 0.5;
  EXPECT_EQ(c->gain(), k);
  const Eigen::Vector3d y(3.3, 0.4, 0.2);  // |u_nom| < 1 m/s, the ball 2.2 m away
  const CbfQpStep s = c->step(toVec(y));
  EXPECT_EQ(s.activeCount, 0);
  EXPECT_LT((s.u - (-k * (y - e.target))).norm(), 1e-12);
}

TEST(CbfQpIn3d, ReachesTheTargetFromGenericStartsSafelyWithinTheSpeedBound) {
  for (const bool forest : {false, true}) {
    const EnvironmentSpec e = ballMap(forest);
    for (const CbfQpParameters& p : {CbfQpParameters{}, full3(1, 0, 0.2, 2, 0, 1)}) {
      const auto c = make3(e, p);
      for (const Vec& x0 : genericStarts()) {
        if (field(e)->clearance(x0).distance <= 0.05) continue;
        const SimulationResult r = test3d::run(e, c, x0, 0.8, 120.0);
        EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " forest " << forest;
        EXPECT_GT(r.minTerminalValue[1], 0.0);  // least clearance along the arc
        EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
      }
    }
  }
}

TEST(CbfQpIn3d, InsideAnObstacleItDrivesOut) {
  const EnvironmentSpec e = ballMap();
  const auto c = make3(e, {});
  const CbfQpStep s = c->step(v3(0, 0.9, 0));  // 0.2 m deep in the grown ball
  EXPECT_EQ(s.outcome, CbfQpOutcome::kFiltered);
  EXPECT_GE(s.u[1], 0.2 - 1e-12);  // outward speed >= alpha * depth
}

TEST(CbfQpIn3d, ValidationNamesTheField) {
  CbfQpParameters p;
  p.alpha = -1;
  EXPECT_EQ(errorOf(p).rfind("alpha: ", 0), 0u);
  p = isotropic(0);
  EXPECT_EQ(errorOf(p).rfind("k: must be > 0", 0), 0u);
  p = {};
  p.escapeSpeed = -1;
  EXPECT_EQ(errorOf(p).rfind("escape_speed: ", 0), 0u);
  // The full K in R^3: all six entries, positive definite; not on a planar map.
  auto errorIn = [](const CbfQpParameters& q, int n) {
    try {
      validate(q, n);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorIn(full3(1, 0, 0, 1, 0, 1), 3), "");
  EXPECT_EQ(errorOf(full3(1, 0, 0, 1, 0, 1)), "");  // the entries imply R^3
  EXPECT_EQ(errorIn(full(1, 0, 1), 3).rfind("kxz: missing (kxx, kxy, kxz, kyy, kyz and kzz", 0),
            0u);
  EXPECT_EQ(errorIn(full3(1, 0, 0, 1, 0, 1), 2).rfind("kxz: the full gain of a planar map", 0), 0u);
  EXPECT_EQ(errorIn(full3(1, 0.9, 0.9, 1, -0.9, 1), 3)
                .rfind("kzz: K = [[kxx, kxy, kxz], [kxy, kyy, kyz], [kxz, kyz, kzz]] must be "
                       "positive definite, but det K is not > 0",
                       0),
            0u);
  EXPECT_EQ(errorIn(full3(1, 0, 0, -1, 0, 1), 3).rfind("kyy: ", 0), 0u);
  CbfQpParameters both = full3(1, 0, 0, 1, 0, 1);
  both.k = 1;
  EXPECT_EQ(errorIn(both, 3).rfind("k: give either k or the full gain kxx, kxy, kxz", 0), 0u);
  EXPECT_THROW(make3(ballMap(), full(1, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace hb
