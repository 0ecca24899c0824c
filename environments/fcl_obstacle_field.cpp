#include "environments/fcl_obstacle_field.hpp"

#include "environments/obstacle_distance_field.hpp"
#include "environments/obstacle_field3d.hpp"

namespace hb {

std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env) {
  if (env.dimension() == 3) return std::make_shared<ObstacleField3d>(env.solids, env.vehicleRadius);
  return std::make_shared<ObstacleDistanceField>(ObstacleField(env.obstacles, env.vehicleRadius));
}

}  // namespace hb
