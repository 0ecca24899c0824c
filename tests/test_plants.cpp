// The plants and their realisers (core/unicycle.hpp, core/double_integrator.hpp, plants/): the
// dynamics against closed forms (a unicycle's circle, a double integrator's parabola), the
// input clipping, the look-ahead point's velocity map and its inverse, the heading realiser's
// turn, the velocity-tracking realiser's side point, RealisedController's forwarding of C_c, D_c,
// Q_c to the decision point, and PlantNoise (its position part aimed at z, its heading channel
// bounded and seeded).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core/closed_loop.hpp"
#include "core/double_integrator.hpp"
#include "core/noise_model.hpp"
#include "core/simulator.hpp"
#include "core/unicycle.hpp"
#include "plants/heading_realiser.hpp"
#include "plants/look_ahead_realiser.hpp"
#include "plants/plant_noise.hpp"
#include "plants/plant_registry.hpp"
#include "plants/realised_controller.hpp"
#include "plants/velocity_tracking_realiser.hpp"

namespace hb {
namespace {

Vec vec(std::initializer_list<double> xs) {
  Vec v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

// u = const: the plant's open-loop response to one input.
class ConstantController final : public Controller {
 public:
  explicit ConstantController(Vec u) : u_(std::move(u)) {}
  std::string name() const override { return "constant"; }
  void control(const Vec&, int, Vec& u) const override { u = u_; }

 private:
  Vec u_;
};

// A two-mode workspace controller whose every piece depends on y and q, to see that a wrapper
// forwards the decision point and the mode (values are arbitrary smooth functions).
class ProbeController final : public Controller {
 public:
  std::string name() const override { return "probe"; }
  int numModes() const override { return 2; }
  void control(const Vec& y, int q, Vec& u) const override {
    u = vec({std::sin(y[0]) + q, std::cos(3 * y[1]) - q});
  }
  double flowSetValue(const Vec& y, int q) const override { return y[0] * y[1] - q; }
  double jumpSetValue(const Vec& y, int q) const override { return y[0] - 2 * y[1] + q; }
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override {
    out.clear();
    out.add(Vec(), 1 - q, y[0] + y[1]);
    if (y[0] > 0) out.add(Vec(), q, y.squaredNorm());
  }
  int numDiscontinuities() const override { return 1; }
  double discontinuityValue(const Vec& y, int q, int) const override { return y[1] + 0.1 * q; }
  int initialMode(const Vec& y0) const override { return y0[0] > 0 ? 1 : 0; }
  double domainClearance(const Vec& y, int) const override { return 1 + y.squaredNorm(); }
};

SimulationResult simulateConstant(std::shared_ptr<const Plant> plant, const Vec& u, const Vec& x0,
                                  double horizon) {
  SimulationOptions opt;
  opt.horizon = horizon;
  opt.integrator.kind = IntegratorKind::kRK4;
  opt.integrator.step = 0.01;
  const ClosedLoop loop(std::move(plant), std::make_shared<ConstantController>(u));
  ZeroNoise noise;
  return Simulator(opt).run(loop, noise, x0, 0, {}, 1);
}

// z' = d/dt [x + l cos theta, y + l sin theta] for xdot = f(x, u).
Vec lookAheadVelocity(const Plant& plant, double l, const Vec& x, const Vec& u) {
  Vec xd;
  plant.dynamics(x, u, xd);
  return vec({xd[0] - l * std::sin(x[2]) * xd[2], xd[1] + l * std::cos(x[2]) * xd[2]});
}

TEST(Plants, UnicycleAtConstantInputsDrivesTheExactCircle) {
  const double v = 1.3, w = 0.7, r = v / w;
  const Vec x0 = vec({0.5, -0.2, 0.4});
  const SimulationResult res =
      simulateConstant(std::make_shared<Unicycle>(2.0, 4.0, false), vec({v, w}), x0, 8.0);
  ASSERT_GT(res.arc.samples().size(), 100u);
  int checked = 0;
  for (const ArcSample& s : res.arc.samples()) {
    const double th = x0[2] + w * s.t;
    // The circle through x0 tangent to the heading, centre r to the left.
    EXPECT_NEAR(s.x[0], x0[0] + r * (std::sin(th) - std::sin(x0[2])), 1e-6) << "t " << s.t;
    EXPECT_NEAR(s.x[1], x0[1] - r * (std::cos(th) - std::cos(x0[2])), 1e-6) << "t " << s.t;
    EXPECT_NEAR(s.x[2], th, 1e-9) << "t " << s.t;
    ++checked;
  }
  EXPECT_NEAR(res.t, 8.0, 1e-9);
  EXPECT_GT(checked, 700);
}

TEST(Plants, DoubleIntegratorUnderConstantAccelerationFollowsTheParabola) {
  const Vec a = vec({0.3, -0.2});
  const Vec x0 = vec({1.0, 2.0, -0.5, 0.25});
  const SimulationResult res =
      simulateConstant(std::make_shared<DoubleIntegrator>(1.0, 100.0), a, x0, 5.0);
  ASSERT_GT(res.arc.samples().size(), 100u);
  for (const ArcSample& s : res.arc.samples()) {
    const double t = s.t;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(s.x[i], x0[i] + x0[2 + i] * t + a[i] * t * t / 2, 1e-9) << "t " << t;
      EXPECT_NEAR(s.x[2 + i], x0[2 + i] + a[i] * t, 1e-9) << "t " << t;
    }
  }
}

// xdot = f(x, u) into a fresh vector.
Vec rhs(const Plant& plant, const Vec& x, const Vec& u) {
  Vec xd;
  plant.dynamics(x, u, xd);
  return xd;
}

TEST(Plants, UnicycleClipsSpeedAndTurnRate) {
  const Unicycle fwd(2.0, 4.0, false), rev(2.0, 4.0, true);
  const Vec x = vec({0, 0, 0});  // facing +x: xdot = (v, 0, omega)
  Vec xd;
  xd = rhs(fwd, x, vec({5.0, 10.0}));
  EXPECT_DOUBLE_EQ(xd[0], 2.0);
  EXPECT_DOUBLE_EQ(xd[2], 4.0);
  xd = rhs(fwd, x, vec({-1.0, -10.0}));  // forward only: no reversing
  EXPECT_DOUBLE_EQ(xd[0], 0.0);
  EXPECT_DOUBLE_EQ(xd[2], -4.0);
  xd = rhs(rev, x, vec({-5.0, 1.0}));
  EXPECT_DOUBLE_EQ(xd[0], -2.0);
  EXPECT_DOUBLE_EQ(xd[2], 1.0);
  xd = rhs(rev, x, vec({1.5, -3.0}));  // inside the bounds: untouched
  EXPECT_DOUBLE_EQ(xd[0], 1.5);
  EXPECT_DOUBLE_EQ(xd[2], -3.0);
  EXPECT_THROW(Unicycle(-1.0, 1.0, true), std::invalid_argument);
  EXPECT_THROW(Unicycle(1.0, NAN, true), std::invalid_argument);
}

TEST(Plants, DoubleIntegratorSaturatesAccelerationRadially) {
  const DoubleIntegrator di(1.0, 2.0);
  Vec xd;
  xd = rhs(di, vec({0, 0, 0.5, 0}), vec({3.0, 4.0}));
  EXPECT_NEAR(xd[2], 0.6, 1e-15);  // |a| = 5 -> 1, direction kept
  EXPECT_NEAR(xd[3], 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(xd[0], 0.5);
  xd = rhs(di, vec({0, 0, 0, 0}), vec({0.3, -0.4}));  // inside the bound: untouched
  EXPECT_DOUBLE_EQ(xd[2], 0.3);
  EXPECT_DOUBLE_EQ(xd[3], -0.4);
  // At the speed bound the outward part goes, turning stays: v = (2, 0), a = (1, 1)/sqrt 2.
  xd = rhs(di, vec({0, 0, 2.0, 0}), vec({1.0, 1.0}));
  EXPECT_NEAR(xd[2], 0.0, 1e-15);
  EXPECT_NEAR(xd[3], 1 / std::sqrt(2.0), 1e-15);
}

TEST(Plants, DoubleIntegratorLongPushNeverExceedsTheSpeedBound) {
  const double aMax = 1.0, vMax = 2.0, h = 0.01;
  // Pushing along a direction off the initial velocity, far longer than vMax / aMax.
  const SimulationResult res = simulateConstant(std::make_shared<DoubleIntegrator>(aMax, vMax),
                                                vec({3.0, 1.0}), vec({0, 0, 0, -0.5}), 20.0);
  double top = 0.0;
  for (const ArcSample& s : res.arc.samples()) {
    const double speed = std::hypot(s.x[2], s.x[3]);
    top = std::max(top, speed);
    // The bound holds up to the integrator's error in one step (core/double_integrator.hpp).
    EXPECT_LE(speed, vMax + aMax * h) << "t " << s.t;
  }
  EXPECT_GT(top, 0.99 * vMax);  // the push did reach the bound
}

// w in the look-ahead realiser's bounds at heading theta: v in [vMin, vMax], l |omega| <= l wMax.
Vec wWithinBounds(std::mt19937_64& rng, double theta, double l, double vMin, double vMax,
                  double wMax) {
  std::uniform_real_distribution<double> uv(vMin, vMax), uw(-wMax, wMax);
  const double v = uv(rng), lw = l * uw(rng);
  return vec(
      {std::cos(theta) * v - std::sin(theta) * lw, std::sin(theta) * v + std::cos(theta) * lw});
}

// The registry builds every plant in each workspace dimension it declares, and only there.
TEST(PlantRegistry, BuildsEachPlantInItsOwnWorkspaceDimensions) {
  for (const std::string& name : PlantRegistry::global().names()) {
    VehicleSpec v;
    v.plant = name;
    const std::vector<int> dims = plantType(v).dimensions();
    for (int d : {2, 3}) {
      if (std::find(dims.begin(), dims.end(), d) == dims.end()) {
        EXPECT_THROW(buildPlant(v, d), std::invalid_argument) << name << " " << d;
        continue;
      }
      const auto plant = buildPlant(v, d);
      EXPECT_EQ(plant->positionDim(), d) << name;
    }
  }
  VehicleSpec si;
  EXPECT_EQ(buildPlant(si, 3)->stateDim(), 3);
  EXPECT_EQ(PlantRegistry::global().namesText(3), "single_integrator");
}

TEST(LookAheadRealiser, PointVelocityEqualsTheReferenceWithinBounds) {
  const double l = 0.05, vMax = 2.0, wMax = 4.0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-3, 3), ang(-10, 10);
  for (bool reverse : {true, false}) {
    const Unicycle plant(vMax, wMax, reverse);
    const LookAheadRealiser r(l, plant.maxSpeed(), plant.minSpeed(), plant.maxTurnRate());
    for (int k = 0; k < 500; ++k) {
      const Vec x = vec({pos(rng), pos(rng), ang(rng)});
      const Vec w = wWithinBounds(rng, x[2], l, plant.minSpeed(), vMax, wMax);
      Vec u;
      r.realise(x, w, u);
      EXPECT_LE((lookAheadVelocity(plant, l, x, u) - w).norm(), 1e-12) << "reverse " << reverse;
    }
  }
}

TEST(LookAheadRealiser, ScalingAtABoundKeepsTheDirectionOfTheReference) {
  const double l = 0.05, vMax = 2.0, wMax = 4.0;
  const Unicycle plant(vMax, wMax, true);
  const LookAheadRealiser r(l, vMax, -vMax, wMax);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), mag(3, 50);
  int hitSpeed = 0, hitTurn = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec x = vec({0.3, -0.1, ang(rng)});
    const double phi = ang(rng), m = mag(rng);
    const Vec w = vec({m * std::cos(phi), m * std::sin(phi)});  // outside every bound's reach
    Vec u;
    r.realise(x, w, u);
    ASSERT_LE(std::abs(u[0]), vMax * (1 + 1e-12));
    ASSERT_LE(std::abs(u[1]), wMax * (1 + 1e-12));
    const bool atSpeed = std::abs(std::abs(u[0]) - vMax) < 1e-12;
    const bool atTurn = std::abs(std::abs(u[1]) - wMax) < 1e-12;
    EXPECT_TRUE(atSpeed || atTurn) << "a bound is active";
    hitSpeed += atSpeed, hitTurn += atTurn;
    const Vec zd = lookAheadVelocity(plant, l, x, u);
    // Parallel and in the same direction: cross product 0, dot product |zd| |w|.
    EXPECT_NEAR((zd[0] * w[1] - zd[1] * w[0]) / (zd.norm() * w.norm()), 0.0, 1e-12);
    EXPECT_GT(zd.dot(w), 0.0);
    EXPECT_LT(zd.norm(), w.norm());
  }
  EXPECT_GT(hitSpeed, 0);
  EXPECT_GT(hitTurn, 0);
}

TEST(LookAheadRealiser, ForwardOnlyStopsAndTurnsWhenTheReferenceIsBehind) {
  const LookAheadRealiser r(0.1, 2.0, 0.0, 4.0);
  Vec u;
  r.realise(vec({0, 0, 0}), vec({-1.0, 0.05}), u);  // behind, slightly left
  EXPECT_DOUBLE_EQ(u[0], 0.0);
  EXPECT_GT(u[1], 0.0);
  EXPECT_LE(u[1], 4.0);
}

TEST(LookAheadRealiser, StartStateHasTheGivenDecisionPointAndHeading) {
  const LookAheadRealiser r(0.05, 2.0, 0.0, 4.0);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-4, 4);
  for (int k = 0; k < 200; ++k) {
    const Vec z0 = vec({pos(rng), pos(rng)});
    const double h = ang(rng);
    const Vec x = r.startState(z0, h);
    ASSERT_EQ(x.size(), 3);
    EXPECT_DOUBLE_EQ(x[2], h);
    Vec z;
    r.decisionPoint(x, z);
    EXPECT_NEAR((z - z0).norm(), 0.0, 1e-14);
    EXPECT_NEAR((x.head(2) - z0).norm(), 0.05, 1e-14);  // the body is l behind z
  }
}

TEST(HeadingRealiser, TurnsTowardsTheReferenceWithinBounds) {
  const double vMax = 2.0, wMax = 4.0, k = 4.0;
  const HeadingRealiser r(k, vMax, 0.0, wMax);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> ang(-10, 10), mag(0, 10);
  for (int i = 0; i < 500; ++i) {
    const double th = ang(rng), phi = ang(rng), m = mag(rng);
    const Vec x = vec({0.1, 0.2, th});
    const Vec w = vec({m * std::cos(phi), m * std::sin(phi)});
    Vec u;
    r.realise(x, w, u);
    EXPECT_GE(u[0], 0.0);
    EXPECT_LE(u[0], vMax);
    EXPECT_LE(std::abs(u[1]), wMax);
    const double err = std::remainder(phi - th, 2 * M_PI);
    if (std::abs(err) > 1e-9) {
      EXPECT_GT(u[1] * err, 0.0) << "turns towards w";
    }
    EXPECT_NEAR(u[0], std::clamp(m * std::cos(phi - th), 0.0, vMax), 1e-12);
  }
  Vec z;
  r.decisionPoint(vec({0.1, 0.2, 1.0}), z);
  EXPECT_EQ(z, vec({0.1, 0.2}));
}

TEST(HeadingRealiser, ClosedLoopAlignsWithAConstantReference) {
  const double phi = 2.5;  // reference heading, rad; the vehicle starts facing -phi
  auto realiser = std::make_shared<HeadingRealiser>(4.0, 2.0, 0.0, 4.0);
  auto ctrl = std::make_shared<RealisedController>(
      std::make_shared<ConstantController>(vec({std::cos(phi), std::sin(phi)})), realiser);
  SimulationOptions opt;
  opt.horizon = 6.0;
  const ClosedLoop loop(std::make_shared<Unicycle>(2.0, 4.0, false), ctrl);
  ZeroNoise noise;
  const SimulationResult res = Simulator(opt).run(loop, noise, vec({0, 0, -phi}), 0, {}, 1);
  double prevErr = INFINITY;
  for (const ArcSample& s : res.arc.samples()) {
    const double err = std::abs(std::remainder(phi - s.x[2], 2 * M_PI));
    EXPECT_LE(err, prevErr + 1e-12) << "the heading error never grows, t " << s.t;
    prevErr = err;
  }
  EXPECT_LT(prevErr, 1e-6);
  // Aligned, it drives along w at |w| = 1 m/s.
  const Vec& last = res.arc.samples().back().x;
  EXPECT_GT(last[0] * std::cos(phi) + last[1] * std::sin(phi), 1.0);
}

// A linear saddle field w(p) = J (p - c), J = [[mu, 1], [0, -nu]]: unstable rate mu, left
// eigenvector omega = (1, 1 / (mu + nu)).
TEST(VelocityTrackingRealiser, ItsSidePointsCoordinateObeysThePlanarAdversarysEquation) {
  const double mu = 3.0, nu = 2.0, k = 5.0;
  const Vec c = vec({0.6, -0.1});
  const Vec omega = vec({1.0, 1.0 / (mu + nu)});
  const VelocityTrackingRealiser r(k, INFINITY);
  const double lambda = 0.5 * (-k + std::sqrt(k * k + 4 * k * mu));
  EXPECT_NEAR(r.leadTime(mu), 1.0 / (lambda + k), 1e-15);
  EXPECT_EQ(r.leadTime(0.0), 0.0);
  const DoubleIntegrator plant(0.0, 0.0);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (int i = 0; i < 50; ++i) {
    const Vec x = vec({c[0] + d(rng), c[1] + d(rng), d(rng), d(rng)});
    const Vec e = vec({d(rng), d(rng)}) * 0.1;
    // The loop under position noise e: the contender sees p + e, the realiser y = x + e.
    Vec y = x;
    y.head(2) += e;
    const Vec w = vec({mu * (y[0] - c[0]) + (y[1] - c[1]), -nu * (y[1] - c[1])});
    Vec u, xd, z;
    r.realise(y, w, u);
    plant.dynamics(x, u, xd);
    r.sidePoint(x, {mu, -1.0}, Vec(), z);
    const double s = omega.dot(z - c);
    // ds/dt = omega . (p' + lead v'), exact for the linear loop: s' = lambda (s + omega . e).
    const double sd = omega.dot(xd.head(2) + r.leadTime(mu) * xd.tail(2));
    EXPECT_NEAR(sd, lambda * (s + omega.dot(e)), 1e-12) << "state " << x.transpose();
  }
  // Without an unstable rate the side point is the position.
  Vec z;
  r.sidePoint(vec({1, 2, 3, 4}), {}, Vec(), z);
  EXPECT_EQ(z, vec({1, 2}));
}

// Near a saddle w = (-a x, mu y) approached along the stable axis (x > 0, heading ~ pi), the
// heading loop's side coordinate - the side point's slope sigma = (y + lead v sin theta) / x -
// obeys sigma' = lambda sigma + (lambda - a) e_y / x to first order in (y, theta - pi, e), with
// lambda = 1 / lead - k_omega: the planar adversary's equation, so it holds the unicycle the
// same way. sigma' is differentiated along the loop's own vector field.
TEST(HeadingRealiser, ItsSidePointsCoordinateObeysThePlanarAdversarysEquation) {
  const double a = 2.0, mu = 1.5, k = 4.0;
  const HeadingRealiser r(k, 2.0, 0.0, 4.0);
  const double lead = r.leadTime({mu, -a});
  const double lambda = 1.0 / lead - k;
  EXPECT_NEAR(lambda * lambda - (a - k) * lambda - k * (a + mu), 0.0, 1e-12);
  // At a = 0, the velocity loop's lead (VelocityTrackingRealiser with k_v = k).
  EXPECT_NEAR(r.leadTime({mu, 0.0}), VelocityTrackingRealiser(k, INFINITY).leadTime(mu), 1e-15);
  const Unicycle plant(2.0, 4.0, false);
  const auto field = [&](const Vec& p) { return vec({-a * p[0], mu * p[1]}); };
  const auto sigma = [&](const Vec& x) {
    Vec z;
    r.sidePoint(x, {mu, -a}, field(x), z);
    return z[1] / x[0];
  };
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const double scale = 1e-4;  // first order: the remainder is O(scale^2)
  for (int i = 0; i < 50; ++i) {
    const Vec x = vec({0.35 + 0.15 * d(rng), scale * d(rng), M_PI + scale * d(rng)});
    const double ey = scale * d(rng);
    Vec u, xd;
    r.realise(x, field(vec({x[0], x[1] + ey})), u);
    plant.dynamics(x, u, xd);
    const double h = 1e-6;
    const double sigmaDot = (sigma(x + h * xd) - sigma(x - h * xd)) / (2 * h);
    EXPECT_NEAR(sigmaDot, lambda * sigma(x) + (lambda - a) * ey / x[0], 20 * scale * scale)
        << x.transpose();
  }
  // Without an unstable rate the side point is the position.
  Vec z;
  r.sidePoint(vec({1, 2, 0.3}), {}, vec({1, 1}), z);
  EXPECT_EQ(z, vec({1, 2}));
}

TEST(RealisedController, ForwardsSetsModesAndClearanceAtTheDecisionPoint) {
  const double l = 0.05;
  auto ws = std::make_shared<ProbeController>();
  auto realiser = std::make_shared<LookAheadRealiser>(l, 2.0, -2.0, 4.0);
  const RealisedController rc(ws, realiser);
  EXPECT_EQ(rc.numModes(), 2);
  EXPECT_EQ(rc.numDiscontinuities(), 1);
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> pos(-2, 2), ang(-4, 4);
  for (int k = 0; k < 200; ++k) {
    const Vec x = vec({pos(rng), pos(rng), ang(rng)});
    Vec z;
    realiser->decisionPoint(x, z);
    EXPECT_EQ(rc.initialMode(x), ws->initialMode(z));
    for (int q = 0; q < 2; ++q) {
      EXPECT_EQ(rc.flowSetValue(x, q), ws->flowSetValue(z, q));
      EXPECT_EQ(rc.jumpSetValue(x, q), ws->jumpSetValue(z, q));
      EXPECT_EQ(rc.discontinuityValue(x, q, 0), ws->discontinuityValue(z, q, 0));
      EXPECT_DOUBLE_EQ(rc.domainClearance(x, q), ws->domainClearance(z, q) / std::sqrt(1 + l * l));
      ModeCandidates a, b;
      rc.jumpModes(x, q, a);
      ws->jumpModes(z, q, b);
      ASSERT_EQ(a.size(), b.size());
      for (int i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].q, b[i].q);
        EXPECT_EQ(a[i].score, b[i].score);
      }
      Vec u, w, uExpected;
      rc.control(x, q, u);
      ws->control(z, q, w);
      realiser->realise(x, w, uExpected);
      EXPECT_EQ(u, uExpected);
    }
  }
}

// The workspace contender as a planar system, as PlantNoise wants it.
std::shared_ptr<const HybridSystem> planarSystem() {
  return std::make_shared<ClosedLoop>(std::make_shared<SingleIntegrator>(2),
                                      std::make_shared<ConstantController>(vec({1, 0})));
}

TEST(PlantNoise, SeparatrixPartIsTheAdversaryAtTheDecisionPoint) {
  const double eps = 0.02, l = 0.05;
  auto boundary = std::make_shared<HyperplaneBoundary>(vec({1.0, 0.0}), vec({0.0, 1.0}));
  auto realiser = std::make_shared<LookAheadRealiser>(l, 2.0, 0.0, 4.0);
  auto ws = planarSystem();
  PlantNoise noise(std::make_unique<SeparatrixAdversary>(eps, boundary), realiser, ws, 3,
                   {{2, 1, 0.0}}, 0.01);
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> pos(-0.2, 0.2), ang(-M_PI, M_PI);
  for (int k = 0; k < 100; ++k) {
    // A body below the boundary whose look-ahead point may be on either side of it.
    const Vec x = vec({1.0 + pos(rng), pos(rng) * 0.3, ang(rng)});
    Vec z;
    realiser->decisionPoint(x, z);
    SeparatrixAdversary alone(eps, boundary);
    alone.reset(z, 0, 5, *ws);
    noise.reset(x, 0, 5, *ws);
    ASSERT_EQ(noise.value().size(), 3);
    EXPECT_EQ(noise.value().head(2), alone.value().head(2));
    EXPECT_EQ(noise.value()[2], 0.0);  // the heading channel has eps 0
    EXPECT_EQ(noise.stateEventValue(x), alone.stateEventValue(z));
    // Across the switching surface both flip the same way.
    const Vec x2 = vec({x[0], x[1] - 0.5, x[2]});
    Vec z2;
    realiser->decisionPoint(x2, z2);
    alone.onStateEvent(0.1, z2, 0);
    noise.onStateEvent(0.1, x2, 0);
    EXPECT_EQ(noise.value().head(2), alone.value().head(2));
  }
}

std::vector<double> headingSequence(std::uint64_t seed, double epsHeading, double tau) {
  auto realiser = std::make_shared<LookAheadRealiser>(0.05, 2.0, 0.0, 4.0);
  auto ws = planarSystem();
  PlantNoise noise(std::make_unique<UniformBallNoise>(0.01, tau), realiser, ws, 3,
                   {{2, 1, epsHeading}}, tau);
  const Vec x = vec({0.0, 0.0, 0.3});
  noise.reset(x, 0, seed, *ws);
  std::vector<double> seq;
  for (int k = 0; k < 300; ++k) {
    const Vec& e = noise.value();
    EXPECT_LE(e.head(2).norm(), 0.01 * (1 + 1e-12));
    EXPECT_LE(std::abs(e[2]), epsHeading);
    seq.push_back(e[0]);
    seq.push_back(e[1]);
    seq.push_back(e[2]);
    const double t = noise.nextChangeTime();
    EXPECT_NEAR(t, (k + 1) * tau, 1e-9);
    noise.onTimeEvent(t, x, 0);
  }
  return seq;
}

TEST(PlantNoise, HeadingChannelIsBoundedHeldAndSeeded) {
  const std::vector<double> a = headingSequence(21, 0.1, 0.01);
  const std::vector<double> b = headingSequence(21, 0.1, 0.01);
  const std::vector<double> c = headingSequence(22, 0.1, 0.01);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The heading draws fill the channel: some near each end of [-0.1, 0.1].
  double lo = 0, hi = 0;
  for (size_t i = 2; i < a.size(); i += 3) lo = std::min(lo, a[i]), hi = std::max(hi, a[i]);
  EXPECT_LT(lo, -0.08);
  EXPECT_GT(hi, 0.08);
  // Heading noise leaves the position part's sequence as it was (its own stream).
  const std::vector<double> d = headingSequence(21, 0.05, 0.01);
  for (size_t i = 0; i < a.size(); i += 3) {
    EXPECT_EQ(a[i], d[i]);
    EXPECT_EQ(a[i + 1], d[i + 1]);
  }
}

}  // namespace
}  // namespace hb
