// Blocking wedges: the construction of the regions O_1, O_2 of Example 5.2 (Figure 5).
//
// For an obstacle with centre c and the target x_t, let b be the unit vector from x_t through c
// (pointing behind the obstacle) and n the left normal of -b (for the paper's map, b = (-1, 0)
// and n = (0, 1): W_1 above the axis, so that O_1 passes below, as in Figure 5). Region O_q is
// the plane minus the obstacle and minus the wedge W_q, whose apex is the obstacle's rearmost
// extent a = c + s b (s = max over the obstacle of <p - c, b>) and whose edges leave a at angles
// 90 deg and 90 deg - 2h from b, on side s_q (s_1 = +n, s_2 = -n); h is the wedge half-angle. In O_1 the
// vehicle can pass the obstacle only on the -n side, in O_2 only on the +n side, and since
// W_1 and W_2 share only the apex (on the obstacle's boundary) O_1 u O_2 is the whole free space. The wedge is
// a long triangle (its far edge `length` metres away) standing in for the unbounded wedge: it
// must reach beyond the workspace, or V_q would have a saddle behind its tip. Metres, radians.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "environments/environment_spec.hpp"

namespace hb {

// The centre used as the wedge apex: circle and box centre, polygon vertex centroid.
Point2 obstacleCentre(const ObstacleSpec& obstacle);

// W_1, W_2 as convex polygon specs named "<obstacle>/wedge1" and "<obstacle>/wedge2".
// Throws std::invalid_argument if the target coincides with the centre or h is not in (0, 45].
std::array<ObstacleSpec, 2> blockingWedges(const ObstacleSpec& obstacle, const Point2& target,
                                           double halfAngle, double length);

// The same wedges with a given apex and unit back direction b (used to anchor them at a saddle
// of the single-barrier V: apex = the saddle's nearest obstacle point, b towards the saddle).
std::array<ObstacleSpec, 2> blockingWedgesAt(const std::string& name, int line, const Point2& apex,
                                             const Point2& b, double halfAngle, double length);

// The convex polygon clipped to the box [lo, hi] (Sutherland-Hodgman); empty if disjoint. The
// wedges are clipped to the workspace grown by more than the barrier width: beyond that they
// change nothing inside the workspace, and small wedges let the broadphase prune.
std::vector<Point2> clipConvexToBox(const std::vector<Point2>& polygon, const Point2& lo,
                                    const Point2& hi);

}  // namespace hb
