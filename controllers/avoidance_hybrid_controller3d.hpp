// AvoidanceHybridController3d: the stabilization / avoidance hybrid feedback with hysteresis of
// Berkane, Bisoffi and Dimarogonas, "A hybrid controller for obstacle avoidance in an
// n-dimensional Euclidean space" (ECC 2019, arXiv 1903.04392; several obstacles: "Obstacle
// avoidance via hybrid feedback", arXiv 2102.02883), in R^3 for x' = u and well-separated
// spheres. The 3-D counterpart of controllers/avoidance_hybrid_controller.hpp: the same modes'
// roles, the same flow and jump sets (written with the clearance d and the angle b between the
// direction to the target and the outward normal n, which are dimension-free), the same
// hysteresis; only the avoidance law changes, because the plane's rotation by 90 degrees has no
// 3-D counterpart.
//
// Avoidance law (what of it is the papers'): their n-dimensional avoidance mode slides along
// the obstacle by projecting a stabilising field onto the tangent space of the sphere,
// pi(n) = I - n n^T. The projection of -k (x - x_t) itself vanishes on the axis behind the
// obstacle (the single barrier's saddle and its stable curve), so each avoidance mode a = 1, 2
// steers instead to an auxiliary point p_a off the axis:
//   u = -k e (q = 0),   u = -k pi(n) (y - p_a) (q = a),   p_a = x_t + s_a L_i tan(theta) v_i,
// s_1 = +1, s_2 = -1, L_i the distance from obstacle i's centre c_i to the target, v_i a fixed
// unit vector orthogonal to the axis c_i -> x_t, theta the auxiliary angle (p_a is seen from c_i
// at the angle theta from the target). On a sphere |y - c_i| = R this is the gradient flow of
// 1/2 |y - p_a|^2 restricted to the sphere: d stays constant and the solution converges to
// y*_a = c_i + R (p_a - c_i)/|p_a - c_i| from every point but its antipode.
// The stored copies of the papers reachable from this workspace hold only their beginnings
// (abstract, introduction), so the auxiliary-point law, theta and the defaults are this suite's
// reading of their scheme, not a transcription of their equations (controllers/README.md).
//
// Sets (as in 2-D; cos b = <-e, n>/|e|, d_s < d_h):
//   C_0 = {d >= d_s} u {cos b >= 0},      D_0 = {d <= d_s} n {cos b <= 0},
//   C_a = {d <= d_h} n {cos b <= eps_x},  D_a = {d >= d_h} u {cos b >= eps_x},
//   Q_c(y, 0) = {a : <u_a(y), -e> >= 0} (scored -<u_a, -e>: the way that shortens |e| more; the
//   two inner products sum to 2 k |pi(n) e|^2 >= 0, so one always qualifies, and the antipode of
//   y*_a, where u_a = 0, is never entered in mode a), Q_c(y, a) = {0}.
// Guarantee (our argument): applies() checks that cos b(y*_a) > eps_x at every avoidance radius
// R in [rho, rho + d_s] of every sphere, so an avoidance solution reaches D_a in finite time at
// constant d; after it the straight line to the target moves away from that sphere (cos b > 0),
// which is then not avoided again on that line. The hysteresis margin is the 2-D closed form in
// each meridian plane (the sets are symmetric about the axis): jumpMargin(). Several obstacles:
// each is passed this way; global convergence with several is tested, not proved here.
//
// Inside an obstacle (d < 0) u = v_esc n in every mode. Where no obstacle is within 2 d_h cos b
// is taken as 1 (far). control / flowSetValue / jumpSetValue / jumpModes at one measurement
// share one field query (per-thread cache keyed by the controller's serial and the bits of y).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/avoidance_hybrid_controller.hpp"  // AvoidanceHybridParameters
#include "core/closed_loop.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

// The 2-D parameters (same suite keys, units, ranges, defaults) plus
//   auxiliary_angle  theta  degrees  in (0, 90)  default 30.
struct AvoidanceHybrid3dParameters {
  AvoidanceHybridParameters base;
  double auxiliaryAngle = 30.0;
};
// Throws std::invalid_argument("FIELD: reason (allowed ...)").
void validate(const AvoidanceHybrid3dParameters& p);

class AvoidanceHybridController3d final : public Controller {
 public:
  static constexpr int kStabilize = 0, kAvoidPlus = 1, kAvoidMinus = 2;

  // field: the clearance of the vehicle ball from every obstacle (its `obstacle` index must be
  // the index into `obstacles`); obstacles: spheres (their centres define the axes).
  AvoidanceHybridController3d(std::shared_ptr<const DistanceField> field,
                              std::vector<ObstacleSpec3d> obstacles, double vehicleRadius,
                              const Eigen::Vector3d& target, AvoidanceHybrid3dParameters p);

  std::string name() const override { return "avoidance-hybrid"; }
  int numModes() const override { return 3; }
  void control(const Vec& y, int q, Vec& u) const override;
  double flowSetValue(const Vec& y, int q) const override;
  double jumpSetValue(const Vec& y, int q) const override;
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override;
  int initialMode(const Vec& /*y0*/) const override { return kStabilize; }

  // The least over the spheres of the 2-D closed-form margin in a meridian plane (m).
  double jumpMargin() const;
  // The auxiliary point p_a of obstacle i (a = 1, 2).
  Eigen::Vector3d auxiliaryPoint(int i, int a) const;

  struct Geometry {
    double clearance;        // d, clamped to 2 d_h when nothing is nearer
    Eigen::Vector3d normal;  // n (zero when far)
    double cosAngle;         // cos b
    int obstacle;            // nearest obstacle, -1 when far
  };
  Geometry geometry(const Eigen::Vector3d& y) const;
  // The avoidance velocity of mode a at y (from its geometry g).
  Eigen::Vector3d avoidance(const Eigen::Vector3d& y, const Geometry& g, int a) const;

 private:
  const Geometry& cachedGeometry(const Vec& y) const;
  std::uint64_t serial_;
  std::shared_ptr<const DistanceField> field_;
  std::vector<ObstacleSpec3d> obstacles_;
  std::vector<Eigen::Vector3d> side_;  // v_i
  std::vector<double> offset_;         // L_i tan(theta)
  double vehicleRadius_;
  Eigen::Vector3d target_;
  AvoidanceHybrid3dParameters p_;
};

// Why the design's guarantees do not hold on the map, or nullopt: every obstacle a sphere, the
// grown spheres more than 2 d_h apart, the target more than d_h from each, each annulus
// {d <= d_h} inside the bounds, and cos b(y*_a) > eps_x for every sphere and avoidance radius.
std::optional<std::string> avoidanceHybrid3dApplies(const EnvironmentSpec3d& env,
                                                    const AvoidanceHybrid3dParameters& p = {});

// The controller on a map; field: the map's obstacle field (c.fields3d->obstacles). Throws
// std::invalid_argument for invalid parameters or with the reason where it does not apply.
std::shared_ptr<const Controller> makeAvoidanceHybrid3d(
    const EnvironmentSpec3d& env, std::shared_ptr<const DistanceField> field,
    const AvoidanceHybrid3dParameters& p);

}  // namespace hb
