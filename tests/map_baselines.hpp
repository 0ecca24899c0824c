// Test helpers for the reactive baselines on a planar map (tests/test_potential_field.cpp,
// test_cbf_qp.cpp and the tests that run them): the controllers built as the contenders build
// them, from FCL's per-obstacle pieces and field (contenders/obstacle_pieces.hpp), and the
// CBF-QP's escape speed 0 resolved to the map's vehicle bound (1 m/s if unbounded).
#pragma once

#include <memory>
#include <vector>

#include "contenders/obstacle_pieces.hpp"
#include "controllers/cbf_qp_controller.hpp"
#include "controllers/potential_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb::test {

inline std::shared_ptr<const PotentialField> potentialFieldOn(
    const Point2& target, const std::vector<ObstacleSpec>& obstacles, double vehicleRadius,
    const PotentialFieldParameters& p) {
  EnvironmentSpec env;
  env.obstacles = obstacles;
  env.vehicleRadius = vehicleRadius;
  return std::make_shared<const PotentialField>(Vec(target), fclObstaclePieces(env),
                                                fclObstacleField(env), p);
}

inline std::shared_ptr<const Controller> potentialFieldController(
    const EnvironmentSpec& env, const PotentialFieldParameters& p) {
  return makePotentialField(Vec(env.target), fclObstaclePieces(env), fclObstacleField(env), p);
}

inline std::shared_ptr<const CbfQpController> cbfQpOn(const EnvironmentSpec& env,
                                                      CbfQpParameters p) {
  if (p.escapeSpeed == 0 && env.vehicle.bounded()) p.escapeSpeed = env.vehicle.maxSpeed;
  return std::make_shared<const CbfQpController>(Vec(env.target), fclObstaclePieces(env),
                                                 fclObstacleField(env), p);
}

}  // namespace hb::test
