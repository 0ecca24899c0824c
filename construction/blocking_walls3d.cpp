#include "construction/blocking_walls3d.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace hb {

std::array<SolidSpec, 2> blockingWalls3d(const std::string& name, int line,
                                         const Eigen::Vector3d& edge, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& n, double halfAngle, double length,
                                         double halfWidth, double thickness) {
  if (std::abs(b.norm() - 1) > 1e-9 || std::abs(n.norm() - 1) > 1e-9 || std::abs(b.dot(n)) > 1e-9)
    throw std::invalid_argument("blocking walls: b and n must be orthonormal");
  if (!(halfAngle > 0 && halfAngle <= M_PI / 4))
    throw std::invalid_argument("wedge_half_angle: must be in (0, 45] degrees");
  if (!(length > 0) || !(halfWidth > 0) || !(thickness > 0))
    throw std::invalid_argument("blocking walls: sizes must be positive");
  const double theta = M_PI / 2 - 2 * halfAngle;
  const Eigen::Vector3d k = b.cross(n);
  std::array<SolidSpec, 2> out;
  for (int q = 0; q < 2; ++q) {
    const double side = q == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d t = std::cos(theta) * b + side * std::sin(theta) * n;
    Eigen::Matrix3d frame;  // local x along the wall, y along k, z its normal (right-handed)
    frame << t, k, t.cross(k);
    SolidSpec& w = out[static_cast<std::size_t>(q)];
    w.name = name + "/wall" + std::to_string(q + 1);
    w.kind = SolidKind::kBox;
    w.line = line;
    w.center = edge + 0.5 * length * t;
    w.rotation = Eigen::Quaterniond(frame).normalized();
    w.halfExtents = Eigen::Vector3d(0.5 * length, halfWidth, 0.5 * thickness);
  }
  return out;
}

double insideHalfWidth(const DistanceField& body, const Eigen::Vector3d& edge,
                       const Eigen::Vector3d& k, double maxHalfWidth, double depth) {
  auto deep = [&](double s) {
    return body.clearance(edge + s * k).distance <= -depth &&
           body.clearance(edge - s * k).distance <= -depth;
  };
  if (!deep(0.0)) return 0.0;
  if (deep(maxHalfWidth)) return maxHalfWidth;
  double lo = 0.0, hi = maxHalfWidth;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (deep(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace hb
