// buildMapFields3d over FCL's ObstacleField3d (environments/obstacle_field3d.hpp); the
// construction itself is buildMapFields3dWith (contenders/hybrid_construction3d.hpp).
#include "contenders/map_fields3d.hpp"

#include "contenders/hybrid_construction3d.hpp"
#include "environments/obstacle_field3d.hpp"

namespace hb {

MapFields3d buildMapFields3d(const EnvironmentSpec3d& env) {
  return buildMapFields3dWith(env, [](std::vector<ObstacleSpec3d> obstacles, double radius) {
    return std::make_shared<ObstacleField3d>(std::move(obstacles), radius);
  });
}

}  // namespace hb
