// The two-region hybrid construction of Section IV in R^3 (contenders/README.md, "3-D"): the map
// fields with a pair of blocking walls at every saddle of the single barrier (built over any
// DistanceField factory: FCL's ObstacleField in buildMapFields, closed forms in tests), the
// numerical trap check of both V_q, and the two-mode HybridLyapunovController with
// V_q = BarrierLyapunov on the complement of O_q. Metres, the map's world frame.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "core/closed_loop.hpp"

namespace hb {

// Makes the distance field of a set of obstacles for a vehicle ball of the given radius.
using DistanceFieldFactory = std::function<std::shared_ptr<const DistanceField>(
    std::vector<SolidSpec> obstacles, double vehicleRadius)>;

// The MapFields of a 3-D map over `makeField` (what buildMapFields gives a 3-D map with FCL's
// ObstacleField, construction/map_fields.hpp): a single barrier width (the map's
// barrier_width, else 1 m; no per-obstacle widths in 3-D), the critical points of the single
// barrier (criticalPoints3d), and per saddle the walls of construction/blocking_walls3d.hpp: edge
// at depth min(max(|s - a|, 1.5 m_in), half the obstacle's depth along -b) inside the anchor
// obstacle, half-width the edge's inside half-width (insideHalfWidth at depth m_in = thickness +
// r / sin(theta), r the vehicle radius: the inflated walls overlap within r / sin(theta) of their
// edge), thickness 1e-3 workspace diagonals, length 1.2 diagonals + 3 widths.
MapFields buildMapFields3dWith(const EnvironmentSpec& env, const DistanceFieldFactory& makeField);

// Critical points of the single-barrier V (mode -1) or of V_q (mode 0, 1) in the workspace's
// free space (resp. in O_q): findCriticalPointsNd with a 16^3 grid, 200 random seeds and an 8^3
// grid of extra seeds in the cube of side 2 w around every saddle of the single barrier (where
// the walls change V most). Deterministic.
std::vector<CriticalPointNd> criticalPoints3d(const EnvironmentSpec& env, const MapFields& fields,
                                              int mode = -1);

// The numerical trap check: V_q may have no critical point in O_q other than the minimum at the
// target (each listed in `critical`), and O_1, O_2 must cover the free space (checked at the
// 24^3 cell centres of the workspace, `uncovered` counts the free ones in neither region).
struct HybridValidity3d {
  bool valid = true;
  std::vector<std::string> reasons;  // one sentence each
  std::array<std::vector<CriticalPointNd>, 2> critical;
  int uncovered = 0;
};
HybridValidity3d checkHybridConstruction3d(const EnvironmentSpec& env, const MapFields& fields);

// The two-mode hybrid controller of the construction (no check): V_q = BarrierLyapunov on
// fields.regionComplement[q]. Throws std::invalid_argument for impossible parameters.
std::shared_ptr<const Controller> makeHybrid3d(const EnvironmentSpec& env, const MapFields& fields,
                                               const HysteresisParameters& hysteresis);

}  // namespace hb
