// AvoidanceLaw: what of the stabilization / avoidance hybrid feedback
// (controllers/avoidance_hybrid_controller.hpp) depends on the dimension - the avoidance modes'
// velocity and which of them a jump from the stabilization mode may enter. The modes' roles, the
// flow and jump sets and the hysteresis are written with the clearance d, the outward normal n
// and the angle b between the direction to the target and n, which are dimension-free, and live
// in the controller. Two laws, after Berkane, Bisoffi and Dimarogonas ("A hybrid controller for
// obstacle avoidance in an n-dimensional Euclidean space", ECC 2019, arXiv 1903.04392;
// several obstacles: "Obstacle avoidance via hybrid feedback", arXiv 2102.02883):
//
// PlanarAvoidance (R^2): J the rotation by +90 degrees, s = +1 (mode 1, counter-clockwise) or -1
// (mode 2, clockwise), e = y - x_t: u = s k |e| J n(y), sliding along the level set of d (a
// circle around a disk) at the stabilizing field's speed. Q_c(y, 0) = {a : s_a <-e, J n> >= 0},
// scored -s_a <-e, J n> / |e| (the way that shortens |e| more; both on the axis behind the
// obstacle).
//
// SpatialAvoidance (R^3): the plane's rotation has no 3-D counterpart. The papers' n-dimensional
// avoidance mode slides along the obstacle by projecting a stabilising field onto the tangent
// space of the sphere, pi(n) = I - n n^T. The projection of -k (x - x_t) itself vanishes on the
// axis behind the obstacle (the single barrier's saddle and its stable curve), so each avoidance
// mode a = 1, 2 steers instead to an auxiliary point p_a off the axis:
//   u = -k pi(n) (y - p_a),   p_a = x_t + s_a L_i tan(theta) v_i,
// s_1 = +1, s_2 = -1, L_i the distance from obstacle i's centre c_i to the target, v_i a fixed
// unit vector orthogonal to the axis c_i -> x_t, theta the auxiliary angle (p_a is seen from
// c_i at the angle theta from the target). On a sphere |y - c_i| = R this is the gradient flow
// of 1/2 |y - p_a|^2 restricted to the sphere: d stays constant and the solution converges to
// y*_a = c_i + R (p_a - c_i)/|p_a - c_i| from every point but its antipode. Q_c(y, 0) =
// {a : <u_a(y), -e> >= 0}, scored -<u_a, -e> (the two inner products sum to 2 k |pi(n) e|^2 >= 0,
// so one always qualifies, and the antipode of y*_a, where u_a = 0, is never entered in mode a).
// refusal() checks that cos b(y*_a) > eps_x at every avoidance radius R in [rho, rho + d_s], so
// an avoidance solution reaches D_a in finite time at constant d. The stored copies of the papers
// reachable from this workspace hold only their beginnings (abstract, introduction), so the
// auxiliary-point law, theta and the defaults are this suite's reading of their scheme, not a
// transcription of their equations (controllers/README.md).
//
// Units: metres, seconds, u in m/s; world frame. Thread safe (const), no allocation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/sphere_ball.hpp"
#include "core/closed_loop.hpp"

namespace hb {

// What the sets and u read at y: the clearance d (clamped to 2 d_h beyond the cutoff), the unit
// normal n (zero where unknown), cos b, and the nearest obstacle (-1 when none is near). The
// normal is stored at the largest dimension the design has, 3, its components past the
// dimension of y zero: the per-step kernels then work on fixed-size vectors and the geometry is
// copied into the controller's per-measurement cache without a dynamic vector.
struct AvoidanceGeometry {
  double clearance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double cosAngle = 1.0;
  int obstacle = -1;
};

class AvoidanceLaw {
 public:
  static constexpr int kFirst = 1, kSecond = 2;  // the avoidance modes
  virtual ~AvoidanceLaw() = default;
  // u of avoidance mode a (kFirst or kSecond) at y outside the obstacle g.obstacle (>= 0).
  virtual void velocity(const Vec& y, const AvoidanceGeometry& g, int a, Vec& u) const = 0;
  // Q_c(y, 0): the avoidance modes a jump from the stabilization mode may enter, scored.
  virtual void entryModes(const Vec& y, const AvoidanceGeometry& g, ModeCandidates& out) const = 0;
};

class PlanarAvoidance final : public AvoidanceLaw {
 public:
  PlanarAvoidance(const Vec& target, double gain) : target_(target[0], target[1]), gain_(gain) {}
  void velocity(const Vec& y, const AvoidanceGeometry& g, int a, Vec& u) const override;
  void entryModes(const Vec& y, const AvoidanceGeometry& g, ModeCandidates& out) const override;
  // <-e, J n> / |e|: the tangential part of the direction to the target (0 where no obstacle is
  // near or y is the target).
  double tangential(const Vec& y, const AvoidanceGeometry& g) const;

 private:
  Eigen::Vector2d target_;
  double gain_;
};

class SpatialAvoidance final : public AvoidanceLaw {
 public:
  // obstacles: the avoided balls (their centres define the axes); auxiliaryAngle theta in
  // degrees, (0, 90).
  SpatialAvoidance(const Vec& target, const std::vector<SphereBall>& obstacles, double gain,
                   double auxiliaryAngle);
  void velocity(const Vec& y, const AvoidanceGeometry& g, int a, Vec& u) const override;
  void entryModes(const Vec& y, const AvoidanceGeometry& g, ModeCandidates& out) const override;
  // The auxiliary point p_a of obstacle i (a = kFirst, kSecond).
  Vec auxiliaryPoint(int i, int a) const { return Vec(auxiliary(i, a)); }
  // Why the avoidance flow about a ball of radius rho (grown) whose centre is L from the target
  // would not end in D_a (cos b(y*_a) <= eps_x at some radius in [rho, rho + d_s]), or nullopt.
  static std::optional<std::string> refusal(const std::string& name, double L, double rho,
                                            double activationDistance, double exitCosine,
                                            double auxiliaryAngle);

 private:
  const Eigen::Vector3d& auxiliary(int i, int a) const {
    return auxiliary_[static_cast<std::size_t>(2 * i + (a == kFirst ? 0 : 1))];
  }

  Eigen::Vector3d target_;
  std::vector<Eigen::Vector3d> auxiliary_;  // p_1, p_2 of obstacle 0, then of obstacle 1, ...
  double gain_;
};

}  // namespace hb
