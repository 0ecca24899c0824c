#include "contenders/obstacle_pieces.hpp"

#include "environments/obstacle_field.hpp"

namespace hb {

// One of the two shape tables is empty (EnvironmentSpec), so the two loops are the dispatch on
// the map's dimension.
std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec& env) {
  const double r = env.vehicleRadius;
  std::vector<ObstaclePiece> out;
  out.reserve(env.obstacleCount());
  for (const ObstacleSpec& o : env.obstacles) {
    auto field = std::make_shared<ObstacleField>(std::vector<ObstacleSpec>{o}, r);
    out.push_back(obstaclePiece(o, r, std::move(field)));
  }
  for (const SolidSpec& o : env.solids) {
    auto field = std::make_shared<ObstacleField>(std::vector<SolidSpec>{o}, r);
    out.push_back(obstaclePiece(o, r, std::move(field)));
  }
  return out;
}

}  // namespace hb
