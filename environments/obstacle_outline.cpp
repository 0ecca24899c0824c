#include "environments/obstacle_outline.hpp"

#include <Eigen/Geometry>

namespace hb {

std::vector<Point2> obstacleOutline(const ObstacleSpec& o) {
  if (o.kind == ObstacleKind::kPolygon) return o.vertices;
  if (o.kind == ObstacleKind::kCircle) return {};
  const Eigen::Rotation2Dd r(o.angle);
  std::vector<Point2> out;
  for (const Point2& s : {Point2(1, 1), Point2(-1, 1), Point2(-1, -1), Point2(1, -1)})
    out.push_back(o.center + r * s.cwiseProduct(o.halfExtents));
  return out;
}

}  // namespace hb
