// The JSON report of an environment map (`hybridbench check-env --json`, and envs/<map>.json in
// suite results): bounds, target, obstacles with plot outlines, starts, the blocking blades W_q,
// the critical points of the single-barrier V and of V_q, and whether the hybrid construction is
// valid. Coordinates in metres, in the map's frame.
#pragma once

#include <nlohmann/json.hpp>

#include "bench/cli/env_problem.hpp"

namespace hb {

const char* kindName(ObstacleKind k);  // circle | box | polygon
nlohmann::json criticalJson(const CriticalPoint& c);
nlohmann::json obstacleJson(const ObstacleSpec& o);
nlohmann::json envJson(const EnvironmentSpec& env, const MapFields& f, const HybridValidity& h);

}  // namespace hb
