// Trial: one simulation of a Problem from a start under a noise model with limits, and the
// record it leaves (outcome, time, jumps, final state, seed). The unit that the tolerance sweep
// and, later, the suite runner repeat.
#pragma once

#include <cstdint>

#include <optional>
#include "bench/cli/noise_factory.hpp"

#include "bench/cli/problem.hpp"
#include "core/simulator.hpp"
#include "planners/plan_supervisor.hpp"

namespace hb {

struct TrialSpec {
  Vec start;
  int mode = -1;  // 0-based; -1: the controller's initial mode for the start
  NoiseSpec noise;
  SimulationOptions simulation;
  double goalRadius = 0.05;  // state units; must exceed noise.eps
  std::uint64_t seed = 1;
};

struct TrialResult {
  SimulationResult sim;
  int initialMode = 0;
  double goalRadius = 0.0;
  std::optional<PlanRecord> plan;  // plan-and-track contenders only
};

// Throws UsageError when the start is not finite or has the wrong size, the mode is out of
// range, the goal radius is not larger than eps, or the noise spec is invalid; for a planner
// contender also when the start is outside the map or within the vehicle radius plus the
// clearance margin of an obstacle.
void validate(const Problem& problem, const TrialSpec& spec);

// Thread-safe for concurrent calls on one const Problem. Planner contenders plan from the
// measured y(0) inside the simulation (planning time is in result.plan, not in sim.t).
TrialResult runTrial(const Problem& problem, const TrialSpec& spec);

}  // namespace hb
