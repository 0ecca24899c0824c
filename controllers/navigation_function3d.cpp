#include "controllers/navigation_function3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "controllers/gradient_controller.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double logAddExp(double a, double b) {
  const double hi = std::max(a, b), lo = std::min(a, b);
  if (hi == -kInf) return -kInf;
  return hi + std::log1p(std::exp(lo - hi));
}

Eigen::Vector3d at(const Vec& q) {
  return Eigen::Vector3d(q[0], q[1], q[2]);
}

void put(const Eigen::Vector3d& v, Vec& g) {
  g.resize(3);
  g << v.x(), v.y(), v.z();
}

}  // namespace

NavigationFunction3d::NavigationFunction3d(const Eigen::Vector3d& target,
                                           const SphereBall& workspace,
                                           std::vector<SphereBall> obstacles, double kappa)
    : target_(target), workspace_(workspace), obstacles_(std::move(obstacles)), kappa_(kappa) {
  if (!(kappa_ > 0) || !std::isfinite(kappa_)) {
    std::ostringstream m;
    m << "kappa: must be > 0 (got " << kappa_ << ")";
    throw std::invalid_argument(m.str());
  }
  if (!(workspace_.radius > 0)) throw std::invalid_argument("workspace radius must be > 0");
  for (const SphereBall& o : obstacles_)
    if (!(o.radius > 0)) throw std::invalid_argument("obstacle radius must be > 0");
}

bool NavigationFunction3d::logBeta(const Eigen::Vector3d& p, double& lnBeta,
                                   Eigen::Vector3d* gradOverBeta) const {
  const Eigen::Vector3d d0 = p - workspace_.center;
  const double n0 = d0.norm();
  const double b0 = (workspace_.radius - n0) * (workspace_.radius + n0);
  if (!(b0 > 0)) return false;
  double product = b0, sumLog = 0.0;
  if (gradOverBeta) *gradOverBeta = -2.0 * d0 / b0;
  for (const SphereBall& o : obstacles_) {
    const Eigen::Vector3d di = p - o.center;
    const double ni = di.norm();
    const double bi = (ni - o.radius) * (ni + o.radius);  // relative accuracy near the boundary
    if (!(bi > 0)) return false;
    if (bi > 1e-100 && bi < 1e100 && product > 1e-100 && product < 1e100) {
      product *= bi;
    } else {
      sumLog += std::log(product) + std::log(bi);
      product = 1.0;
    }
    if (gradOverBeta) *gradOverBeta += 2.0 * di / bi;
  }
  lnBeta = sumLog + std::log(product);
  return true;
}

double NavigationFunction3d::value(const Vec& q) const {
  const Eigen::Vector3d p = at(q);
  double lnBeta = 0.0;
  if (!logBeta(p, lnBeta, nullptr)) return kInf;
  const double lnGamma = std::log((p - target_).squaredNorm());
  return std::exp(std::min(0.0, lnGamma - logAddExp(kappa_ * lnGamma, lnBeta) / kappa_));
}

void NavigationFunction3d::gradient(const Vec& q, Vec& g) const {
  valueAndGradient(q, g);
}

double NavigationFunction3d::valueAndGradient(const Vec& q, Vec& g) const {
  const Eigen::Vector3d p = at(q);
  double lnBeta = 0.0;
  Eigen::Vector3d gb;
  if (!logBeta(p, lnBeta, &gb)) return kInf;
  const Eigen::Vector3d e = p - target_;
  const double lnGamma = std::log(e.squaredNorm());
  const double L = logAddExp(kappa_ * lnGamma, lnBeta);
  const double phi = std::exp(std::min(0.0, lnGamma - L / kappa_));
  const double oneMinusW = std::exp(lnBeta - L);
  put(oneMinusW * (2.0 * std::exp(-L / kappa_) * e - (phi / kappa_) * gb), g);
  return phi;
}

double NavigationFunction3d::domainClearance(const Vec& q) const {
  const Eigen::Vector3d p = at(q);
  double c = workspace_.radius - (p - workspace_.center).norm();
  for (const SphereBall& o : obstacles_) c = std::min(c, (p - o.center).norm() - o.radius);
  return c;
}

Eigen::Vector3d NavigationFunction3d::escapeDirection(const Vec& q) const {
  const Eigen::Vector3d p = at(q);
  Eigen::Vector3d dir = workspace_.center - p;
  double worst = workspace_.radius - dir.norm();
  for (const SphereBall& o : obstacles_) {
    const double c = (p - o.center).norm() - o.radius;
    if (c < worst) {
      worst = c;
      dir = p - o.center;
    }
  }
  const double n = dir.norm();
  return n > 0 ? Eigen::Vector3d(dir / n) : Eigen::Vector3d::UnitX();
}

NavigationFunctionShape3d::NavigationFunctionShape3d(
    std::shared_ptr<const NavigationFunction3d> phi)
    : phi_(std::move(phi)) {
  if (!phi_) throw std::invalid_argument("NavigationFunctionShape3d: no navigation function");
}

double NavigationFunctionShape3d::value(const Vec& q) const {
  Vec g(3);
  return valueAndGradient(q, g);
}

void NavigationFunctionShape3d::gradient(const Vec& q, Vec& g) const {
  valueAndGradient(q, g);
}

double NavigationFunctionShape3d::valueAndGradient(const Vec& q, Vec& g) const {
  const Eigen::Vector3d p = at(q);
  double lnBeta = 0.0;
  Eigen::Vector3d gb;
  if (!phi_->logBeta(p, lnBeta, &gb)) return kInf;
  const Eigen::Vector3d e = p - phi_->target();
  const double k = phi_->kappa();
  const double scale = std::exp(-lnBeta / k);
  const double psi = e.squaredNorm() * scale;
  put(2.0 * scale * e - (psi / k) * gb, g);
  return psi;
}

SphereBall workspaceBall3d(const EnvironmentSpec3d& env) {
  return {0.5 * (env.boundsLo + env.boundsHi), 0.5 * (env.boundsHi - env.boundsLo).minCoeff()};
}

std::optional<std::string> navigationFunction3dApplies(const EnvironmentSpec3d& env) {
  const double rv = env.vehicleRadius;
  SphereBall ws = workspaceBall3d(env);
  ws.radius -= rv;
  if (!(ws.radius > 0))
    return "not a sphere world: the vehicle does not fit in the ball inscribed in the bounds";
  std::vector<SphereBall> balls;
  for (const ObstacleSpec3d& o : env.obstacles) {
    if (o.kind != ObstacleKind3d::kSphere)
      return "not a sphere world: obstacle '" + o.name + "' is not a sphere";
    balls.push_back({o.center, o.radius + rv});
  }
  for (std::size_t i = 0; i < balls.size(); ++i) {
    if ((balls[i].center - ws.center).norm() + balls[i].radius >= ws.radius)
      return "not a sphere world: obstacle '" + env.obstacles[i].name +
             "' (grown by the vehicle radius) touches or leaves the workspace ball inscribed in "
             "the bounds";
    for (std::size_t k = i + 1; k < balls.size(); ++k)
      if ((balls[i].center - balls[k].center).norm() <= balls[i].radius + balls[k].radius)
        return "not a sphere world: obstacles '" + env.obstacles[i].name + "' and '" +
               env.obstacles[k].name + "' (grown by the vehicle radius) overlap or touch";
  }
  const NavigationFunction3d phi(env.target, ws, balls, 1.0);
  Vec t(3);
  t << env.target.x(), env.target.y(), env.target.z();
  if (!(phi.domainClearance(t) > 0))
    return "the target is not in the sphere world's free space (inside an obstacle, on a "
           "boundary or outside the workspace ball inscribed in the bounds)";
  return std::nullopt;
}

std::shared_ptr<const NavigationFunction3d> makeNavigationFunction3dPotential(
    const EnvironmentSpec3d& env, double kappa) {
  if (const auto why = navigationFunction3dApplies(env)) throw std::invalid_argument(*why);
  SphereBall ws = workspaceBall3d(env);
  ws.radius -= env.vehicleRadius;
  std::vector<SphereBall> balls;
  for (const ObstacleSpec3d& o : env.obstacles)
    balls.push_back({o.center, o.radius + env.vehicleRadius});
  return std::make_shared<const NavigationFunction3d>(env.target, ws, std::move(balls), kappa);
}

std::shared_ptr<const Controller> makeNavigationFunction3d(const EnvironmentSpec3d& env,
                                                           const NavigationFunctionParameters& p) {
  p.validate();
  auto phi = makeNavigationFunction3dPotential(env, p.kappa);
  auto escape = [phi](const Vec& y, Vec& d) { put(phi->escapeDirection(y), d); };
  if (p.speed == 0)
    return std::make_shared<GradientController>("navigation-function", phi, 0.0, escape);
  return std::make_shared<GradientController>(
      "navigation-function", std::make_shared<const NavigationFunctionShape3d>(phi), p.speed,
      escape, true);
}

}  // namespace hb
