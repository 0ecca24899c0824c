// Test helpers for the 3-D baselines (tests/test_*3d*.cpp): the closed-form DistanceField of a
// sphere map (ShapeField3d: the vehicle ball's clearance |x - c| - r - r_v), the
// ObstaclePiece list of a sphere map, a ball map, and a zero-noise closed-loop run on the
// speed-bounded single integrator with goal, collision and leaving-the-bounds terminal sets.
// Independent of FCL (environments/obstacle_field.hpp) so the controllers are tested against
// an exact field.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "controllers/obstacle_piece.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/simulator.hpp"
#include "core/single_integrator.hpp"
#include "core/terminal_set.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "tests/sphere_field3d.hpp"
#include "tests/test_support.hpp"

namespace hb::test3d {

// The closed-form field of a sphere map (tests/sphere_field3d.hpp's ShapeField3d).
using test::ShapeField3d;

inline SolidSpec sphere(const char* name, Eigen::Vector3d c, double r) {
  SolidSpec o;
  o.name = name;
  o.kind = SolidKind::kSphere;
  o.center = c;
  o.radius = r;
  return o;
}

// Example 5.2 lifted to a ball: a ball of radius 1 at the origin, target (3, 0, 0), bounds
// [-4, 4]^3, vehicle radius 0.1; or with `forest` four more balls.
inline EnvironmentSpec ballMap(bool forest = false) {
  EnvironmentSpec e;
  e.name = forest ? "forest3d_test" : "ball3d_test";
  e.boundsLo = Eigen::Vector3d::Constant(-4);
  e.boundsHi = Eigen::Vector3d::Constant(4);
  e.target = Eigen::Vector3d(3, 0, 0);
  e.vehicleRadius = 0.1;
  e.solids = {sphere("ball", Eigen::Vector3d::Zero(), 1.0)};
  if (forest) {
    e.solids.push_back(sphere("b1", Eigen::Vector3d(0.5, 2.2, 0.3), 0.5));
    e.solids.push_back(sphere("b2", Eigen::Vector3d(-0.3, -1.5, 2.0), 0.6));
    e.solids.push_back(sphere("b3", Eigen::Vector3d(1.0, -0.6, -2.4), 0.5));
    e.solids.push_back(sphere("b4", Eigen::Vector3d(-2.4, 1.0, -1.0), 0.4));
  }
  return e;
}

inline std::shared_ptr<const DistanceField> field(const EnvironmentSpec& e) {
  return std::make_shared<ShapeField3d>(e.solids, e.vehicleRadius);
}

inline std::vector<ObstaclePiece> pieces(const EnvironmentSpec& e) {
  std::vector<ObstaclePiece> out;
  for (const SolidSpec& o : e.solids)
    out.push_back(
        obstaclePiece(o, e.vehicleRadius,
                      std::make_shared<ShapeField3d>(std::vector<SolidSpec>{o}, e.vehicleRadius)));
  return out;
}

using hb::testing::toVec;

class Collision3d final : public TerminalSet {
 public:
  explicit Collision3d(std::shared_ptr<const DistanceField> f) : f_(std::move(f)) {}
  double value(const Vec& x) const override {
    return f_->clearance(Eigen::Vector3d(x[0], x[1], x[2])).distance;
  }
  Outcome outcome() const override { return Outcome::kCollision; }

 private:
  std::shared_ptr<const DistanceField> f_;
};

class BoxExit3d final : public TerminalSet {
 public:
  BoxExit3d(Eigen::Vector3d lo, Eigen::Vector3d hi) : lo_(lo), hi_(hi) {}
  double value(const Vec& x) const override {
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) m = std::min({m, x[i] - lo_[i], hi_[i] - x[i]});
    return m;  // > 0 inside
  }
  Outcome outcome() const override { return Outcome::kLeftWorkspace; }

 private:
  Eigen::Vector3d lo_, hi_;
};

using hb::testing::v3;

// A zero-noise run on x' = sat(u), |x'| <= maxSpeed, recording the arc.
inline SimulationResult run(const EnvironmentSpec& e, const std::shared_ptr<const Controller>& c,
                            const Vec& x0, double maxSpeed = 1.0, double horizon = 60.0) {
  const ClosedLoop loop(std::make_shared<SingleIntegrator>(3, maxSpeed), c);
  const GoalBalls goal({v3(e.target.x(), e.target.y(), e.target.z())}, 0.05);
  const Collision3d collision(field(e));
  const BoxExit3d exit(e.boundsLo, e.boundsHi);
  SimulationOptions o;
  o.horizon = horizon;
  ZeroNoise noise;
  return Simulator(o).run(loop, noise, x0, 0, {&goal, &collision, &exit}, 1);
}

// Generic starts: behind and around the ball, off the obstacle-target axis.
inline std::vector<Vec> genericStarts() {
  return {v3(-3, 0.3, 0.2),  v3(-2.5, -1, 1.2),  v3(-3, 1.5, -1),
          v3(0.2, 2.5, 2.2), v3(-1.8, -2.6, -2), v3(2, -2.5, 1)};
}

// The largest speed along a recorded arc: |x_{k+1} - x_k| / (t_{k+1} - t_k) over flow steps.
inline double maxArcSpeed(const SimulationResult& r) {
  double v = 0.0;
  const auto& s = r.arc.samples();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dt = s[k].t - s[k - 1].t;
    if (dt > 1e-9) v = std::max(v, (s[k].x - s[k - 1].x).norm() / dt);
  }
  return v;
}

}  // namespace hb::test3d
