#include "controllers/obstacle_pieces3d.hpp"

#include <algorithm>
#include <cmath>

namespace hb {

void boundingBall(const ObstacleSpec3d& o, Eigen::Vector3d& centre, double& radius) {
  centre = o.center;
  switch (o.kind) {
    case ObstacleKind3d::kSphere:
      radius = o.radius;
      break;
    case ObstacleKind3d::kBox:
      radius = o.halfExtents.norm();
      break;
    case ObstacleKind3d::kCylinder:
      radius = std::hypot(o.radius, 0.5 * o.length);
      break;
    case ObstacleKind3d::kCapsule:
      radius = o.radius + 0.5 * o.length;
      break;
    case ObstacleKind3d::kMesh:
      radius = 0.0;
      // Vertices are in the obstacle's frame: rotation keeps their distance from its origin.
      if (o.mesh)
        for (const Eigen::Vector3d& v : o.mesh->vertices) radius = std::max(radius, v.norm());
      break;
  }
  radius *= 1.0 + 1e-12;
}

}  // namespace hb
