#include "construction/blocking_blade.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "environments/obstacle_field.hpp"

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

namespace {

struct AllBut {
  int anchor;
};

bool includeAllBut(int index, const void* context) {
  return index != static_cast<const AllBut*>(context)->anchor;
}

}  // namespace

ObstacleSpec clippedAtObstacles(const ObstacleSpec& blade, const Point2& apex,
                                const ObstacleField& obstacles, int anchor, double depth) {
  const Point2 d(std::cos(blade.angle), std::sin(blade.angle));
  const double length = 2 * blade.halfExtents.x();
  const AllBut context{anchor};
  const ObstacleFilter others{includeAllBut, &context};
  const double minStep = 0.25 * depth;
  double t = 0;
  for (int i = 0; i < 100000 && t < length; ++i) {
    const double c = obstacles.planarQuery(apex + t * d, others).distance;
    if (c <= 0) {  // inside the first obstacle met: end `depth` further in
      ObstacleSpec s = blade;
      const double l = std::min(length, t + depth);
      s.halfExtents.x() = 0.5 * l;
      s.center = apex + 0.5 * l * d;
      return s;
    }
    t += std::max(c, minStep);
  }
  return blade;
}

}  // namespace hb
