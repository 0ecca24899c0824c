// The per-obstacle clearance fields of a map for the baselines that treat obstacles one at a
// time (CBF-QP: one constraint each; potential field: one FIRAS term each): one FCL field per
// obstacle (environments/obstacle_field.hpp, in the map's dimension), with the map's vehicle
// radius, and its bounding box and ball (controllers/obstacle_piece.hpp). Metres, world frame.
#pragma once

#include <memory>
#include <vector>

#include "controllers/obstacle_piece.hpp"
#include "environments/environment_spec.hpp"
#include "environments/obstacle_field.hpp"  // fclObstacleField, beside the pieces

namespace hb {

// One piece per obstacle of env, in the map's dimension.
std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec& env);

}  // namespace hb
