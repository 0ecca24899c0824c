// The JSON report of a 3-D map (`hybridbench check-env --json` on a `dimension: 3` map, and
// envs/<map>.json in suite results): bounds, target, obstacles (pose, size, mesh triangles for
// plots), starts, the blocking walls W_q, the critical points of the single-barrier V in R^3 with
// their stable and unstable subspaces, and a planar section through the target and the first
// saddle (spanned by the direction target -> saddle and the saddle's first unstable direction)
// sampled on a grid: V, V_1, V_2 and the obstacle clearance, from which the plots draw the
// hybrid controller's sets C_c^q, D_c^q as the paper's Figures 4 and 5 draw them in the plane.
// Metres, the map's world frame; V in m^2.
#pragma once

#include <nlohmann/json.hpp>

#include "contenders/hybrid_construction3d.hpp"  // mapHysteresis3d
#include "contenders/map_fields3d.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "environments/environment_spec3d.hpp"

namespace hb {

const char* kindName(ObstacleKind3d k);  // sphere | box | cylinder | capsule | mesh
nlohmann::json obstacleJson3d(const ObstacleSpec3d& o);
nlohmann::json criticalJson3d(const CriticalPointNd& c);

// The section's grid: `cells` points along its longer side (the other in proportion).
nlohmann::json envJson3d(const EnvironmentSpec3d& env, const MapFields3d& f,
                         const HysteresisParameters& h, int cells = 121);

}  // namespace hb
