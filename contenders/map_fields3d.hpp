// MapFields3d: a 3-D map as the contenders see it - the FCL distance field of its obstacles, the
// barrier, the single-barrier V's critical points in R^3 (each saddle with its unstable plane)
// and, for the two-region hybrid controller, the blocking walls W_1, W_2 at each saddle and the
// distance fields to the complement of each region O_q = free space minus W_q. Built once per
// map and shared by every contender on it; the 3-D counterpart of MapFields. Metres, the map's
// world frame.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "analysis/critical_point_nd.hpp"
#include "controllers/barrier_lyapunov.hpp"  // Barrier
#include "environments/distance_field.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

struct MapFields3d {
  std::shared_ptr<const DistanceField> obstacles;
  std::array<std::shared_ptr<const DistanceField>, 2> regionComplement;
  Barrier barrier;
  std::vector<CriticalPointNd> singleBarrierCritical;  // of V = 1/2|x - x_t|^2 + B(d(x))
  std::array<std::vector<ObstacleSpec3d>, 2> walls;    // W_q, one per saddle of V
};

// Builds the obstacle field, finds the saddles of the single-barrier V in the workspace box and
// anchors a pair of blocking walls at each (contenders/README.md, "3-D").
MapFields3d buildMapFields3d(const EnvironmentSpec3d& env);

}  // namespace hb
