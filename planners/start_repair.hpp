// repairedStart: where a planner starts when the measured start is not a valid state. Noise can
// put the measured position y(0) = x0 + e(0) of a vehicle that starts next to an obstacle inside
// the planner's clearance margin (or inside the inflated obstacle, or outside the bounds); a
// planner that refuses such a start measures where the suite placed the vehicle, not how it
// plans. Deployed planning stacks repair it: MoveIt's FixStartStateCollision planning request
// adapter (moveit_ros_planning, default_planner_request_adapters) samples states near an invalid
// start, at most `jiggle_fraction` (default 0.02) of each joint's range away, plans from the first
// valid one and prepends the original start to the trajectory; OMPL's
// ProblemDefinition::fixInvalidInputStates does the same by sampling. Here the move is
// deterministic, the shortest way out of the nearest obstacle: the point is clamped to the bounds,
// then moved along the clearance gradient (out of the obstacle: environments/distance_field.hpp)
// until its clearance exceeds the margin, at most spec.startRepair x the space's extent from the
// measured point. The planner plans from the repaired point; plan() and planControl() prepend the
// measured point to the tracked path. Metres, world frame.
#pragma once

#include <optional>

#include "core/vec.hpp"
#include "planners/planner_spec.hpp"
#include "planners/planning_context.hpp"

namespace hb {

// The valid point (isValidPoint) the measured start p moves to: p itself when it is valid;
// nullopt when p is not finite or of another dimension, the repair is off (startRepair = 0), the
// gradient vanishes, or no valid point is found within startRepair x extent of p.
std::optional<Vec> repairedStart(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& p);

}  // namespace hb
