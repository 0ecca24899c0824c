// Simulator: computes one solution of a HybridSystem under a NoiseModel, on the hybrid time
// domain, and says why it ended.
//
// Semantics (Section III of the paper, with y = x + e):
//   - flow while (y, q) is in C, jump while (y, q) is in D; where both hold the Priority decides
//     (jumps first by default, as in HyEQ); where neither holds the solution ends as
//     Outcome::kNoSolution, never silently;
//   - a set-valued jump map is resolved by the JumpPolicy (least score, or seeded random);
//   - entries into D, exits from C, entries into terminal sets, the noise model's state events and
//     crossings of the flow map's discontinuity surfaces are located by root finding in time to
//     within eventTolerance seconds, landing on the side where the event has happened;
//   - e is piecewise constant: every flow interval ends where e changes, and the integrator
//     restarts there.
// Nothing in the step loop allocates unless the arc is recorded.
#pragma once

#include <cstdint>
#include <vector>

#include "core/hybrid_arc.hpp"
#include "core/hybrid_system.hpp"
#include "core/integrator.hpp"
#include "core/noise_model.hpp"
#include "core/outcome.hpp"
#include "core/terminal_set.hpp"

namespace hb {

enum class Priority { kJumpsFirst, kFlowsFirst, kRandom };
enum class JumpPolicy { kLeastScore, kRandom };

// "More than `jumps` jumps within a window of `window` seconds" ends a solution as chattering
// (a Zeno accumulation, or an adversary that toggles the mode faster than the plant moves). The
// same limit applies to restarts at the flow map's discontinuity surfaces (sliding modes).
struct ChatteringLimit {
  int jumps = 50;
  double window = 1e-3;
};

struct SimulationOptions {
  double horizon = 20.0;  // seconds of flow time
  int maxJumps = 100000;
  IntegratorSettings integrator;
  double eventTolerance = 1e-10;  // seconds: width of the final root-finding bracket
  Priority priority = Priority::kJumpsFirst;
  JumpPolicy jumpPolicy = JumpPolicy::kLeastScore;
  ChatteringLimit chattering;
  bool recordArc = true;
  int recordEvery = 1;  // record every k-th step; jumps and noise changes are always recorded
};

struct SimulationStats {
  long steps = 0;
  long rhsEvaluations = 0;
  long eventsLocated = 0;
  long restarts = 0;  // flow-map discontinuity crossings
  long noiseSwitches = 0;
};

struct SimulationResult {
  Outcome outcome = Outcome::kTimeout;
  double t = 0.0;  // final time (time to target when reached)
  int j = 0;       // number of jumps
  Vec x, y, e;
  int q = 0;
  HybridArc arc;
  std::vector<double> minTerminalValue;  // least value(x) of each terminal set along the arc
  SimulationStats stats;
};

class Simulator {
 public:
  explicit Simulator(SimulationOptions options) : opt_(std::move(options)) {}

  SimulationResult run(const HybridSystem& system, NoiseModel& noise, const Vec& x0, int q0,
                       const std::vector<const TerminalSet*>& terminals, std::uint64_t seed) const;

  const SimulationOptions& options() const { return opt_; }

 private:
  SimulationOptions opt_;
};

}  // namespace hb
