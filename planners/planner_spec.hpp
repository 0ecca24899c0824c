// PlannerSpec: which OMPL planner plans a map's path and how (budgets, objective,
// simplification, validity margin and resolution, replanning period), with the gains of the
// tracking controller that drives the plan. Plain data, as given on the command line or in a
// suite file; metres, seconds, radians. Two families: geometric planners plan a path of points in
// the plane (contender "ompl:<name>", planners/ompl_planner.hpp); control planners plan a
// unicycle's controls under its dynamics and bounds (contender "ompl-control:<name>",
// planners/ompl_control_planner.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace hb {

// Pure pursuit of a carrot on the path (planners/path_tracker.hpp):
// u = min(maxSpeed, gain * |c - y|) * (c - y) / |c - y|.
struct TrackerGains {
  double lookahead = 0.05;  // carrot distance along the path ahead of y's projection, m
  double maxSpeed = 1.0;    // m/s (problem builders set the vehicle's bound where a spec says 0)
  double gain = 20.0;       // 1/s (gain * lookahead >= maxSpeed: full speed along the path)
};

enum class PlannerFamily { kGeometric, kControl };

// The unicycle's input bounds as a control planner plans with them: v in [minSpeed, maxSpeed],
// omega in [-maxTurnRate, maxTurnRate]. Finite: a contender gives an unbounded vehicle its
// planning bounds (contenders/ompl_control_contender.cpp).
struct UnicycleBounds {
  double minSpeed = 0.0;     // m/s, -maxSpeed (reverse) or 0
  double maxSpeed = 1.0;     // m/s, > 0
  double maxTurnRate = 4.0;  // rad/s, > 0
};

struct PlannerSpec {
  PlannerFamily family = PlannerFamily::kGeometric;
  std::string name = "RRTConnect";   // one of plannerNames(family)
  double timeBudget = 1.0;           // s, > 0: wall-clock cap of one plan (and of simplification)
  long iterationBudget = 0;          // planner iterations (ptc evaluations); 0 = time only
  std::string objective = "length";  // length | clearance
  bool simplify = true;
  double clearanceMargin = 0.05;  // m, added to the vehicle radius for validity
  // Largest move of an invalid measured start to the nearest valid point, fraction of the
  // space's extent (planners/start_repair.hpp; MoveIt's jiggle_fraction); 0 = refuse it.
  double startRepair = 0.02;
  double resolution = 0.002;  // motion-check resolution, fraction of the space's extent
  double pathSpacing = 0.0;   // m, largest gap between tracked states; 0 = 1 % of the extent
  double replanPeriod = 0.0;  // s; 0 = plan once
  TrackerGains tracker;
  // Control family only (objective and simplify do not apply to it):
  UnicycleBounds unicycle;
  double goalTolerance = 0.0;  // m, radius of the goal region; 0 = 2 % of the extent
};

// The planners known by name, e.g. "RRTConnect", "RRTstar", "BITstar" (geometric) or "RRT",
// "KPIECE1", "SST" (control).
const std::vector<std::string>& plannerNames(PlannerFamily family = PlannerFamily::kGeometric);

// "RRTConnect, RRTstar, ..." for error messages.
std::string plannerNameList(PlannerFamily family = PlannerFamily::kGeometric);

// Throws std::invalid_argument with "--option: reason" on an unknown planner or objective, a
// non-positive or non-finite budget, margin < 0, start repair outside [0, 1), resolution outside
// (0, 1), replan period < 0, or non-positive tracker gains; for the control family also on unicycle
// bounds that are not finite with maxSpeed > 0, maxTurnRate > 0 and minSpeed in {0, -maxSpeed}, or
// a goal tolerance < 0.
void validate(const PlannerSpec& spec);

}  // namespace hb
