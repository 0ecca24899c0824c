// Independent closed forms of the planar signed clearance: the reference FCL's ObstacleField is
// checked against (tests) and measured beside (bench/micro/bench_obstacles.cpp). Circle: |x - c|
// - r; rotated box: the standard box SDF in the box's frame; polygon: the distance to its edges,
// negative inside by a winding number. Minus the field's vehicle radius. Metres, world frame.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "environments/obstacle_field.hpp"
#include "geometry/segment.hpp"

namespace hb::testing {

inline double closedCircle(const ObstacleSpec& s, const Point2& x) {
  return (x - s.center).norm() - s.radius;
}

inline double closedBox(const ObstacleSpec& s, const Point2& x) {
  const Point2 local = Eigen::Rotation2Dd(-s.angle) * (x - s.center);
  const Point2 q = local.cwiseAbs() - s.halfExtents;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

inline double closedPolygon(const ObstacleSpec& s, const Point2& x) {
  const std::vector<Point2>& v = s.vertices;
  double d = std::numeric_limits<double>::infinity();
  int winding = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % v.size()];
    if (a != b) d = std::min(d, pointSegmentDistance(x, a, b));
    const double side = (b.x() - a.x()) * (x.y() - a.y()) - (x.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= x.y()) {
      if (b.y() > x.y() && side > 0) ++winding;
    } else if (b.y() <= x.y() && side < 0) {
      --winding;
    }
  }
  return winding != 0 ? -d : d;
}

// The planar field's clearance at x from the closed forms of its obstacles, without FCL.
inline double closedForm(const ObstacleField& field, const Point2& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const ObstacleSpec& s : field.obstacles()) {
    switch (s.kind) {
      case ObstacleKind::kCircle:
        best = std::min(best, closedCircle(s, x));
        break;
      case ObstacleKind::kBox:
        best = std::min(best, closedBox(s, x));
        break;
      case ObstacleKind::kPolygon:
        best = std::min(best, closedPolygon(s, x));
        break;
    }
  }
  return best - field.vehicleRadius();
}

}  // namespace hb::testing
