// OMPL control-based planning for a unicycle on an obstacle map (ompl::control: RRT, KPIECE1,
// SST): the planner searches the unicycle's controls (v, omega) under its real dynamics
//   x' = v cos(theta),  y' = v sin(theta),  theta' = omega,
// and bounds (PlannerSpec::unicycle), from a start state (x, y, theta) to the goal region, the
// ball of radius goalTolerance around PlanningContext::goal (any heading). States live in an
// SE2StateSpace with the map's bounds (theta wrapped to [-pi, pi]); controls in a
// RealVectorControlSpace(2) with bounds [minSpeed, maxSpeed] x [-maxTurnRate, maxTurnRate]. The
// propagator integrates each constant control exactly (closed-form arcs, unicycleArc()) in steps
// of h = resolution * extent / maxSpeed seconds (no step moves the vehicle farther than the
// geometric planners' motion-check resolution), a control lasting 1 .. maxControlSteps(spec)
// steps; every propagated state must be valid as in the geometric family (inside the bounds,
// FCL clearance > clearance margin; the body radius is in the field). Seeds and budgets as
// planners/ompl_planner.hpp: every RNG (state, control and goal samplers, the planner's own)
// derives from the plan's seed, and an iteration budget OR-ed with a wall-clock cap ends solve().
// The plan is returned as the geometric family's PlanResult (the positions of every propagated
// state, then a straight segment to the goal, interpolated to the path spacing) for the path
// tracker, with the planned states and controls besides. Metres, seconds, radians.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planners/ompl_planner.hpp"
#include "planners/planner_spec.hpp"

namespace hb {

// A unicycle state (x, y, theta) in (m, m, rad) and a control (v, omega) in (m/s, rad/s).
using UnicycleState = Eigen::Vector3d;
using UnicycleControl = Eigen::Vector2d;

struct ControlPlanResult {
  PlanResult result;                      // as the tracker follows it (see above)
  std::vector<UnicycleState> states;      // the planned trajectory, one state per step h
  std::vector<UnicycleControl> controls;  // the plan's controls, in order
  std::vector<int> steps;                 // how many steps h each control lasts
  double step = 0.0;                      // s, the propagation step h
};

// The exact flow of the unicycle from s under the constant control (v, omega) for t seconds:
// a straight segment for omega = 0, else an arc of radius v / omega (theta not wrapped).
UnicycleState unicycleArc(const UnicycleState& s, double v, double omega, double t);

// The propagation step h (s) and the longest control (in steps) of a plan on ctx.
double propagationStep(const PlanningContext& ctx, const PlannerSpec& spec);
unsigned maxControlSteps(const PlannerSpec& spec);

// The goal region's radius (m): spec.goalTolerance, or 2 % of the map's extent where it is 0.
double goalTolerance(const PlanningContext& ctx, const PlannerSpec& spec);

// Plans for the unicycle from `start` to the goal region around ctx.goal. Never throws for a
// planning failure (start or goal invalid, no exact solution within the budget: status kNone /
// kApproximate with a reason). Throws std::invalid_argument for an invalid spec (validate()), a
// spec of the geometric family or a context that is not planar.
ControlPlanResult planControl(const PlanningContext& ctx, const PlannerSpec& spec,
                              const UnicycleState& start, std::uint64_t seed);

}  // namespace hb
