#include "controllers/obstacle_piece.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace hb {
namespace {

constexpr double kEnlarge = 1.0 + 1e-12;  // rounding of means, norms and rotations

// A disk B(centre, radius) holding the planar obstacle.
void boundingDisk(const ObstacleSpec& o, Point2& centre, double& radius) {
  switch (o.kind) {
    case ObstacleKind::kCircle:
      centre = o.center;
      radius = o.radius;
      return;
    case ObstacleKind::kBox:
      centre = o.center;
      radius = o.halfExtents.norm();
      return;
    case ObstacleKind::kPolygon: {
      centre = Point2::Zero();
      for (const Point2& v : o.vertices) centre += v;
      if (!o.vertices.empty()) centre /= static_cast<double>(o.vertices.size());
      radius = 0.0;
      for (const Point2& v : o.vertices) radius = std::max(radius, (v - centre).norm());
      return;
    }
  }
}

// The planar obstacle's axis-aligned bounding box.
void boundingBox(const ObstacleSpec& o, Point2& lo, Point2& hi) {
  if (o.kind == ObstacleKind::kCircle) {
    lo = o.center.array() - o.radius;
    hi = o.center.array() + o.radius;
    return;
  }
  std::vector<Point2> pts = o.vertices;
  if (o.kind == ObstacleKind::kBox) {
    const Eigen::Rotation2Dd r(o.angle);
    pts.clear();
    for (const Point2& s : {Point2(1, 1), Point2(-1, 1), Point2(-1, -1), Point2(1, -1)})
      pts.push_back(o.center + r * s.cwiseProduct(o.halfExtents));
  }
  lo = hi = pts.front();
  for (const Point2& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

void requireField(const std::shared_ptr<const DistanceField>& field, int n) {
  if (!field) throw std::invalid_argument("ObstaclePiece: no field");
  if (field->dimension() != n) throw std::invalid_argument("ObstaclePiece: field dimension");
}

}  // namespace

// The box test first: it needs no square root and is the tighter one for long boxes and
// polygons; `lo - (rho + r_v)` is formed as the planar potential field always formed it.
ObstaclePiece obstaclePiece(const ObstacleSpec& o, double vehicleRadius,
                            std::shared_ptr<const DistanceField> field) {
  requireField(field, 2);
  ObstaclePiece p;
  p.field = std::move(field);
  Point2 centre, lo, hi;
  boundingDisk(o, centre, p.radius);
  p.radius *= kEnlarge;
  boundingBox(o, lo, hi);
  p.centre = Vec(centre);
  p.lo = Vec(lo);
  p.hi = Vec(hi);
  p.vehicleRadius = vehicleRadius;
  return p;
}

ObstaclePiece obstaclePiece(const SolidSpec& o, double vehicleRadius,
                            std::shared_ptr<const DistanceField> field) {
  requireField(field, 3);
  ObstaclePiece p;
  p.field = std::move(field);
  p.radius = boundingRadius(o) * kEnlarge;
  p.centre = Vec(o.center);
  p.lo = p.centre.array() - p.radius;
  p.hi = p.centre.array() + p.radius;
  p.vehicleRadius = vehicleRadius;
  return p;
}

}  // namespace hb
