// ObstaclePiece: one obstacle of a map as the reactive baselines query it, in any dimension
// n = field->dimension() (2 for a planar map, 3 for a 3-D one): its own clearance field (the
// vehicle's signed distance from this obstacle alone, a DistanceField; FCL in the contenders,
// closed forms in tests) and two cheap shapes holding the obstacle (not grown by the vehicle):
// an axis-aligned box [lo, hi] and a ball B(centre, radius). Both give lower bounds of the
// clearance without a query: clearance(x) >= dist(x, box) - r_v and >= |x - centre| - radius -
// r_v, so a controller skips far obstacles (fartherThan) or bounds their gradient direction (the
// cone from the ball to x, CbfQpController) at the cost of a box test or a square root. Metres,
// world frame.
#pragma once

#include <memory>

#include "core/vec.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

struct ObstaclePiece {
  std::shared_ptr<const DistanceField> field;
  Vec lo, hi;           // a box holding the obstacle
  Vec centre;           // the centre of a ball holding the obstacle
  double radius = 0.0;  // its radius
  double vehicleRadius = 0.0;

  int dimension() const { return static_cast<int>(centre.size()); }
  // True only where clearance(x) > rho for certain: x outside the box grown by rho + r_v, or
  // |x - centre| - radius - r_v > rho. Where it is false the obstacle may be nearer. Inline and
  // of fixed size: the per-step kernels call it once per obstacle.
  template <int N>
  bool fartherThan(const Eigen::Matrix<double, N, 1>& x, double rho) const {
    const double grow = rho + vehicleRadius;
    for (int i = 0; i < N; ++i)
      if (x[i] < lo[i] - grow || x[i] > hi[i] + grow) return true;
    return (x - centre.head<N>()).norm() - radius - vehicleRadius > rho;
  }
};

// The piece of one obstacle with the given field (which must answer for that obstacle alone,
// grown by vehicleRadius). The shapes are enlarged by 1e-12 relative against rounding.
//   2-D ball: circle exact; box centre and half-diagonal; polygon the vertices' mean and the
//   farthest vertex from it. 3-D ball: sphere exact; box the half-diagonal; cylinder
//   sqrt(r^2 + (l/2)^2); capsule r + l/2; mesh the farthest vertex from the pose's centre.
//   2-D box: the circle's, rotated box's or polygon's exact bounding box; 3-D box: the cube
//   holding the ball.
ObstaclePiece obstaclePiece(const ObstacleSpec& o, double vehicleRadius,
                            std::shared_ptr<const DistanceField> field);
ObstaclePiece obstaclePiece(const SolidSpec& o, double vehicleRadius,
                            std::shared_ptr<const DistanceField> field);

}  // namespace hb
