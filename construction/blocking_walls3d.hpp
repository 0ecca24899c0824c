// Blocking walls: the sets W_1, W_2 that the 3-D hybrid controller's regions exclude,
// O_q = free space minus W_q - the 3-D counterpart of the blades of
// construction/blocking_blade.hpp (contenders/README.md, "3-D").
//
// A pair is anchored at a saddle s of the single-barrier V in R^3: a = the obstacle point nearest
// to s, b = (s - a)/|s - a| (away from the obstacle, behind it as seen from the target), n a unit
// vector perpendicular to b (the saddle's most unstable direction, made perpendicular to b) and
// k = b x n. In the plane spanned by b and n the walls are the 2-D blades: W_q leaves the
// edge point e = a - depth b (inside the obstacle) in the direction t_q = cos(theta) b +-
// sin(theta) n, theta = 90 deg - 2h (h the wedge half-angle, s_1 = +n, s_2 = -n). Each is extruded
// along k into a thin rectangle (an FCL box) of half-width `halfWidth`: the edge segment e + sigma
// k, |sigma| <= halfWidth, where the two walls meet, lies inside the obstacle (insideHalfWidth), so
// that W_1 and W_2 share no free point and every free point lies in O_1 or O_2. The walls are
// `length` long (ending beyond the workspace). Metres, radians.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// Walls W_1, W_2 named "<name>/wall1", "<name>/wall2". Throws std::invalid_argument when b, n
// are not orthonormal, h is not in (0, 45] degrees or a size is not positive.
std::array<SolidSpec, 2> blockingWalls3d(const std::string& name, int line,
                                         const Eigen::Vector3d& edge, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& n, double halfAngle, double length,
                                         double halfWidth, double thickness);

// The largest sigma in [0, maxHalfWidth] such that edge +- sigma' k lies at least `depth` inside
// `body` (signed distance <= -depth) for every |sigma'| <= sigma, found by bisection (exact for a
// convex body, where the condition is monotone in sigma); 0 when the edge point itself is not
// that deep.
double insideHalfWidth(const DistanceField& body, const Eigen::Vector3d& edge,
                       const Eigen::Vector3d& k, double maxHalfWidth, double depth);

}  // namespace hb
