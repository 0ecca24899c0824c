// fclObstacleField: the clearance of the vehicle from every obstacle of a map, in the map's
// dimension, as a DistanceField: FCL's ObstacleField (behind ObstacleDistanceField) on a planar
// map, ObstacleField3d on a 3-D one, each with its cut-off broadphase query behind
// DistanceField::clearanceBelow. Metres, the map's world frame.
#pragma once

#include <memory>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env);

}  // namespace hb
