// MapFields: a map as the contenders see it, in its dimension - the FCL distance fields of its
// obstacles and of the two regions' complements, the barrier, the single-barrier V's critical
// points and the hybrid construction's blocking sets at its saddles (blades in the plane, walls
// in R^3: construction/hybrid_construction3d.hpp) - built once per map and shared by every
// contender on it. Lengths in metres, in the map's frame.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/critical_point_nd.hpp"
#include "analysis/critical_points.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "environments/barrier_widths.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// The FCL-backed distance fields of a map: to the obstacles, and to the complement of each
// region O_q (obstacles plus the blocking blades or walls on side q).
//
// Barrier widths: obstacles closer than twice the map's width w get their own widths
// (environments/barrier_widths.hpp). Then `barrierClearance` and `regionComplement` are
// normalised clearances scaled to w (environments/barrier_clearance_field.hpp), so that
// BarrierLyapunov(target, field, barrier) is the C^1 sum of the obstacles' barriers; the blades
// of a pair take the width of the obstacle they are anchored to. On maps without close
// obstacles `widths` is empty, `barrierClearance` is `obstacles` itself and nothing differs
// from a single width (and 3-D maps have a single width). `obstacles` is always the plain
// (Euclidean) clearance: collisions, planners and the escape direction use it.
//
// The construction's critical points and blocking sets are per dimension (one set is filled):
// the planar search (analysis/critical_points.hpp) and blades, or the n-dimensional search with
// each saddle's unstable plane and the 3-D walls.
struct MapFields {
  std::shared_ptr<const DistanceField> obstacles;
  std::array<std::shared_ptr<const DistanceField>, 2> regionComplement;
  Barrier barrier;
  std::shared_ptr<const DistanceField> barrierClearance;  // what the single barrier's V reads
  BarrierWidths widths;  // per obstacle and per blade pair; empty when all are w
  // Planar maps: the critical points of V = 1/2|x - x_t|^2 + B(d(x)) and the blades W_q (a pair
  // per saddle of V).
  std::vector<CriticalPoint> singleBarrierCritical;
  std::array<std::vector<ObstacleSpec>, 2> wedges;
  // 3-D maps: the critical points of the same V and the walls W_q (a pair per saddle).
  std::vector<CriticalPointNd> singleBarrierCriticalNd;
  std::array<std::vector<SolidSpec>, 2> walls;
};

// Builds the obstacle field, finds the saddles of the single-barrier V, and anchors a pair of
// blocking blades at each (3-D maps: walls, buildMapFields3dWith): apex at the saddle's nearest
// obstacle point, back direction towards the saddle (see construction/blocking_blade.hpp).
// Anchoring at the saddle, rather than at the obstacle's centre, removes the saddle from both V_q
// even behind rotated boxes and polygons.
MapFields buildMapFields(const EnvironmentSpec& env);

// The map's controller parameters, falling back to the given defaults where the map is silent.
HysteresisParameters mapHysteresis(const EnvironmentSpec& env,
                                   const HysteresisParameters& defaults);

// The seeds of every search criticalPoints() runs (and so buildMapFields, checkHybridConstruction,
// check-env, saddles, planSuite): CriticalPointOptions' 60 x 60 grid plus 200 random points unless
// set. Only the fuzz harnesses (tests/fuzz) change it, to a coarse search that reaches the same
// code in milliseconds instead of seconds per map; results then differ from the real search's.
void setCriticalSearchSeeds(int gridPerAxis, int randomSeeds);
// The seeds set by setCriticalSearchSeeds, or nullopt for the real search.
std::optional<std::pair<int, int>> criticalSearchSeeds();

// Critical points of the single-barrier V (or of V_q with mode = 0, 1) in a planar workspace's
// free space (3-D: criticalPoints3d).
std::vector<CriticalPoint> criticalPoints(const EnvironmentSpec& env, const MapFields& fields,
                                          int mode = -1);

// File-level geometric checks that need distances: the target and the named starts must be in
// free space (3-D maps: checked by the loader). Throws UsageError `FILE:LINE: FIELD: reason`.
void checkFreeSpace(const EnvironmentSpec& env, const MapFields& fields);

}  // namespace hb
