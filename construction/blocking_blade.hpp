// Blocking blades: the sets W_1, W_2 that the hybrid controller's regions exclude,
// O_q = plane minus obstacles minus W_q (Example 5.2, Figure 5).
//
// A pair of blades is anchored at a saddle s of the single-barrier V: apex a = the point of the
// obstacles nearest to s, b = (s - a)/|s - a| (pointing away from the obstacle, behind it as
// seen from the target), n the left normal of -b. Blade W_q is a thin rotated box from a in the
// direction at angle theta = 90 deg - 2h from b towards side s_q (s_1 = +n, s_2 = -n), h the
// "wedge half-angle" of the map (default 37.5 deg: theta = 15 deg); it is the back edge of the
// wedge the paper draws, thickened to `thickness`. Along the ray a + t b, where s lies, the
// blade is nearer than the obstacle (t sin theta < t), so V_q has no saddle there; W_1 and W_2
// share only a, so every free point lies in O_1 or O_2; in O_1 a vehicle below blade 1 passes
// on the -n side. The blades are `length` long, ending beyond the workspace (a blade tip inside
// it would put a saddle behind the tip). Boxes, so that FCL's exact closed-form sphere-box
// distance serves them. For the paper's map b = (-1, 0), n = (0, 1): blade 1 above the axis.
// Metres, radians.
#pragma once

#include <array>
#include <string>

#include "environments/environment_spec.hpp"

namespace hb {

// Blades W_1, W_2 named "<name>/blade1", "<name>/blade2". Throws std::invalid_argument if b is
// not a unit vector, h is not in (0, 45] or length/thickness are not positive.
std::array<ObstacleSpec, 2> blockingBlades(const std::string& name, int line, const Point2& apex,
                                           const Point2& b, double halfAngle, double length,
                                           double thickness);

class ObstacleField;

// The blade shortened to end `depth` inside the first other obstacle it runs into (every
// obstacle of `obstacles` except index `anchor`, the one its apex sits on), found by sphere
// tracing along its axis from `apex`; unchanged if it meets none. A blade that crosses another
// obstacle and goes on forms, on that obstacle's far side, two corners of free space whose apex
// points towards the target: the target's pull holds a vehicle in them (kink-valley traps that
// the trap search found on forest20). Ending inside the obstacle keeps its tip out of free space
// (no saddle behind a tip) and removes those corners; the corners on the near side open towards
// the target, out of which the pull leads.
ObstacleSpec clippedAtObstacles(const ObstacleSpec& blade, const Point2& apex,
                                const ObstacleField& obstacles, int anchor, double depth);

}  // namespace hb
