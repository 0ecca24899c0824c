// AvoidanceHybridController: a stabilization / avoidance hybrid feedback with hysteresis, after
// Berkane, Bisoffi and Dimarogonas, "A hybrid controller for obstacle avoidance in an
// n-dimensional Euclidean space" (ECC 2019, arXiv 1903.04392) and its several-obstacle journal
// version ("Obstacle avoidance via hybrid feedback", arXiv 2102.02883), for x' = u in R^n (n = 2
// or 3, the target's dimension) and several well-separated balls (disks in the plane). See
// controllers/README.md ("A second hybrid design") for why this design, what of it is the
// paper's and what is this suite's reading of it.
//
// Modes q: 0 = stabilization (motion to the target), 1 and 2 = avoidance of the nearest obstacle
// one way or the other (in the plane counter-clockwise and clockwise). With e = y - x_t, the
// clearance d(y) from the nearest obstacle grown by the vehicle radius (the obstacles'
// DistanceField: FCL in the contender), its outward unit normal n(y) and
// cos b(y) = <-e, n> / |e| (b: the angle between the direction to the target and n):
//   u = -k e in q = 0,   u = the avoidance law's velocity in q = 1, 2
// (controllers/avoidance_law.hpp: the one part that depends on the dimension; in the plane
// u = s k |e| J n, sliding along the level set of d at the stabilizing field's speed). The sets
// (metres; d_s < d_h):
//   C_0 = {d >= d_s} u {cos b >= 0},           D_0 = {d <= d_s} n {cos b <= 0},
//   C_a = {d <= d_h} n {cos b <= eps_x},       D_a = {d >= d_h} u {cos b >= eps_x},   a = 1, 2,
//   Q_c(y, 0) = the law's entry modes,   Q_c(y, a) = {0}.
// The hysteresis: a jump into avoidance happens on the arc {d = d_s, cos b <= 0}; leaving it
// needs d >= d_h or cos b >= eps_x, and the mode (the way round) is held in between, so noise
// across the obstacle-target axis (the single barrier's saddle, Theorem 2.6) cannot hold the
// vehicle: no decision is taken there after the jump. jumpMargin() is the distance between the
// entry arc and D_a and between the exit point and D_0, computed from the disk geometry in
// closed form (tested against the sets evaluated through FCL); the sets are symmetric about the
// obstacle-target axis, so in R^3 it is the planar closed form in each meridian plane. Several
// obstacles: each is passed this way; global convergence with several is tested, not proved.
//
// Inside an obstacle (d < 0: a measurement that noise put there) u = v_esc n(y) in every mode,
// along the outward normal the field returns; the sets keep their formulas there (cos b uses
// the same n), so C_c u D_c still covers every point. At y = x_t cos b = 1 and u = 0; where no
// obstacle is within 2 d_h (the query's cutoff, DistanceField::clearanceBelow) cos b = 1 and
// the avoidance modes, being in D_a, use -k e. control() allocates nothing. Thread-safe: the
// four calls at one measurement share one query through a per-thread cache (see
// cachedGeometry), as controllers/blade_hybrid_controller.hpp does.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/avoidance_law.hpp"
#include "controllers/sphere_ball.hpp"
#include "core/closed_loop.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// Every parameter, with its suite key, unit, allowed range and default:
//   gain                 k      1/s  finite, > 0                      default 1.0
//   activation_distance  d_s    m    finite, > 0                      default 0.2
//   release_distance     d_h    m    finite, > activation_distance    default 0.3
//   exit_cosine          eps_x  -    in (0, 1)                        default 0.2
//   escape_speed         v_esc  m/s  finite, > 0                      default 1.0
//   auxiliary_angle      theta  deg  in (0, 90)                       default 30 (R^3 only: the
//                                    SpatialAvoidance law's auxiliary points)
// The speed bound is the vehicle's (core/single_integrator.hpp); the design leaves u unbounded,
// as the paper's stabilizing feedback -k x is.
struct AvoidanceHybridParameters {
  double gain = 1.0;
  double activationDistance = 0.2;
  double releaseDistance = 0.3;
  double exitCosine = 0.2;
  double escapeSpeed = 1.0;
  double auxiliaryAngle = 30.0;
};

// Throws std::invalid_argument("FIELD: reason (allowed ...)") naming the suite key.
void validate(const AvoidanceHybridParameters& p);

class AvoidanceHybridController final : public Controller {
 public:
  static constexpr int kStabilize = 0, kCounterClockwise = 1, kClockwise = 2;
  static constexpr int kAvoidPlus = 1, kAvoidMinus = 2;  // the names in R^3

  // field: the clearance of the vehicle from every obstacle (its `obstacle` index is the index
  // into `obstacles`); obstacles: the balls (grown by the vehicle radius) the hysteresis margin
  // is computed for; law: the avoidance modes' velocity (PlanarAvoidance, SpatialAvoidance).
  // Throws std::invalid_argument from validate(), or for a missing field or law or a dimension
  // that does not match.
  AvoidanceHybridController(std::shared_ptr<const DistanceField> field,
                            std::vector<SphereBall> obstacles, const Vec& target,
                            AvoidanceHybridParameters p, std::shared_ptr<const AvoidanceLaw> law);

  std::string name() const override { return "avoidance-hybrid"; }
  int numModes() const override { return 3; }
  void control(const Vec& y, int q, Vec& u) const override;
  double flowSetValue(const Vec& y, int q) const override;
  double jumpSetValue(const Vec& y, int q) const override;
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override;
  int initialMode(const Vec& /*y0*/) const override { return kStabilize; }

  // The hysteresis margin (m): the least, over the balls, of jumpMargin(target, centre, radius,
  // p). +inf without obstacles. Throws std::invalid_argument where the target is within d_h of
  // a ball (a map avoidanceHybridApplies refuses).
  double jumpMargin() const;
  const AvoidanceHybridParameters& parameters() const { return p_; }
  const DistanceField& field() const { return *field_; }
  const AvoidanceLaw& law() const { return *law_; }
  int dimension() const { return static_cast<int>(target_.size()); }

  using Geometry = AvoidanceGeometry;
  // What the sets and u read at y (uncached).
  Geometry geometry(const Vec& y) const;

 private:
  // geometry(y) through this thread's one-entry cache (thread_local, keyed by serial_ and the
  // bits of y: no lock, no allocation, bitwise the uncached value). The geometry itself is
  // computed on fixed-size vectors of the dimension (geometryFrom<N> in the source).
  const Geometry& cachedGeometry(const Vec& y) const;

  std::uint64_t serial_;  // unique per controller constructed: the cache's key
  std::shared_ptr<const DistanceField> field_;
  std::vector<SphereBall> obstacles_;
  Vec target_;
  Eigen::Vector3d target3_ = Eigen::Vector3d::Zero();  // target_, zero-padded to R^3
  AvoidanceHybridParameters p_;
  std::shared_ptr<const AvoidanceLaw> law_;
};

// The hysteresis margin at one disk (centre c, radius rho already grown by the vehicle) in
// closed form: min(d_h - d_s, the distance from the end of the entry arc {|y - c| = rho + d_s,
// cos b = 0} to the exit curve {cos b = eps_x, |y - c| <= rho + d_h}, the distance from the exit
// point on the avoidance circle {|y - c| = rho + d_s, cos b = eps_x} to the Thales curve
// {cos b = 0, |y - c| <= rho + d_s}). In polar coordinates about c with phi from the direction
// of the target (distance L), cos b = 0 at cos phi = R / L and cos b = eps_x at
// cos phi = (R (1 - eps_x^2) + eps_x sqrt(L^2 - (1 - eps_x^2) R^2)) / L; the two 1-D minimisations
// over R are a dense scan refined by golden section. Requires L > rho + d_h.
double jumpMargin(const Vec& target, const Vec& centre, double rho,
                  const AvoidanceHybridParameters& p);
// The same for a solution that goes round at another radius R in (0, rho + d_s] about c: one
// that starts inside the activation annulus in D_0 jumps where it is and slides along
// |y - c| = R. The angular parts shrink about in proportion to R (the sets' boundaries meet at
// c), the radial part is d_h - (R - rho). jumpMargin is jumpMarginAt(..., rho + d_s, p).
double jumpMarginAt(const Vec& target, const Vec& centre, double rho, double radius,
                    const AvoidanceHybridParameters& p);

// Why the design's guarantees do not hold on the map, or nullopt: every obstacle must be a disk
// (sphere; the paper's obstacles are balls / ellipsoids), every two of them (grown by the
// vehicle radius) must be more than 2 d_h apart (the avoidance annuli or shells are disjoint, so
// the nearest obstacle is the avoided one), the target must be more than d_h from every grown
// ball, and every annulus {d <= d_h} must lie inside the workspace (bounds); in R^3 also
// SpatialAvoidance::refusal for every sphere.
std::optional<std::string> avoidanceHybridApplies(const EnvironmentSpec& env,
                                                  const AvoidanceHybridParameters& p = {});

// The controller on a map: its obstacles, vehicle radius and target, the law of its dimension;
// field: the clearance from the map's obstacles (FCL's, fclObstacleField, when null). Throws
// std::invalid_argument for invalid parameters (validate) and, with the reason of
// avoidanceHybridApplies, where the design does not apply.
std::shared_ptr<const Controller> makeAvoidanceHybrid(
    const EnvironmentSpec& env, const AvoidanceHybridParameters& p,
    std::shared_ptr<const DistanceField> field = nullptr);

}  // namespace hb
