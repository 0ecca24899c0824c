// ObstacleDistanceField: an ObstacleField (FCL) seen through the DistanceField interface that
// barrier functions and hazard sets use.
#pragma once

#include "environments/distance_field.hpp"
#include "environments/obstacle_distance.hpp"

namespace hb {

class ObstacleDistanceField final : public DistanceField {
 public:
  explicit ObstacleDistanceField(ObstacleField field) : field_(std::move(field)) {}
  int dimension() const override { return 2; }
  Clearance clearance(const Vec& x) const override {
    const ClearanceQuery q = field_.query(Point2(x[0], x[1]));
    return Clearance{q.distance, q.nearest, q.gradient, q.obstacle};
  }
  // Through ObstacleField's cut-off broadphase query.
  Clearance clearanceBelow(const Vec& x, double cutoff) const override {
    const ClearanceQuery q = field_.query(Point2(x[0], x[1]), ObstacleFilter{}, cutoff);
    return Clearance{q.distance, q.nearest, q.gradient, q.obstacle};
  }
  const ObstacleField& field() const { return field_; }

 private:
  ObstacleField field_;
};

}  // namespace hb
