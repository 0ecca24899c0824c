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
  double pathLength = 0.0;  // distance travelled by x: sum of |x_{k+1} - x_k| over accepted steps
  long supervisorEvents = 0;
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

// A sampled supervisor: an outer loop that acts on the solution at times of its own choosing
// (a planner that plans from y(0) and replans every T seconds). Its events are time events like
// the noise model's: every flow interval ends at the next one, and at an event the supervisor
// sees (t, x, y, q) and may let the solution continue, stop it with an Outcome (a planner that
// found no path: Outcome::kNoPlan), or reset the mode q (a tracker restarting on a new path). It
// may change the controller it supervises (a new path) between flow intervals, never during one.
class Supervisor {
 public:
  struct Action {
    enum class Kind { kContinue, kStop, kSetMode };
    Kind kind = Kind::kContinue;
    Outcome outcome = Outcome::kNoPlan;  // kStop
    int mode = 0;                        // kSetMode
  };
  virtual ~Supervisor() = default;
  // Time of the next event (seconds); +infinity when there are none. The first may be t = 0.
  virtual double nextEventTime() const = 0;
  virtual Action onEvent(double t, const Vec& x, const Vec& y, int q) = 0;
};

class Simulator {
 public:
  explicit Simulator(SimulationOptions options) : opt_(std::move(options)) {}

  SimulationResult run(const HybridSystem& system, NoiseModel& noise, const Vec& x0, int q0,
                       const std::vector<const TerminalSet*>& terminals, std::uint64_t seed,
                       Supervisor* supervisor = nullptr) const;

  const SimulationOptions& options() const { return opt_; }

 private:
  SimulationOptions opt_;
};

}  // namespace hb
