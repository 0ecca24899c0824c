// Trial: one simulation of a Problem from a start under a noise model with limits, and the
// record it leaves (outcome, time, jumps, final state, seed). The unit that the tolerance sweep
// and, later, the suite runner repeat.
#pragma once

#include <cstdint>

#include <optional>
#include "experiment/noise_registry.hpp"

#include "core/simulator.hpp"
#include "experiment/problem.hpp"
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
// clearance margin of an obstacle; also when the trial would take more work than
// core/limits.hpp allows (steps, noise switches, jumps and restarts, recorded arc samples,
// replans).
void validate(const Problem& problem, const TrialSpec& spec);

// Work estimates of one trial, checked against core/limits.hpp before it runs.
// Integration steps at least taken: horizon / step (RK4) or horizon / max-step (Dormand-Prince).
double stepBound(const SimulationOptions& s);
// Whether the noise type holds each value for tau seconds (NoiseType::held: uniform, gaussian,
// binary, mode-aware); its switches are then at most horizon / tau.
bool holdsNoise(const NoiseSpec& n);
// Noise switches of one trial, NoiseType::switchBound plus horizon / tau for the plant's
// channels: horizon / tau for a held noise; the separatrix adversary switches at state events,
// about every eps / (2 speed) seconds, counted as 2 horizon / eps (at unit speed: an estimate,
// not a bound); 0 for zero noise.
double noiseSwitchBound(const SimulationOptions& s, const NoiseSpec& n);
// Jumps and restarts at flow discontinuities that the chattering limit allows: more than K in
// any window of W seconds end the trial, so at most (horizon / W + 1) K.
double chatterEventBound(const SimulationOptions& s);
// Samples a recorded arc may hold: steps / record-every, two per jump that the jump and
// chattering limits allow, two per noise switch. (Restarts add one each; they are bounded by
// the chattering limit only.)
double arcSampleBound(const SimulationOptions& s, const NoiseSpec& n);

// The trial's noise model: the spec's model on the workspace (aimed at the decision point; a
// model aimed at a decision boundary attacks the saddle nearest the state, core/
// nearest_saddle_noise.hpp), wrapped with the plant's further channels (plants/
// plant_noise.hpp) on plants other than the single integrator.
std::unique_ptr<NoiseModel> makeTrialNoise(const Problem& problem, const TrialSpec& spec);

// Thread-safe for concurrent calls on one const Problem. Planner contenders plan from the
// measured y(0) inside the simulation (planning time is in result.plan, not in sim.t).
TrialResult runTrial(const Problem& problem, const TrialSpec& spec);

}  // namespace hb
