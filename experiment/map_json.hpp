// The parts of a map's JSON report that are the same in both dimensions: name, file, bounds,
// target, vehicle radius, barrier width, the obstacles of the map's shape table and its starts.
// The two construction reports start from it: the planar one with blades, margins and the trap
// search (env_report.hpp), the 3-D one with walls and a section through a saddle
// (env_report3d.hpp). Coordinates in metres, in the map's frame.
#pragma once

#include <nlohmann/json.hpp>

#include "construction/map_fields.hpp"
#include "core/vec.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/vec_json.hpp"

namespace hb {

const char* kindName(ObstacleKind k);  // circle | box | polygon
const char* kindName(SolidKind k);     // sphere | box | cylinder | capsule | mesh
// A planar obstacle: name, type, line, and its centre and radius (circle) or plot outline.
nlohmann::json obstacleJson(const ObstacleSpec& o);
// A solid: name, type, line, pose (centre, quaternion [w, x, y, z]), sizes, a mesh's triangles.
nlohmann::json obstacleJson(const SolidSpec& o);
nlohmann::json mapJson(const EnvironmentSpec& env, const MapFields& f);

}  // namespace hb
