#include "controllers/avoidance_law.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace hb {
namespace {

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
// from the target, s* at the angle theta from the axis.
double endCosine(double L, double R, double theta) {
  const Eigen::Vector2d toTarget(L - R * std::cos(theta), -R * std::sin(theta));
  const Eigen::Vector2d s(std::cos(theta), std::sin(theta));
  return toTarget.dot(s) / toTarget.norm();
}

Vec zeroState(const Vec& y) {
  return Vec::Zero(y.size());  // ClosedLoop fills x+
}

}  // namespace

// J n, J the rotation by +90 degrees.
Eigen::Vector2d rotate90(const Eigen::Vector3d& n) {
  return Eigen::Vector2d(-n[1], n[0]);
}

void PlanarAvoidance::velocity(const Vec& y, const AvoidanceGeometry& g, int a, Vec& u) const {
  const Eigen::Vector2d e = Eigen::Vector2d(y[0], y[1]) - target_;
  const double s = a == kFirst ? 1.0 : -1.0;
  u = s * gain_ * e.norm() * rotate90(g.normal);
}

double PlanarAvoidance::tangential(const Vec& y, const AvoidanceGeometry& g) const {
  if (g.obstacle < 0) return 0.0;
  const Eigen::Vector2d toTarget = target_ - Eigen::Vector2d(y[0], y[1]);
  const double r = toTarget.norm();
  return r > 0.0 ? toTarget.dot(rotate90(g.normal)) / r : 0.0;
}

void PlanarAvoidance::entryModes(const Vec& y, const AvoidanceGeometry& g,
                                 ModeCandidates& out) const {
  const double t = tangential(y, g);
  const Vec x = zeroState(y);
  if (t >= 0.0) out.add(x, kFirst, -t);
  if (t <= 0.0) out.add(x, kSecond, t);
}

SpatialAvoidance::SpatialAvoidance(const Vec& target, const std::vector<SphereBall>& obstacles,
                                   double gain, double auxiliaryAngle)
    : target_(target.head<3>()), gain_(gain) {
  const double t = std::tan(radians(auxiliaryAngle));
  for (const SphereBall& o : obstacles) {
    const Eigen::Vector3d axis = target_ - o.center.head<3>();
    const double L = axis.norm();
    const Eigen::Vector3d side = L > 0 ? orthogonal(axis / L) : Eigen::Vector3d::UnitY();
    const double offset = L * t;
    for (const double s : {1.0, -1.0}) auxiliary_.push_back(target_ + s * offset * side);
  }
}

void SpatialAvoidance::velocity(const Vec& y, const AvoidanceGeometry& g, int a, Vec& u) const {
  const Eigen::Vector3d d = auxiliary(g.obstacle, a) - y.head<3>();
  u = gain_ * (d - g.normal.dot(d) * g.normal);  // k pi(n) (p_a - y)
}

void SpatialAvoidance::entryModes(const Vec& y, const AvoidanceGeometry& g,
                                  ModeCandidates& out) const {
  const Vec x = zeroState(y);
  if (g.obstacle < 0) {  // no obstacle near: D_0 is empty here, keep a valid answer
    out.add(x, kFirst, 0.0);
    return;
  }
  Vec u;
  for (const int a : {kFirst, kSecond}) {
    velocity(y, g, a, u);
    const double decrease = u.head<3>().dot(target_ - y.head<3>());
    if (decrease >= 0) out.add(x, a, -decrease);
  }
  if (out.size() == 0) out.add(x, kFirst, 0.0);  // rounding only: the sum is >= 0
}

std::optional<std::string> SpatialAvoidance::refusal(const std::string& name, double L, double rho,
                                                     double activationDistance, double exitCosine,
                                                     double auxiliaryAngle) {
  const double theta = radians(auxiliaryAngle);
  for (int j = 0; j <= 8; ++j) {
    const double c = endCosine(L, rho + activationDistance * j / 8.0, theta);
    if (!(c > exitCosine)) {
      std::ostringstream why;
      why << "auxiliary_angle: around obstacle '" << name
          << "' the avoidance flow ends where cos b = " << c << ", not above exit_cosine "
          << exitCosine << " (lower auxiliary_angle or exit_cosine)";
      return why.str();
    }
  }
  return std::nullopt;
}

}  // namespace hb
