// DistanceField3d: the signed clearance of a ball-shaped vehicle from a set in R^3 (the
// obstacles of a 3-D map, or the complement of a region O_q), with the nearest point of the set
// and the gradient: the 3-D counterpart of DistanceField (environments/distance_field.hpp).
//
// distance > 0 in free space, <= 0 when the vehicle touches or overlaps the set (then its
// magnitude is the penetration depth of the centre); gradient is the unit gradient of the signed
// distance where it exists (one side's where two parts are equally near). Metres, world frame.
#pragma once

#include <Eigen/Core>

namespace hb {

struct Clearance3d {
  double distance = 0.0;
  Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  int obstacle = -1;  // index of the nearest part, -1 when the set is empty
};

class DistanceField3d {
 public:
  virtual ~DistanceField3d() = default;
  virtual Clearance3d clearance(const Eigen::Vector3d& x) const = 0;
};

}  // namespace hb
