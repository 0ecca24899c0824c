#include "environments/blocking_blade.hpp"

#include <cmath>
#include <stdexcept>

namespace hb {

std::array<ObstacleSpec, 2> blockingBlades(const std::string& name, int line, const Point2& apex,
                                           const Point2& b, double halfAngle, double length,
                                           double thickness) {
  if (!(halfAngle > 0) || halfAngle > M_PI / 4)
    throw std::invalid_argument("wedge_half_angle: must be in (0, 45] degrees");
  if (std::abs(b.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("blade: b must be a unit vector");
  if (!(length > 0) || !(thickness > 0))
    throw std::invalid_argument("blade: bad length or thickness");
  const Point2 n(b.y(), -b.x());  // left of the forward direction -b
  const double theta = M_PI / 2 - 2 * halfAngle;
  std::array<ObstacleSpec, 2> w;
  for (int q = 0; q < 2; ++q) {
    const Point2 side = q == 0 ? Point2(n) : Point2(-n);
    const Point2 d = std::cos(theta) * b + std::sin(theta) * side;
    ObstacleSpec& s = w[static_cast<std::size_t>(q)];
    s.name = name + "/blade" + std::to_string(q + 1);
    s.kind = ObstacleKind::kBox;
    s.line = line;
    s.center = apex + 0.5 * length * d;
    s.halfExtents = Point2(0.5 * length, 0.5 * thickness);
    s.angle = std::atan2(d.y(), d.x());
  }
  return w;
}

}  // namespace hb
