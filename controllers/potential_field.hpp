// PotentialField: Khatib's artificial potential field (O. Khatib, "Real-time obstacle avoidance
// for manipulators and mobile robots", IJRR 5(1), 1986), as a LyapunovFunction on R^n (n = 2 or
// 3, the dimension of the target and of the obstacles' fields), and the factory of its
// gradient-flow contender:
//   U(x) = 1/2 k_att |x - x_g|^2 + sum_i U_i(x),
//   U_i(x) = 1/2 eta (1/rho_i(x) - 1/rho0)^2  for rho_i(x) <= rho0,  0 beyond,
// rho_i the clearance of the vehicle from obstacle i alone (its ObstaclePiece's field: FCL in
// the contender, the obstacle grown by the vehicle radius), rho0 the limit distance of the
// obstacle's influence. Khatib's FIRAS repulsion is defined per obstacle and the potentials
// (forces) of all obstacles are superposed: the SUM over obstacles, not the nearest one only, is
// what is evaluated here. U is C^1 (each U_i and its derivative vanish at rho0) and +inf where
// some rho_i <= 0. Known limitation (Koren and Borenstein, "Potential field methods and their
// inherent limitations", ICRA 1991): local minima where attraction and repulsion balance, in
// front of and inside concave obstacles (environments/maps/u_trap.yaml; concave arrangements in
// 3-D), and oscillation in narrow passages. Units: x in m, k_att in 1/s, eta in m^4/s, rho0 in
// m, so that u = -grad U is in m/s.
//
// Evaluation: obstacle i is queried only where its piece's box and ball do not already show
// rho_i > rho0 (ObstaclePiece::fartherThan), so far obstacles cost one box test each and the
// sum is bitwise that over every obstacle (a skipped term is exactly 0).
#pragma once

#include <memory>
#include <vector>

#include "controllers/lyapunov_function.hpp"
#include "controllers/obstacle_piece.hpp"
#include "core/closed_loop.hpp"

namespace hb {

// The potential-field contender's parameters (suite keys in brackets):
//   k_att  [k_att]  1/s,    (0, 1e3], default 1.   Attractive gain (Khatib's k_p).
//   eta    [eta]    m^4/s,  (0, 1e6], default 0.1. Repulsive gain.
//   rho0   [rho0]   m,      (0, 1e6], default 1.   Limit distance of each obstacle's influence.
// u = -grad U, saturated only by the plant's speed bound (the map's vehicle), as for every
// contender.
struct PotentialFieldParameters {
  double kAtt = 1.0;
  double eta = 0.1;
  double rho0 = 1.0;
  // Throws std::invalid_argument("k_att: must be > 0 (got 0)") etc., naming the field.
  void validate() const;
};

class PotentialField final : public LyapunovFunction {
 public:
  // pieces: one per obstacle; all: the clearance from every obstacle (domain clearance and
  // escape direction), of the target's dimension. Throws std::invalid_argument for bad
  // parameters (validate()), a missing field or a dimension that does not match.
  PotentialField(const Vec& target, std::vector<ObstaclePiece> pieces,
                 std::shared_ptr<const DistanceField> all, const PotentialFieldParameters& p);
  double value(const Vec& x) const override;
  void gradient(const Vec& x, Vec& g) const override;
  double valueAndGradient(const Vec& x, Vec& g) const override;
  double domainClearance(const Vec& x) const override;  // the least rho_i(x)
  // The direction out of the nearest obstacle at x (the escape of a noisy measurement): the
  // field's gradient, or +-e_1 towards the side of the target's first coordinate where it is 0.
  Vec escapeDirection(const Vec& x) const;
  const Vec& target() const { return target_; }
  int dimension() const { return static_cast<int>(target_.size()); }

 private:
  double evaluate(const Vec& x, Vec* grad) const;
  template <int N>  // the per-step kernel, fixed-size in R^N (N = 2, 3)
  double evaluateN(const Vec& x, Vec* grad) const;

  Vec target_;
  PotentialFieldParameters p_;
  std::vector<ObstaclePiece> pieces_;
  std::shared_ptr<const DistanceField> all_;
};

// The contender's controller: a GradientController named "potential-field" on U (unsaturated:
// the plant's bound applies; a 2-D map's workspace disk is not one of U's obstacles: leaving it
// ends a trial as `left_workspace`, as for the other contenders that do not model it). Throws
// std::invalid_argument as the constructor does.
std::shared_ptr<const Controller> makePotentialField(const Vec& target,
                                                     std::vector<ObstaclePiece> pieces,
                                                     std::shared_ptr<const DistanceField> all,
                                                     const PotentialFieldParameters& p);

}  // namespace hb
