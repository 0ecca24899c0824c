// SphereField3d: a closed-form DistanceField3d of a few balls (the clearance of a point is the
// least |x - c_i| - r_i), for the 3-D tests that must not depend on FCL's field: an independent
// reference for the ball's single-barrier saddle and a stand-in until ObstacleField3d is merged.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "environments/distance_field3d.hpp"

namespace hb::test {

struct Ball {
  Eigen::Vector3d center;
  double radius;
};

class SphereField3d final : public DistanceField3d {
 public:
  explicit SphereField3d(std::vector<Ball> balls) : balls_(std::move(balls)) {}
  Clearance3d clearance(const Eigen::Vector3d& x) const override {
    Clearance3d c;
    c.distance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(balls_.size()); ++i) {
      const Eigen::Vector3d r = x - balls_[i].center;
      const double d = r.norm() - balls_[i].radius;
      if (d < c.distance) {
        c.distance = d;
        c.gradient = r.norm() > 0 ? Eigen::Vector3d(r.normalized()) : Eigen::Vector3d::UnitX();
        c.nearest = balls_[i].center + balls_[i].radius * c.gradient;
        c.obstacle = i;
      }
    }
    return c;
  }

 private:
  std::vector<Ball> balls_;
};

}  // namespace hb::test
