// fclObstaclePieces3d: the per-obstacle clearance fields of a 3-D map for the baselines that
// treat obstacles one at a time (CBF-QP: one constraint each; potential field: one FIRAS term
// each): one FCL ObstacleField3d (environments/obstacle_field3d.hpp) per obstacle, with the
// vehicle radius of the map, and the obstacle's bounding ball grown by that radius
// (controllers/obstacle_pieces3d.hpp). Metres, world frame.
#pragma once

#include <vector>

#include "controllers/obstacle_pieces3d.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

std::vector<ObstaclePiece3d> fclObstaclePieces3d(const EnvironmentSpec3d& env);

}  // namespace hb
