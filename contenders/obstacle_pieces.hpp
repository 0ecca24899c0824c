// The per-obstacle clearance fields of a map for the baselines that treat obstacles one at a
// time (CBF-QP: one constraint each; potential field: one FIRAS term each): one FCL field per
// obstacle (environments/obstacle_distance.hpp on a planar map, environments/obstacle_field3d.hpp
// on a 3-D one), with the map's vehicle radius, and its bounding box and ball
// (controllers/obstacle_piece.hpp); and the FCL field of every obstacle of a planar map as a
// DistanceField. Metres, world frame.
#pragma once

#include <memory>
#include <vector>

#include "controllers/obstacle_piece.hpp"
#include "environments/environment_spec.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec& env);
std::vector<ObstaclePiece> fclObstaclePieces(const EnvironmentSpec3d& env);

// The clearance of the vehicle from every obstacle of env (FCL's ObstacleField, with its cut-off
// broadphase query behind DistanceField::clearanceBelow).
std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env);

}  // namespace hb
