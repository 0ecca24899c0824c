// NavigationFunction3d: Rimon and Koditschek's navigation function on a 3-D sphere world
// (Koditschek and Rimon, "Robot navigation functions on manifolds with boundary", Adv. Appl.
// Math. 11, 1990; Rimon and Koditschek, "Exact robot navigation using artificial potential
// functions", IEEE T-RA 8(5), 1992: the construction is for sphere worlds in E^n), the 3-D
// counterpart of controllers/navigation_function.hpp with the same log-domain numerics:
//   gamma = |q - q_d|^2, beta_0 = r_0^2 - |q - q_0|^2, beta_i = |q - q_i|^2 - r_i^2,
//   beta = prod beta_i, phi = gamma / (gamma^kappa + beta)^(1/kappa) in [0, 1),
// 0 at the target, 1 on the free space's boundary, +inf outside it. The vehicle radius shrinks
// r_0 and grows r_i.
//
// The workspace ball of a 3-D map: EnvironmentSpec3d has box bounds, not a ball, so the sphere
// world's outer boundary is the ball inscribed in the bounds (centre the box's centre, radius its
// least half-extent). navigationFunction3dApplies refuses maps whose obstacles are not spheres,
// whose grown spheres overlap, touch or leave that ball, or whose target is not in its free
// space; starts between the ball and the box corners are outside phi's domain (the controller
// escapes towards the ball's centre there, as the 2-D one does outside its disk).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/lyapunov_function.hpp"
#include "controllers/navigation_function.hpp"  // NavigationFunctionParameters (same keys)
#include "core/closed_loop.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

struct SphereBall {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

class NavigationFunction3d final : public LyapunovFunction {
 public:
  // Throws std::invalid_argument for kappa not finite and > 0, or a radius not > 0.
  NavigationFunction3d(const Eigen::Vector3d& target, const SphereBall& workspace,
                       std::vector<SphereBall> obstacles, double kappa);
  double value(const Vec& q) const override;
  void gradient(const Vec& q, Vec& g) const override;
  double valueAndGradient(const Vec& q, Vec& g) const override;
  double domainClearance(const Vec& q) const override;  // to the nearest boundary (< 0 outside)
  Eigen::Vector3d escapeDirection(const Vec& q) const;  // back into the free space
  // ln beta and sum_i grad beta_i / beta_i at p; false outside the free space.
  bool logBeta(const Eigen::Vector3d& p, double& lnBeta, Eigen::Vector3d* gradOverBeta) const;
  double kappa() const { return kappa_; }
  const Eigen::Vector3d& target() const { return target_; }
  const SphereBall& workspace() const { return workspace_; }
  const std::vector<SphereBall>& obstacles() const { return obstacles_; }

 private:
  Eigen::Vector3d target_;
  SphereBall workspace_;
  std::vector<SphereBall> obstacles_;
  double kappa_;
};

// psi = gamma / beta^(1/kappa): phi's critical points with the same kinds, without phi's
// flatness (see NavigationFunctionShape); the normalised flow follows grad psi.
class NavigationFunctionShape3d final : public LyapunovFunction {
 public:
  explicit NavigationFunctionShape3d(std::shared_ptr<const NavigationFunction3d> phi);
  double value(const Vec& q) const override;
  void gradient(const Vec& q, Vec& g) const override;
  double valueAndGradient(const Vec& q, Vec& g) const override;
  double domainClearance(const Vec& q) const override { return phi_->domainClearance(q); }

 private:
  std::shared_ptr<const NavigationFunction3d> phi_;
};

// The workspace ball of a 3-D map: inscribed in its bounds.
SphereBall workspaceBall3d(const EnvironmentSpec3d& env);

// Why the navigation function does not apply to env (nullopt when it does); see the header.
std::optional<std::string> navigationFunction3dApplies(const EnvironmentSpec3d& env);

// phi on env's sphere world (throws std::invalid_argument with the reason where it does not
// apply).
std::shared_ptr<const NavigationFunction3d> makeNavigationFunction3dPotential(
    const EnvironmentSpec3d& env, double kappa);

// The contender: GradientController "navigation-function", plain flow on phi (speed 0) or the
// normalised flow u = -speed grad psi / |grad psi| (speed > 0), as in 2-D.
std::shared_ptr<const Controller> makeNavigationFunction3d(const EnvironmentSpec3d& env,
                                                           const NavigationFunctionParameters& p);

}  // namespace hb
