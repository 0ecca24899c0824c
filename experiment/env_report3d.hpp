// The JSON report of a 3-D map (`hybridbench check-env --json` on a `dimension: 3` map, and
// envs/<map>.json in suite results): the map's own part (experiment/map_json.hpp: obstacles with
// pose, size and mesh triangles for plots), the blocking walls W_q, the critical points of the
// single-barrier V in R^3 with their stable and unstable subspaces, and a planar section through
// the target and the first saddle (spanned by the direction target -> saddle and the saddle's first
// unstable direction) sampled on a grid: V, V_1, V_2 and the obstacle clearance, from which the
// plots draw the hybrid controller's sets C_c^q, D_c^q as the paper's Figures 4 and 5 draw them in
// the plane. Metres, the map's world frame; V in m^2.
#pragma once

#include <nlohmann/json.hpp>

#include "construction/hybrid_construction3d.hpp"  // mapHysteresis
#include "construction/map_fields.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/map_json.hpp"

namespace hb {

nlohmann::json criticalJson3d(const CriticalPointNd& c);

// The section's grid: `cells` points along its longer side (the other in proportion).
nlohmann::json envJson3d(const EnvironmentSpec& env, const MapFields& f,
                         const HysteresisParameters& h, int cells = 121);

}  // namespace hb
