// Trap search for the hybrid controller on an obstacle map (checkHybridConstruction,
// `hybridbench check-env`): places where a solution without noise can stop short of the target.
//
// Three searches, in the modes that matter (`trapSearchModes`: the two extreme modes of 2^K;
// each single flip of one pair from either extreme; and for every two pairs whose blade supports
// overlap (some blade of one within 2 w of some blade of the other, w the barrier width) the two
// mixed combinations of their bits on either extreme; at most kMaxTrapModes, the first ones):
//   1. critical points of V_q in O_q other than the target (the search of critical_points.hpp),
//   2. kinks: where the nearest part of the excluded set changes (a blade against an obstacle's
//      barrier support, two obstacles, two blades) within the barrier width, a valley of V_q can
//      hold the vehicle without grad V_q vanishing. The kinks are located on a grid (edges whose
//      end nodes have different nearest parts, bisected on d_a - d_b); a kink point is a valley
//      when the flow on both sides points into it, and a candidate when the Filippov sliding
//      velocity there is small (below 1/4 of the one-sided speeds); candidates become starts of 3.
//   3. simulation: zero noise, the closed loop (Simulator, RK4 at 10 ms, horizon 20 s: at most
//      2000 steps a run; goal ball 0.05 m) from the kink candidates and from every free cell centre
//      of a grid of starts, in the controller's initial mode and in the first searched modes q with
//      (x, q) in C_c or D_c (at most modesPerStart per start, maxSimulations runs in all, and none
//      after maxTraps traps). A run that ends without reaching the goal ball is a failure; one that
//      is held is a trap: chattering, no_solution, jump limit, or a timeout after which a second
//      run from the final state also times out having moved less than 0.1 m (a timeout whose second
//      run reaches the goal counts as reached: slow, not held). Collisions and exits are reported,
//      not counted as traps (without a speed bound they can be numerical).
// Metres, seconds; modes are the controller's 0-based mode numbers (bit k: blade of pair k).
#pragma once

#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "controllers/blade_hybrid_controller.hpp"
#include "core/outcome.hpp"

namespace hb {

inline constexpr int kMaxTrapModes = 12;

struct TrapSearchOptions {
  int gridPerAxis = 8;       // starts of the simulation search per axis
  int kinkGridPerAxis = 60;  // nodes of the kink search per axis
  double horizon = 20.0;     // s
  double step = 1e-2;        // s, RK4 (the trials' default step)
  int maxSimulations = 160;
  int modesPerStart = 2;  // the initial mode and one more searched mode per start
  int maxTraps = 4;       // the search stops after this many traps (a refusal needs one)
};

struct TrapRun {
  Point2 start = Point2::Zero();
  int mode = 0;  // initial mode
  Outcome outcome = Outcome::kReached;
  Point2 final = Point2::Zero();
  int finalMode = 0;
  double t = 0.0;
  bool fromKink = false;  // started at a kink candidate
  bool held = true;       // timeout: a second run from the final state moved < 0.1 m
  bool trap() const;      // held: chattering, no_solution, jump limit, or a held timeout
};

struct TrapSearchReport {
  std::vector<int> modes;  // searched modes
  bool modesTruncated = false;
  std::vector<std::pair<int, CriticalPoint>> critical;  // (mode, point) besides the target
  int kinkPoints = 0;      // kink points located (within the barrier width)
  int kinkValleys = 0;     // of them valleys
  int kinkCandidates = 0;  // of them with a small sliding velocity (simulated)
  int simulations = 0;
  int reached = 0;
  std::vector<TrapRun> failures;  // runs that did not reach the goal ball
  const TrapRun* firstTrap() const;
};

std::vector<int> trapSearchModes(const EnvironmentSpec& env, const MapFields& fields,
                                 bool* truncated);

// The hybrid controller of the map (its hysteresis parameters or the defaults), as
// makeMapProblem builds it. Throws std::invalid_argument for impossible parameters.
BladeHybridController mapHybridController(const EnvironmentSpec& env, const MapFields& fields);

TrapSearchReport searchTraps(const EnvironmentSpec& env, const MapFields& fields,
                             const TrapSearchOptions& options = {});

}  // namespace hb
