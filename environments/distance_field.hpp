// DistanceField: the signed clearance of the vehicle from a set in the plane (the obstacles, or
// the complement of a region O_q), with the nearest point of the set and the gradient.
//
// distance > 0 in free space, <= 0 when the vehicle touches or overlaps the set (then its
// magnitude is the penetration depth of the centre point); gradient is the unit gradient of
// the signed distance, wherever it exists (at points equidistant from two parts of the set it
// is one side's gradient: the minimum of distances has a kink there). Metres, world frame.
#pragma once

#include <Eigen/Core>

namespace hb {

struct Clearance {
  double distance = 0.0;
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  int obstacle = -1;  // index of the nearest part, -1 when the set is empty
};

class DistanceField {
 public:
  virtual ~DistanceField() = default;
  virtual Clearance clearance(const Eigen::Vector2d& x) const = 0;
};

}  // namespace hb
