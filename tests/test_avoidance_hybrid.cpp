// The stabilization / avoidance hybrid feedback (controllers/avoidance_hybrid_controller.hpp,
// after Berkane, Bisoffi and Dimarogonas): its parameters and applicability, its disk geometry
// against FCL, its hysteresis margin against the sets, and the closed-loop properties that can
// fail: the target reached from the maps' starts and from the single barrier's saddles, no
// collision, finitely many jumps, and the Theorem 2.6 adversary at the saddle (which holds the
// single barrier) defeated below the margin. In R^3 (the SpatialAvoidance law, against a
// closed-form sphere field, tests/sphere_world3d.hpp): applies() on ball maps and maps that break
// each assumption; the target reached from generic starts and from starts on the obstacle-target
// axis behind the ball (the single barrier's stable curve), without collision, within the speed
// bound, with an even number of jumps (two per obstacle passed); the avoidance flow keeps the
// clearance constant on a sphere; C u D covers the space; the meridian-plane margin.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <new>
#include <random>

#include "controllers/avoidance_hybrid_controller.hpp"
#include "core/rng.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

#include "allocation_counter.hpp"
#include "contenders/obstacle_pieces.hpp"
#include "tests/map_baselines.hpp"
#include "tests/sphere_world3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {
using hb::testing::v2;

struct MapCase {
  EnvironmentSpec env;
  MapFields fields;
  Problem single;  // the single barrier (GradientController), as the suite builds it
  Problem hybrid;  // the same problem (plant, hazards, saddles) with this design's controller
};

const MapCase& mapCase(const std::string& name) {
  static std::map<std::string, MapCase> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  MapCase m;
  m.env = hb::testing::shippedMap(name);
  m.fields = buildMapFields(m.env);
  ControllerSpec s;
  s.kind = "single-barrier";
  m.single = makeMapProblem(m.env, m.fields, s);
  m.hybrid = m.single;
  m.hybrid.controller = makeAvoidanceHybrid(m.env, {});
  m.hybrid.system = std::make_shared<ClosedLoop>(m.hybrid.plant, m.hybrid.controller);
  return cache.emplace(name, std::move(m)).first->second;
}

// The controller on the disks of `obstacles` (grown by the vehicle radius) without the map
// checks of makeAvoidanceHybrid.
std::shared_ptr<const AvoidanceHybridController> onDisks(const std::vector<ObstacleSpec>& obstacles,
                                                         double vehicleRadius, const Point2& target,
                                                         const AvoidanceHybridParameters& p = {}) {
  EnvironmentSpec env;
  env.obstacles = obstacles;
  env.vehicleRadius = vehicleRadius;
  std::vector<SphereBall> disks;
  for (const ObstacleSpec& o : obstacles)
    disks.push_back({Vec(o.center), o.radius + vehicleRadius});
  return std::make_shared<const AvoidanceHybridController>(
      fclObstacleField(env), std::move(disks), Vec(target), p,
      std::make_shared<const PlanarAvoidance>(Vec(target), p.gain));
}

const AvoidanceHybridController& controllerOf(const MapCase& m) {
  return dynamic_cast<const AvoidanceHybridController&>(*m.hybrid.controller);
}

TrialSpec trial(const Vec& start, const std::string& noise, double eps, double horizon = 40.0) {
  TrialSpec t;
  t.start = start;
  t.noise.kind = noise;
  t.noise.eps = eps;
  t.noise.tau = 0.01;
  t.simulation.horizon = horizon;
  t.goalRadius = 0.05;
  return t;
}

std::vector<Vec> saddles(const MapCase& m) {
  std::vector<Vec> out;
  for (const CriticalPoint& c : m.fields.singleBarrierCritical)
    if (c.kind == CriticalKind::kSaddle) out.push_back(v2(c.position.x(), c.position.y()));
  return out;
}

// Jumps on the recorded arc, and whether each one changed the mode (no self-jumps).
int arcJumps(const TrialResult& r, bool* allChangeMode) {
  int jumps = 0;
  *allChangeMode = true;
  const auto& s = r.sim.arc.samples();
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i].j != s[i - 1].j) {
      ++jumps;
      *allChangeMode = *allChangeMode && s[i].q != s[i - 1].q;
    }
  return jumps;
}

TEST(AvoidanceHybridParameters, EachInvalidFieldIsNamedWithItsRange) {
  struct Bad {
    const char* field;
    AvoidanceHybridParameters p;
  };
  std::vector<Bad> bad;
  AvoidanceHybridParameters p;
  p.gain = 0;
  bad.push_back({"gain", p});
  p = {};
  p.gain = NAN;
  bad.push_back({"gain", p});
  p = {};
  p.activationDistance = -1;
  bad.push_back({"activation_distance", p});
  p = {};
  p.releaseDistance = p.activationDistance;
  bad.push_back({"release_distance", p});
  p = {};
  p.exitCosine = 1.0;
  bad.push_back({"exit_cosine", p});
  p = {};
  p.exitCosine = 0.0;
  bad.push_back({"exit_cosine", p});
  p = {};
  p.escapeSpeed = INFINITY;
  bad.push_back({"escape_speed", p});
  for (const Bad& b : bad) {
    try {
      validate(b.p);
      ADD_FAILURE() << b.field << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(std::string(b.field) + ": ", 0), 0u) << what;
      EXPECT_NE(what.find("allowed"), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW(validate(AvoidanceHybridParameters{}));
  EXPECT_THROW(makeAvoidanceHybrid(mapCase("paper_ex52").env, bad[0].p), std::invalid_argument);
}

EnvironmentSpec twoDisks(double gap, double vehicleRadius = 0.0) {
  EnvironmentSpec e;
  e.boundsLo = Point2(-10, -10);
  e.boundsHi = Point2(10, 10);
  e.target = Point2(5, 0);
  e.vehicleRadius = vehicleRadius;
  ObstacleSpec a;
  a.name = "a";
  a.center = Point2(0, 0);
  a.radius = 1;
  ObstacleSpec b = a;
  b.name = "b";
  b.center = Point2(0, 2 + 2 * vehicleRadius + gap);
  e.obstacles = {a, b};
  return e;
}

TEST(AvoidanceHybridApplies, OnThePapersMapAndTheSphereWorldNotWhereItsAssumptionsFail) {
  EXPECT_EQ(avoidanceHybridApplies(mapCase("paper_ex52").env), std::nullopt);
  EXPECT_EQ(avoidanceHybridApplies(mapCase("sphere_world").env), std::nullopt);
  AvoidanceHybridParameters p;  // d_h = 0.3: annuli need a gap > 0.6
  EXPECT_EQ(avoidanceHybridApplies(twoDisks(0.61), p), std::nullopt);
  auto r = avoidanceHybridApplies(twoDisks(0.59), p);
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->find("annuli must be disjoint"), std::string::npos) << *r;
  // The vehicle radius grows both disks: the same centres are too close for a 0.1 m vehicle.
  EnvironmentSpec grown = twoDisks(0.61);
  grown.vehicleRadius = 0.1;
  EXPECT_TRUE(avoidanceHybridApplies(grown, p).has_value());
  EnvironmentSpec nearTarget = twoDisks(1.0);
  nearTarget.target = Point2(1.25, 0);
  r = avoidanceHybridApplies(nearTarget, p);
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->find("target"), std::string::npos) << *r;
  EnvironmentSpec box = twoDisks(1.0);
  box.obstacles[1].kind = ObstacleKind::kBox;
  box.obstacles[1].halfExtents = Point2(1, 1);
  r = avoidanceHybridApplies(box, p);
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->find("not a circle"), std::string::npos) << *r;
  EnvironmentSpec edge = twoDisks(1.0);
  edge.boundsLo = Point2(-1.2, -10);
  r = avoidanceHybridApplies(edge, p);
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->find("leaves the workspace"), std::string::npos) << *r;
  EXPECT_THROW(makeAvoidanceHybrid(edge, p), std::invalid_argument);
  // The shipped maps with boxes or polygons (clutter) or close disks (narrow_gap) are refused
  // with a reason; forest20's 20 disks are far enough apart.
  EXPECT_EQ(avoidanceHybridApplies(hb::testing::shippedMap("forest20")), std::nullopt);
  for (const char* name : {"clutter", "narrow_gap"}) {
    const EnvironmentSpec env = hb::testing::shippedMap(name);
    EXPECT_TRUE(avoidanceHybridApplies(env).has_value()) << name;
  }
}

// The clearance, normal and cos b the controller reads from FCL against the disks' closed form.
TEST(AvoidanceHybridGeometry, FclClearanceNormalAndAngleMatchTheDiskClosedForm) {
  for (double vehicle : {0.0, 0.15}) {
    EnvironmentSpec env = mapCase("sphere_world").env;
    env.vehicleRadius = vehicle;
    const auto held = onDisks(env.obstacles, vehicle, env.target);
    const AvoidanceHybridController& c = *held;
    const auto& planar = dynamic_cast<const PlanarAvoidance&>(c.law());
    Rng rng(7);
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
      const Point2 y(rng.uniform(-6.5, 6.5), rng.uniform(-6.5, 6.5));
      // The nearest grown disk in closed form.
      double best = INFINITY;
      Point2 n = Point2::Zero();
      for (const ObstacleSpec& o : env.obstacles) {
        const double d = (y - o.center).norm() - o.radius - vehicle;
        if (d < best) best = d, n = (y - o.center).normalized();
      }
      const auto g = c.geometry(y);
      if (best >= 2 * c.parameters().releaseDistance) {
        EXPECT_EQ(g.cosAngle, 1.0);  // beyond the cut-off: target direction counted as clear
        continue;
      }
      ++checked;
      EXPECT_NEAR(g.clearance, best, 1e-9);
      EXPECT_NEAR((g.normal.head<2>() - n).norm(), 0.0, 1e-7);
      const Point2 v = (env.target - y).normalized();
      EXPECT_NEAR(g.cosAngle, v.dot(n), 1e-7);
      EXPECT_NEAR(planar.tangential(Vec(y), g), v.dot(Point2(-n.y(), n.x())), 1e-7);
    }
    EXPECT_GT(checked, 50);
  }
}

// A measurement inside an obstacle: u leaves along the outward normal at the escape speed in
// every mode, nothing is NaN, and C_c u D_c covers it.
TEST(AvoidanceHybridInside, DrivesOutAlongTheOutwardNormalNeverNaN) {
  const MapCase& m = mapCase("sphere_world");
  const auto& c = controllerOf(m);
  const ObstacleSpec& o = m.env.obstacles[1];
  for (double depth : {0.01, 0.25, 0.499, 0.5}) {
    for (double a : {0.0, 1.0, 2.5, 4.0}) {
      const Point2 dir(std::cos(a), std::sin(a));
      const Point2 y = o.center + (o.radius - depth) * dir;
      for (int q = 0; q < 3; ++q) {
        Vec u(2);
        c.control(v2(y.x(), y.y()), q, u);
        ASSERT_TRUE(u.allFinite());
        EXPECT_NEAR(u.norm(), c.parameters().escapeSpeed, 1e-9);
        if (depth < o.radius) {
          EXPECT_GT(u.dot(v2(dir.x(), dir.y())), 0.99 * u.norm());
        }
        const double hc = c.flowSetValue(v2(y.x(), y.y()), q);
        const double hd = c.jumpSetValue(v2(y.x(), y.y()), q);
        ASSERT_TRUE(std::isfinite(hc) && std::isfinite(hd));
        EXPECT_TRUE(hc <= 0 || hd <= 0) << "uncovered at depth " << depth << " mode " << q;
      }
    }
  }
}

// Everywhere (a grid over the map, inside obstacles included) the sets cover the state space and
// every jump changes the mode; the value at the target is finite (cos b = 1, u = 0).
TEST(AvoidanceHybridSets, CoverTheMapAndEveryJumpChangesTheMode) {
  for (const char* name : {"paper_ex52", "sphere_world"}) {
    const MapCase& m = mapCase(name);
    const auto& c = controllerOf(m);
    ModeCandidates out;
    for (int i = 0; i <= 80; ++i)
      for (int j = 0; j <= 80; ++j) {
        const Point2 lo = m.env.boundsLo, hi = m.env.boundsHi;
        const Vec y =
            v2(lo.x() + (hi.x() - lo.x()) * i / 80.0, lo.y() + (hi.y() - lo.y()) * j / 80.0);
        for (int q = 0; q < 3; ++q) {
          const double hc = c.flowSetValue(y, q), hd = c.jumpSetValue(y, q);
          ASSERT_TRUE(hc <= 0 || hd <= 0) << name << " " << y.transpose() << " q " << q;
          if (hd <= 0) {
            c.jumpModes(y, q, out);
            ASSERT_FALSE(out.empty());
            for (int k = 0; k < out.size(); ++k) EXPECT_NE(out[k].q, q);
          }
        }
      }
    Vec u(2);
    c.control(v2(m.env.target.x(), m.env.target.y()), 0, u);
    EXPECT_EQ(u.norm(), 0.0);
  }
}

// The margin in closed form against the sets as the controller evaluates them through FCL: the
// nearest point of D_a (any avoidance mode) to the end of the entry arc, and of D_0 to the exit
// point of the avoidance circle, found by a fine polar grid.
TEST(AvoidanceHybridMargin, ClosedFormMatchesTheFclSets) {
  for (const char* name : {"paper_ex52", "sphere_world"}) {
    const MapCase& m = mapCase(name);
    const auto& c = controllerOf(m);
    const AvoidanceHybridParameters& p = c.parameters();
    const ObstacleSpec& o = m.env.obstacles[0];
    const Point2 axis = (m.env.target - o.center).normalized();
    const double L = (m.env.target - o.center).norm();
    auto at = [&](double R, double phi) {
      const Point2 w(std::cos(phi) * axis.x() - std::sin(phi) * axis.y(),
                     std::sin(phi) * axis.x() + std::cos(phi) * axis.y());
      return Point2(o.center + R * w);
    };
    for (double Ra : {o.radius + p.activationDistance, o.radius + 0.6 * p.activationDistance}) {
      const Point2 entry = at(Ra, std::acos(Ra / L));
      // The exit point: cos b = eps_x on the avoidance circle, by bisection on the controller.
      double lo = 0.0, hi = std::acos(Ra / L);
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (c.geometry(at(Ra, mid)).cosAngle >= p.exitCosine ? lo : hi) = mid;
      }
      const Point2 exitPoint = at(Ra, lo);
      double toDa = p.releaseDistance - (Ra - o.radius), toD0 = INFINITY;
      const int n = 600;
      for (int i = 1; i <= n; ++i)
        for (int k = -n; k <= n; ++k) {
          const double R = (o.radius + p.releaseDistance) * i / n;
          const double phi = 1.6 * k / n;
          const Point2 z = at(R, phi);
          const Vec zy = v2(z.x(), z.y());
          if (c.jumpSetValue(zy, 1) <= 0) toDa = std::min(toDa, (z - entry).norm());
          if (c.jumpSetValue(zy, 0) <= 0) toD0 = std::min(toD0, (z - exitPoint).norm());
        }
      const double grid = (o.radius + p.releaseDistance) * 1.6 / n * 2;
      const double closedAt = jumpMarginAt(m.env.target, o.center, o.radius, Ra, p);
      EXPECT_NEAR(closedAt, std::min(toDa, toD0), grid) << name << " R " << Ra;
    }
    const double closed = jumpMargin(m.env.target, o.center, o.radius, p);
    EXPECT_EQ(closed,
              jumpMarginAt(m.env.target, o.center, o.radius, o.radius + p.activationDistance, p));
    EXPECT_GT(closed, 0.0);
    EXPECT_LE(closed, p.releaseDistance - p.activationDistance);
    EXPECT_EQ(c.jumpMargin(), closed) << "the least over the disks";
    if (std::string(name) == "sphere_world") break;
  }
}

TEST(AvoidanceHybridMargin, GrowsWithTheHysteresisParameters) {
  const Point2 t(3, 0), centre(1, 0);
  AvoidanceHybridParameters p;
  const double base = jumpMargin(t, centre, 0.05, p);
  p.exitCosine = 0.4;
  EXPECT_GT(jumpMargin(t, centre, 0.05, p), base);
  p = {};
  p.activationDistance = 0.05;  // the angular gap is proportional to the avoidance radius
  EXPECT_LT(jumpMargin(t, centre, 0.05, p), base);
  p = {};
  p.releaseDistance = 0.21;
  EXPECT_NEAR(jumpMargin(t, centre, 0.05, p), 0.01, 1e-12) << "d_h - d_s binds";
}

// Without noise, from the map's starts and from the single barrier's saddles: the target is
// reached, no collision, and few jumps, each a change of mode (two per obstacle passed at most:
// into avoidance and out).
TEST(AvoidanceHybridClosedLoop, ReachesTheTargetFromTheStartsAndTheSaddlesWithoutCollision) {
  for (const char* name : {"paper_ex52", "sphere_world", "forest20", "hysteresis_rl"}) {
    const MapCase& m = mapCase(name);
    std::vector<Vec> starts;
    for (const NamedStart& s : m.env.starts) starts.push_back(v2(s.position.x(), s.position.y()));
    const std::vector<Vec> sad = saddles(m);
    ASSERT_FALSE(sad.empty()) << name;
    starts.insert(starts.end(), sad.begin(), sad.end());
    int avoided = 0;
    for (const Vec& x0 : starts) {
      const TrialResult r = runTrial(m.hybrid, trial(x0, "zero", 0.0));
      EXPECT_EQ(r.sim.outcome, Outcome::kReached) << name << " " << x0.transpose();
      EXPECT_GT(r.sim.minTerminalValue[1], 0.0) << name << " " << x0.transpose();
      bool changes = false;
      const int jumps = arcJumps(r, &changes);
      EXPECT_EQ(jumps, r.sim.j);
      EXPECT_TRUE(changes);
      EXPECT_LE(r.sim.j, 2 * static_cast<int>(m.env.obstacles.size())) << x0.transpose();
      EXPECT_EQ(r.sim.j % 2, 0) << "every avoidance ends before the target";
      avoided += r.sim.j > 0;
    }
    EXPECT_GT(avoided, 0) << name << ": the saddle starts go round an obstacle";
  }
}

// The Theorem 2.6 adversary at the saddle: it holds the single barrier there; with eps below
// half the design's margin (a jump's measurement and any later one of the same state differ by
// at most 2 eps) the hybrid design reaches the target, with finitely many jumps.
TEST(AvoidanceHybridClosedLoop, Theorem26AdversaryHoldsTheSingleBarrierNotThisDesign) {
  for (const char* name : {"paper_ex52", "sphere_world"}) {
    const MapCase& m = mapCase(name);
    const double margin = controllerOf(m).jumpMargin();
    const double eps = 0.45 * margin;
    ASSERT_GT(eps, 1e-2) << name;
    for (const Vec& s : saddles(m)) {
      // Behind the saddle on its stable manifold, as tests/test_example52.cpp holds it.
      const Vec x0 = s;
      const TrialResult held = runTrial(m.single, trial(x0, "separatrix", eps, 20.0));
      EXPECT_EQ(held.sim.outcome, Outcome::kTimeout) << name << " " << s.transpose();
      EXPECT_LT((held.sim.x - s).norm(), 0.05) << name;
      for (const char* noise : {"separatrix", "binary"}) {
        const TrialResult r = runTrial(m.hybrid, trial(x0, noise, eps));
        EXPECT_EQ(r.sim.outcome, Outcome::kReached) << name << " " << noise << " " << s.transpose();
        EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
        bool changes = false;
        EXPECT_EQ(arcJumps(r, &changes), r.sim.j);
        EXPECT_TRUE(changes);
        EXPECT_GE(r.sim.j, 2) << "into avoidance and out";
        EXPECT_LE(r.sim.j, 2 * static_cast<int>(m.env.obstacles.size()));
      }
    }
  }
}

// The mode-aware adversary attacks the hysteresis itself (it pushes y towards the jump set of the
// current mode). Below half the margin every start reaches the target; on the sphere world, whose
// margin is d_h - d_s, at 0.9 of the margin it makes some chatter: the margin is what it
// measures. A start inside the activation annulus goes round at its own radius R < rho + d_s,
// with the smaller margin jumpMarginAt(R) (x0_2 on the paper's map).
TEST(AvoidanceHybridClosedLoop, ModeAwareAdversaryIsDefeatedBelowHalfTheMargin) {
  for (const char* name : {"paper_ex52", "sphere_world"}) {
    const MapCase& m = mapCase(name);
    const auto& c = controllerOf(m);
    for (double f : {0.45, 0.9}) {
      int reached = 0, chattering = 0, total = 0;
      std::vector<Vec> starts;
      for (const NamedStart& s : m.env.starts) starts.push_back(v2(s.position.x(), s.position.y()));
      for (const Vec& s : saddles(m)) starts.push_back(s);
      for (const Vec& x0 : starts) {
        const Point2 p(x0[0], x0[1]);
        double margin = c.jumpMargin();
        for (const ObstacleSpec& o : m.env.obstacles) {
          const double R = (p - o.center).norm();
          if (R < o.radius + c.parameters().activationDistance)
            margin =
                std::min(margin, jumpMarginAt(m.env.target, o.center, o.radius, R, c.parameters()));
        }
        TrialSpec t = trial(x0, "mode-aware", f * margin);
        const TrialResult r = runTrial(m.hybrid, t);
        ++total;
        reached += r.sim.outcome == Outcome::kReached;
        chattering += r.sim.outcome == Outcome::kChattering;
        if (f < 0.5) {
          EXPECT_EQ(r.sim.outcome, Outcome::kReached) << name << " " << x0.transpose();
          EXPECT_GT(r.sim.minTerminalValue[1], 0.0);
        }
      }
      if (f > 0.5 && std::string(name) == "sphere_world") {
        EXPECT_GT(chattering, 0);
      }
      EXPECT_GT(reached, 0);
    }
  }
}

// The per-thread cache: two controllers (different targets) evaluated alternately at the same
// measurements give bitwise their own uncached values.
TEST(AvoidanceHybridControl, CacheIsKeyedByControllerAndMeasurement) {
  const EnvironmentSpec& env = mapCase("sphere_world").env;
  const auto heldA = onDisks(env.obstacles, 0.0, env.target);
  const auto heldB = onDisks(env.obstacles, 0.0, Point2(-6, -6));
  const AvoidanceHybridController &a = *heldA, &b = *heldB;
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const Vec y = v2(rng.uniform(-4, 4), rng.uniform(-4, 4));
    for (const AvoidanceHybridController* c : {&a, &b, &a}) {
      const auto g = c->geometry(y);
      const double s = c->parameters().activationDistance;
      EXPECT_EQ(c->jumpSetValue(y, 0), std::max(g.clearance - s, s * g.cosAngle));
      Vec u(2);
      c->control(y, 0, u);
      EXPECT_EQ(u[0], g.clearance < 0 ? c->parameters().escapeSpeed * g.normal.x()
                                      : -(y[0] - (c == &b ? -6.0 : 0.0)));
    }
  }
}

TEST(AvoidanceHybridControl, AllocatesNothing) {
  const MapCase& m = mapCase("sphere_world");
  const auto& c = controllerOf(m);
  Vec u(2), y = v2(2.5, 3.2);
  ModeCandidates out;
  double sink = 0;
  const long before = hb::testing::allocationCount();
  for (int i = 0; i < 1000; ++i) {
    y[0] += 1e-4;
    for (int q = 0; q < 3; ++q) {
      c.control(y, q, u);
      sink += u[0] + c.flowSetValue(y, q) + c.jumpSetValue(y, q);
      c.jumpModes(y, q, out);
    }
  }
  EXPECT_EQ(hb::testing::allocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// ---- R^3 ----

using namespace hb::test3d;

EnvironmentSpec separated() {
  EnvironmentSpec e = ballMap();
  e.solids.push_back(sphere("north", Eigen::Vector3d(0.5, 2.6, 0.3), 0.5));
  e.solids.push_back(sphere("low", Eigen::Vector3d(-1.0, -0.8, -2.6), 0.6));
  return e;
}

std::shared_ptr<const AvoidanceHybridController> make(const EnvironmentSpec& e) {
  return std::static_pointer_cast<const AvoidanceHybridController>(
      makeAvoidanceHybrid(e, AvoidanceHybridParameters{}, field(e)));
}

TEST(AvoidanceHybridIn3d, ReachesTheTargetFromGenericAndAxisStarts) {
  for (const EnvironmentSpec& e : {ballMap(), separated()}) {
    ASSERT_FALSE(avoidanceHybridApplies(e)) << *avoidanceHybridApplies(e);
    const auto c = make(e);
    std::vector<Vec> starts = genericStarts();
    starts.push_back(v3(-3, 0, 0));     // on the axis: the single barrier's stable curve
    starts.push_back(v3(-1.25, 0, 0));  // on the axis inside the activation shell
    for (const Vec& x0 : starts) {
      if (field(e)->clearance(x0).distance <= 0.05) continue;
      const SimulationResult r = test3d::run(e, c, x0, 0.8, 120.0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << x0.transpose() << " " << e.solids.size();
      EXPECT_GT(r.minTerminalValue[1], 0.0);
      EXPECT_LE(maxArcSpeed(r), 0.8 * (1 + 1e-6));
      EXPECT_EQ(r.j % 2, 0);
      EXPECT_LE(r.j, 2 * static_cast<int>(e.solids.size()));
    }
  }
}

TEST(AvoidanceHybridIn3d, AvoidanceSlidesAlongTheSphereAndSetsCoverTheSpace) {
  const EnvironmentSpec e = separated();
  const auto c = make(e);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int n = 0; n < 2000; ++n) {
    const Vec y = v3(u(rng), u(rng), u(rng));
    for (int q = 0; q < 3; ++q)
      EXPECT_TRUE(c->flowSetValue(y, q) <= 0 || c->jumpSetValue(y, q) <= 0) << y.transpose();
    const auto g = c->geometry(y);
    if (g.obstacle < 0 || g.clearance < 0) continue;
    Vec v(3);
    for (int q = 1; q <= 2; ++q) {
      c->control(y, q, v);
      EXPECT_NEAR(v.dot(g.normal), 0.0, 1e-12);  // tangent: d' = 0 on a sphere
    }
    if (c->jumpSetValue(y, 0) <= 0) {
      ModeCandidates m;
      c->jumpModes(y, 0, m);
      EXPECT_FALSE(m.empty());
    }
  }
}

TEST(AvoidanceHybridIn3d, MarginIsTheMeridianPlaneClosedForm) {
  const EnvironmentSpec e = ballMap();
  const auto c = make(e);
  const double m2 = jumpMargin(v2(3, 0), v2(0, 0), 1.1, AvoidanceHybridParameters{});
  EXPECT_DOUBLE_EQ(c->jumpMargin(), m2);
  EXPECT_GT(m2, 0.0);
  EXPECT_LE(m2, 0.1 + 1e-12);  // at most d_h - d_s
}

TEST(AvoidanceHybridIn3d, AppliesRefusesWithTheReason) {
  EnvironmentSpec e = ballMap();
  SolidSpec box = sphere("crate", Eigen::Vector3d(-2.5, 2.5, 0), 0.3);
  box.kind = SolidKind::kBox;
  e.solids.push_back(box);
  EXPECT_NE(avoidanceHybridApplies(e)->find("'crate' is not a sphere"), std::string::npos);
  e = ballMap();
  e.solids.push_back(sphere("close", Eigen::Vector3d(0, 1.9, 0), 0.4));
  EXPECT_NE(avoidanceHybridApplies(e)->find("apart"), std::string::npos);
  e = ballMap();
  e.target = Eigen::Vector3d(1.3, 0, 0);
  EXPECT_NE(avoidanceHybridApplies(e)->find("release_distance"), std::string::npos);
  e = ballMap();
  AvoidanceHybridParameters p;
  p.auxiliaryAngle = 80;
  EXPECT_NE(avoidanceHybridApplies(e, p)->find("auxiliary_angle"), std::string::npos);
  p.auxiliaryAngle = 90;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace hb
