#include "controllers/avoidance_hybrid_controller3d.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t nextSerial() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

struct GeometrySlot3d {
  std::uint64_t serial = 0;  // 0: empty
  std::uint64_t y[3] = {0, 0, 0};
  AvoidanceHybridController3d::Geometry g{};
};

// A unit vector orthogonal to w: w x e_k for the coordinate axis least aligned with w.
Eigen::Vector3d orthogonal(const Eigen::Vector3d& w) {
  Eigen::Index k = 0;
  w.cwiseAbs().minCoeff(&k);
  return w.cross(Eigen::Vector3d::Unit(k)).normalized();
}

double radians(double degrees) {
  return degrees * M_PI / 180.0;
}

// cos b at the end point y* = c + R s* of the avoidance flow about a sphere whose centre is L
// from the target, s* at the angle theta from the axis (see the header).
double endCosine(double L, double R, double theta) {
  const Eigen::Vector2d toTarget(L - R * std::cos(theta), -R * std::sin(theta));
  const Eigen::Vector2d s(std::cos(theta), std::sin(theta));
  return toTarget.dot(s) / toTarget.norm();
}

}  // namespace

void validate(const AvoidanceHybrid3dParameters& p) {
  validate(p.base);
  if (!(std::isfinite(p.auxiliaryAngle) && p.auxiliaryAngle > 0 && p.auxiliaryAngle < 90))
    throw std::invalid_argument("auxiliary_angle: must be in (0, 90) degrees (allowed (0, 90))");
}

AvoidanceHybridController3d::AvoidanceHybridController3d(
    std::shared_ptr<const DistanceField> field, std::vector<ObstacleSpec3d> obstacles,
    double vehicleRadius, const Eigen::Vector3d& target, AvoidanceHybrid3dParameters p)
    : serial_(nextSerial()),
      field_(std::move(field)),
      obstacles_(std::move(obstacles)),
      vehicleRadius_(vehicleRadius),
      target_(target),
      p_(p) {
  validate(p_);
  if (!field_) throw std::invalid_argument("AvoidanceHybridController3d: no obstacle field");
  const double t = std::tan(radians(p_.auxiliaryAngle));
  for (const ObstacleSpec3d& o : obstacles_) {
    const Eigen::Vector3d axis = target_ - o.center;
    const double L = axis.norm();
    side_.push_back(L > 0 ? orthogonal(axis / L) : Eigen::Vector3d::UnitY());
    offset_.push_back(L * t);
  }
}

Eigen::Vector3d AvoidanceHybridController3d::auxiliaryPoint(int i, int a) const {
  const auto k = static_cast<std::size_t>(i);
  return target_ + (a == kAvoidPlus ? 1.0 : -1.0) * offset_[k] * side_[k];
}

AvoidanceHybridController3d::Geometry AvoidanceHybridController3d::geometry(
    const Eigen::Vector3d& y) const {
  const double far = 2.0 * p_.base.releaseDistance;
  Geometry g{far, Eigen::Vector3d::Zero(), 1.0, -1};
  const Clearance c = field_->clearance(y);
  const bool near = c.obstacle >= 0 && c.obstacle < static_cast<int>(obstacles_.size()) &&
                    c.distance < far && c.gradient.allFinite() && c.gradient.squaredNorm() > 0;
  if (!near) return g;
  g.clearance = c.distance;
  g.normal = c.gradient.normalized();
  g.obstacle = c.obstacle;
  const Eigen::Vector3d toTarget = target_ - y;
  const double r = toTarget.norm();
  if (r > 0) g.cosAngle = std::clamp(toTarget.dot(g.normal) / r, -1.0, 1.0);
  return g;
}

const AvoidanceHybridController3d::Geometry& AvoidanceHybridController3d::cachedGeometry(
    const Vec& y) const {
  static thread_local GeometrySlot3d slot;
  const std::uint64_t b[3] = {std::bit_cast<std::uint64_t>(y[0]),
                              std::bit_cast<std::uint64_t>(y[1]),
                              std::bit_cast<std::uint64_t>(y[2])};
  if (slot.serial != serial_ || slot.y[0] != b[0] || slot.y[1] != b[1] || slot.y[2] != b[2]) {
    slot.serial = 0;
    slot.g = geometry(Eigen::Vector3d(y[0], y[1], y[2]));
    std::copy(b, b + 3, slot.y);
    slot.serial = serial_;
  }
  return slot.g;
}

Eigen::Vector3d AvoidanceHybridController3d::avoidance(const Eigen::Vector3d& y, const Geometry& g,
                                                       int a) const {
  const Eigen::Vector3d d = auxiliaryPoint(g.obstacle, a) - y;
  return p_.base.gain * (d - g.normal.dot(d) * g.normal);  // k pi(n) (p_a - y)
}

void AvoidanceHybridController3d::control(const Vec& y, int q, Vec& u) const {
  const Eigen::Vector3d p(y[0], y[1], y[2]);
  const Geometry& g = cachedGeometry(y);
  Eigen::Vector3d v;
  if (g.clearance < 0.0)
    v = p_.base.escapeSpeed * g.normal;
  else if (q == kStabilize || g.obstacle < 0)
    v = -p_.base.gain * (p - target_);
  else
    v = avoidance(p, g, q);
  u.resize(3);
  u << v.x(), v.y(), v.z();
}

double AvoidanceHybridController3d::flowSetValue(const Vec& y, int q) const {
  const Geometry& g = cachedGeometry(y);
  const double s = p_.base.activationDistance;
  if (q == kStabilize) return std::min(s - g.clearance, -s * g.cosAngle);
  return std::max(g.clearance - p_.base.releaseDistance, s * (g.cosAngle - p_.base.exitCosine));
}

double AvoidanceHybridController3d::jumpSetValue(const Vec& y, int q) const {
  const Geometry& g = cachedGeometry(y);
  const double s = p_.base.activationDistance;
  if (q == kStabilize) return std::max(g.clearance - s, s * g.cosAngle);
  return std::min(p_.base.releaseDistance - g.clearance, s * (p_.base.exitCosine - g.cosAngle));
}

void AvoidanceHybridController3d::jumpModes(const Vec& y, int q, ModeCandidates& out) const {
  out.clear();
  Vec x(3);
  x.setZero();  // ClosedLoop fills x+
  if (q != kStabilize) {
    out.add(x, kStabilize, 0.0);
    return;
  }
  const Geometry& g = cachedGeometry(y);
  if (g.obstacle < 0) {  // no obstacle near: D_0 is empty here, keep a valid answer
    out.add(x, kAvoidPlus, 0.0);
    return;
  }
  const Eigen::Vector3d p(y[0], y[1], y[2]);
  for (const int a : {kAvoidPlus, kAvoidMinus}) {
    const double decrease = avoidance(p, g, a).dot(target_ - p);
    if (decrease >= 0) out.add(x, a, -decrease);
  }
  if (out.size() == 0) out.add(x, kAvoidPlus, 0.0);  // rounding only: the sum is >= 0
}

double AvoidanceHybridController3d::jumpMargin() const {
  double m = kInf;
  for (const ObstacleSpec3d& o : obstacles_) {
    const double L = (target_ - o.center).norm();
    m = std::min(m, hb::jumpMargin(Point2(L, 0), Point2(0, 0), o.radius + vehicleRadius_, p_.base));
  }
  return m;
}

std::optional<std::string> avoidanceHybrid3dApplies(const EnvironmentSpec3d& env,
                                                    const AvoidanceHybrid3dParameters& p) {
  validate(p);
  const double rv = env.vehicleRadius, dh = p.base.releaseDistance, ds = p.base.activationDistance;
  const double theta = radians(p.auxiliaryAngle);
  std::ostringstream why;
  for (const ObstacleSpec3d& o : env.obstacles)
    if (o.kind != ObstacleKind3d::kSphere) {
      why << "obstacle '" << o.name << "' is not a sphere: the design's sets and guarantees are "
          << "for balls (ellipsoids in the journal version)";
      return why.str();
    }
  for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
    const ObstacleSpec3d& a = env.obstacles[i];
    const double rho = a.radius + rv, L = (env.target - a.center).norm();
    if (!(L - rho > dh)) {
      why << "the target is " << L - rho << " m from obstacle '" << a.name
          << "', not more than release_distance " << dh;
      return why.str();
    }
    const double R = rho + dh;
    if (((a.center.array() - R) < env.boundsLo.array()).any() ||
        ((a.center.array() + R) > env.boundsHi.array()).any()) {
      why << "the avoidance shell of obstacle '" << a.name
          << "' (radius + vehicle radius + release_distance) leaves the bounds";
      return why.str();
    }
    for (int j = 0; j <= 8; ++j) {
      const double c = endCosine(L, rho + ds * j / 8.0, theta);
      if (!(c > p.base.exitCosine)) {
        why << "auxiliary_angle: around obstacle '" << a.name
            << "' the avoidance flow ends where cos b = " << c << ", not above exit_cosine "
            << p.base.exitCosine << " (lower auxiliary_angle or exit_cosine)";
        return why.str();
      }
    }
    for (std::size_t k = i + 1; k < env.obstacles.size(); ++k) {
      const ObstacleSpec3d& b = env.obstacles[k];
      const double gap = (a.center - b.center).norm() - a.radius - b.radius - 2 * rv;
      if (!(gap > 2 * dh)) {
        why << "obstacles '" << a.name << "' and '" << b.name << "' are " << gap
            << " m apart, not more than 2 release_distance = " << 2 * dh
            << " (the avoidance shells must be disjoint)";
        return why.str();
      }
    }
  }
  return std::nullopt;
}

std::shared_ptr<const Controller> makeAvoidanceHybrid3d(
    const EnvironmentSpec3d& env, std::shared_ptr<const DistanceField> field,
    const AvoidanceHybrid3dParameters& p) {
  if (auto reason = avoidanceHybrid3dApplies(env, p)) throw std::invalid_argument(*reason);
  return std::make_shared<AvoidanceHybridController3d>(std::move(field), env.obstacles,
                                                       env.vehicleRadius, env.target, p);
}

}  // namespace hb
