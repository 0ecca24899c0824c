// PlannerSpec: which OMPL geometric planner plans a map's path and how (budgets, objective,
// simplification, validity margin and resolution, replanning period), with the gains of the
// tracking controller that drives the plan. Plain data, as given on the command line or in a
// suite file; metres, seconds. The contender kind string is "ompl:<name>".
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

struct PlannerSpec {
  std::string name = "RRTConnect";   // one of plannerNames()
  double timeBudget = 1.0;           // s, > 0: wall-clock cap of one plan (and of simplification)
  long iterationBudget = 0;          // planner iterations (ptc evaluations); 0 = time only
  std::string objective = "length";  // length | clearance
  bool simplify = true;
  double clearanceMargin = 0.05;  // m, added to the vehicle radius for validity
  double resolution = 0.002;      // motion-check resolution, fraction of the space's extent
  double pathSpacing = 0.0;       // m, largest gap between tracked states; 0 = 1 % of the extent
  double replanPeriod = 0.0;      // s; 0 = plan once
  TrackerGains tracker;
};

// The planners known by name, e.g. "RRTConnect", "RRTstar", "BITstar".
const std::vector<std::string>& plannerNames();

// "RRTConnect, RRTstar, ..." for error messages.
std::string plannerNameList();

// Throws std::invalid_argument with "--option: reason" on an unknown planner or objective, a
// non-positive or non-finite budget, margin < 0, resolution outside (0, 1), replan period < 0,
// or non-positive tracker gains.
void validate(const PlannerSpec& spec);

}  // namespace hb
