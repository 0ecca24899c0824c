// obstacleOutline: the boundary of a planar obstacle as a closed polygon, in map coordinates (m):
// a box's four corners (counter-clockwise from the centre + R(angle) (hx, hy) corner), a
// polygon's vertices as given, nothing for a circle (which has a centre and a radius instead).
// The one place a box becomes corners: the loader's bounds and overlap checks, the barrier
// supports' pairs and the map's JSON report (whose outline the plot scripts draw) all read it.
#pragma once

#include <vector>

#include "environments/environment_spec.hpp"

namespace hb {

std::vector<Point2> obstacleOutline(const ObstacleSpec& o);

}  // namespace hb
