#include "contenders/obstacle_pieces.hpp"

#include "environments/obstacle_distance_field.hpp"
#include "environments/obstacle_field3d.hpp"

namespace hb {

std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec& env) {
  std::vector<ObstaclePiece> out;
  out.reserve(env.obstacles.size());
  for (const ObstacleSpec& o : env.obstacles) {
    auto field = std::make_shared<ObstacleDistanceField>(
        ObstacleField(std::vector<ObstacleSpec>{o}, env.vehicleRadius));
    out.push_back(obstaclePiece(o, env.vehicleRadius, std::move(field)));
  }
  return out;
}

std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec3d& env) {
  std::vector<ObstaclePiece> out;
  out.reserve(env.obstacles.size());
  for (const ObstacleSpec3d& o : env.obstacles) {
    auto field =
        std::make_shared<ObstacleField3d>(std::vector<ObstacleSpec3d>{o}, env.vehicleRadius);
    out.push_back(obstaclePiece(o, env.vehicleRadius, std::move(field)));
  }
  return out;
}

std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env) {
  return std::make_shared<ObstacleDistanceField>(ObstacleField(env.obstacles, env.vehicleRadius));
}

}  // namespace hb
