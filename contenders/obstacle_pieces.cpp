#include "contenders/fcl_pieces3d.hpp"

#include <memory>

#include "environments/obstacle_field3d.hpp"

namespace hb {

std::vector<ObstaclePiece3d> fclObstaclePieces3d(const EnvironmentSpec3d& env) {
  std::vector<ObstaclePiece3d> out;
  out.reserve(env.obstacles.size());
  for (const ObstacleSpec3d& o : env.obstacles) {
    ObstaclePiece3d p;
    p.field = std::make_shared<ObstacleField3d>(std::vector<ObstacleSpec3d>{o}, env.vehicleRadius);
    boundingBall(o, p.centre, p.radius);
    p.radius += env.vehicleRadius;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace hb
