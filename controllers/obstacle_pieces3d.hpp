// ObstaclePiece3d: one obstacle of a 3-D map as the 3-D baselines query it - its own clearance
// field (the vehicle ball's signed distance from this obstacle alone, a DistanceField; FCL's
// ObstacleField3d of the one obstacle in the contenders, a closed form in tests) and a ball
// B(centre, radius) holding the obstacle grown by the vehicle radius, so that
// |x - centre| - radius <= clearance(x) (a lower bound that lets a controller skip far
// obstacles without a query). Metres, world frame.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "environments/distance_field.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

struct ObstaclePiece3d {
  std::shared_ptr<const DistanceField> field;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;  // of a ball holding the obstacle, plus the vehicle radius
};

// A ball (centre, radius) holding the obstacle (not grown by the vehicle): sphere exact; box the
// half-diagonal; cylinder sqrt(r^2 + (l/2)^2); capsule r + l/2; mesh the farthest vertex from
// the pose's centre. Slightly enlarged (1e-12 relative) against rounding.
void boundingBall(const ObstacleSpec3d& o, Eigen::Vector3d& centre, double& radius);

}  // namespace hb
