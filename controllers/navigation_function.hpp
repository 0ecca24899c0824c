// NavigationFunction: Rimon and Koditschek's navigation function on a sphere world in R^n
// (Koditschek and Rimon, "Robot navigation functions on manifolds with boundary", Adv. Appl.
// Math. 11, 1990; Rimon and Koditschek, "Exact robot navigation using artificial potential
// functions", IEEE T-RA 8(5), 1992: the construction is for sphere worlds in E^n), as a
// LyapunovFunction, and the factory of its gradient-flow contender. n = 2 or 3, the dimension of
// the target.
//
// Sphere world: a workspace ball (centre q_0, radius r_0) holding disjoint ball obstacles (q_i,
// r_i), i = 1..M. The vehicle's radius r_v is absorbed into the configuration space: r_0 - r_v,
// r_i + r_v. What is per dimension is only where a map's sphere world comes from: a 2-D map's
// `workspace:` disk and circles; a 3-D map has box bounds, not a ball, so its outer boundary is
// the ball inscribed in the bounds (centre the box's centre, radius its least half-extent), and
// its obstacles must be spheres (starts between that ball and the box corners are outside phi's
// domain: the controller escapes towards the ball's centre there, as outside the 2-D disk). With
//   gamma(q)  = |q - q_d|^2                    (q_d the target)
//   beta_0(q) = r_0^2 - |q - q_0|^2            (> 0 inside the workspace)
//   beta_i(q) = |q - q_i|^2 - r_i^2            (> 0 outside obstacle i)
//   beta      = prod_{i=0..M} beta_i
// the function is phi = gamma / (gamma^kappa + beta)^(1/kappa), in [0, 1): 0 at the target, 1 on
// the boundary of the free space; +inf outside it (the LyapunovFunction convention). The paper
// proves that for kappa above a threshold N (which depends on the map) phi is a navigation
// function: the target its only minimum and every other critical point a non-degenerate saddle,
// one near each obstacle. The threshold on environments/maps/sphere_disk.yaml is measured in
// tests/test_navigation_function.cpp (see controllers/README.md).
//
// Numerics. gamma^kappa and beta over- and underflow long before kappa = 1000, and phi becomes
// numerically flat; so everything is evaluated in the log domain:
//   L = ln(gamma^kappa + beta) = logaddexp(kappa ln gamma, ln beta),  phi = exp(ln gamma -
//   L/kappa), w = gamma^kappa / (gamma^kappa + beta) = exp(kappa ln gamma - L),  1 - w = exp(ln
//   beta - L), grad phi = (1 - w) [ 2 exp(-L/kappa) (q - q_d) - (phi/kappa) sum_i grad beta_i /
//   beta_i ],
// with beta_i formed as (d - r)(d + r) to keep its relative accuracy near the boundary. Every
// factor is in [0, 1] or a ratio of moderate numbers, so kappa up to 1e4 stays finite and
// accurate to a few ulps of phi (tested against a long double direct formula). Units: q in m,
// phi dimensionless, grad phi in 1/m.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/lyapunov_function.hpp"
#include "controllers/sphere_ball.hpp"
#include "core/closed_loop.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

class NavigationFunction final : public LyapunovFunction {
 public:
  // workspace: obstacle 0; obstacles: the balls, of the target's dimension. Throws
  // std::invalid_argument for kappa not a finite number > 0, a radius not > 0 or a centre of
  // another dimension (the geometry is checked by navigationFunctionApplies).
  NavigationFunction(const Vec& target, const SphereBall& workspace,
                     std::vector<SphereBall> obstacles, double kappa);
  double value(const Vec& q) const override;
  void gradient(const Vec& q, Vec& g) const override;
  double valueAndGradient(const Vec& q, Vec& g) const override;
  // The distance from q to the nearest boundary of the free space (negative outside it).
  double domainClearance(const Vec& q) const override;
  // ln phi(q), finite down to the target's neighbourhood (-inf at the target, +inf outside).
  double logValue(const Vec& q) const;
  // A unit direction from q back into the free space (out of the most violated ball).
  Vec escapeDirection(const Vec& q) const;
  // ln beta and sum_i grad beta_i / beta_i at p; false outside the free space.
  bool logBeta(const Vec& p, double& lnBeta, Vec* gradOverBeta) const;

  double kappa() const { return kappa_; }
  int dimension() const { return static_cast<int>(target_.size()); }
  const Vec& target() const { return target_; }
  const SphereBall& workspace() const { return workspace_; }
  const std::vector<SphereBall>& obstacles() const { return obstacles_; }

 private:
  // The per-step kernels on R^N (N = 2, 3): the same operations as over Vec, fixed-size.
  template <int N>
  bool logBetaN(const Vec& p, double& lnBeta, Eigen::Matrix<double, N, 1>* gradOverBeta) const;
  template <int N>
  double logValueN(const Vec& p) const;
  template <int N>
  double valueAndGradientN(const Vec& p, Vec& g) const;

  Vec target_;
  SphereBall workspace_;
  std::vector<SphereBall> obstacles_;
  double kappa_;
  friend class NavigationFunctionShape;  // its kernel reads logBetaN
};

// The shape of phi for critical-point searches: psi = gamma / beta^(1/kappa) = (gamma^kappa /
// beta)^(1/kappa), Rimon and Koditschek's phi_hat^(1/kappa). phi = sigma(psi) with sigma(s) =
// s / (1 + s^kappa)^(1/kappa), strictly increasing with sigma' > 0 on [0, inf), so psi and phi
// have the same critical points, and at each of them Hess phi = sigma'(psi) Hess psi: the same
// kind (minimum, saddle, maximum) and non-degeneracy. phi itself is numerically flat for large
// kappa (|grad phi| ~ 1e-50 1/m near the workspace circle at kappa = 50, where phi = 1 to double
// precision), which no gradient tolerance can tell from a critical point; psi grows to +inf at
// the boundary instead. Evaluated in the log domain as exp(ln gamma - ln beta / kappa). m^2.
class NavigationFunctionShape final : public LyapunovFunction {
 public:
  explicit NavigationFunctionShape(std::shared_ptr<const NavigationFunction> phi);
  double value(const Vec& q) const override;
  void gradient(const Vec& q, Vec& g) const override;
  double valueAndGradient(const Vec& q, Vec& g) const override;
  double domainClearance(const Vec& q) const override { return phi_->domainClearance(q); }

 private:
  template <int N>
  double valueAndGradientN(const Vec& q, Vec& g) const;  // fixed-size, as phi's kernels

  std::shared_ptr<const NavigationFunction> phi_;
};

// The navigation-function contender's parameters (suite keys in brackets):
//   kappa  [kappa]  dimensionless, (0, 1e4], default 10. Rimon-Koditschek's tuning exponent;
//                   the property holds above a map-dependent threshold (sphere_disk: see
//                   controllers/README.md); the default is above it on sphere_disk.
//   speed  [speed]  m/s, [0, 1e3], default 1. > 0: the normalised gradient flow
//                   u = -speed grad phi / |grad phi| (same paths, same critical points, same
//                   stable manifolds as the gradient flow, at a constant speed; u = 0 where
//                   grad phi = 0); 0: the plain gradient flow u = -grad phi of the paper.
//                   Default 1 m/s because for kappa >= 10 |grad phi| is ~1e-3 1/m or less
//                   away from the obstacles, and the plain flow then needs hundreds of seconds
//                   where the other contenders need seconds (Rimon and Koditschek prescribe no
//                   speed: any positive rescaling of -grad phi has the same paths).
// Either way the plant's speed bound (the map's vehicle) saturates u, as for every contender.
struct NavigationFunctionParameters {
  double kappa = 10.0;
  double speed = 1.0;
  // Throws std::invalid_argument("kappa: must be > 0 (got -1)") etc., naming the field.
  void validate() const;
};

// The workspace ball of a 3-D map: inscribed in its bounds (not shrunk by the vehicle).
SphereBall workspaceBall(const EnvironmentSpec& env);

// The reason the navigation function does not apply to env, nullopt when it does: no workspace
// disk (2-D; a 3-D map's workspace is the ball inscribed in its bounds); an obstacle that is not a
// circle (sphere); two balls (grown by the vehicle radius) that overlap or touch, or one that
// touches or crosses the workspace boundary (shrunk by the vehicle radius); the target not strictly
// inside the free space.
std::optional<std::string> navigationFunctionApplies(const EnvironmentSpec& env);

// phi on env's sphere world (throws std::invalid_argument with the reason when it does not apply).
std::shared_ptr<const NavigationFunction> makeNavigationFunctionPotential(
    const EnvironmentSpec& env, double kappa);

// The contender: a GradientController (name "navigation-function"): with speed 0 the plain flow
// on phi; with speed > 0 the normalised flow on psi (NavigationFunctionShape: grad psi is a
// positive multiple of grad phi, so the same direction field, but it does not underflow where
// phi = 1 to double precision, as grad phi does for large kappa); its lyapunov() is then psi,
// whose critical points are phi's. It escapes straight back into the free space should a noisy
// measurement fall outside it. Throws std::invalid_argument for bad parameters or a map it does not
// apply to.
std::shared_ptr<const Controller> makeNavigationFunction(const EnvironmentSpec& env,
                                                         const NavigationFunctionParameters& p);

}  // namespace hb
