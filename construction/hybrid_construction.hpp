// The two-region barrier construction of Section IV / Example 5.2 on a map: whether it applies
// (no trap in any mode, no meeting barrier supports) and the controller it gives.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "construction/map_fields.hpp"
#include "core/closed_loop.hpp"

namespace hb {

// Whether the hybrid construction is valid on the map: V_q may have no critical point in the
// free space other than the minimum at the target (a trap the hysteresis cannot leave), searched
// in the two extreme modes (every pair excluding its first blade, every pair its second; kept in
// `critical`) and, where those and the support check pass, by the trap search of
// construction/trap_search.hpp in every mode that matters (critical points, kink valleys, and
// zero-noise simulations from a grid of starts). Coverage needs no check: the two blades of a pair
// share only their apex, so every free point lies in some O_q.
struct TrapSearchReport;
struct HybridValidity {
  bool valid = true;
  std::vector<std::string> reasons;                    // one sentence each
  std::array<std::vector<CriticalPoint>, 2> critical;  // of V_1, V_2
  std::shared_ptr<const TrapSearchReport> traps;       // null when not run (refused before it)
  std::string trap;  // "hybrid: trap at (x, y) in mode q: ..." when the simulation found one
};
HybridValidity checkHybridConstruction(const EnvironmentSpec& env, const MapFields& fields);

// Pairs of obstacles that no per-obstacle barrier width can separate: obstacles that touch or
// overlap (gap <= 0 between the inflated obstacles), and gaps so narrow that a width of half the
// gap would fall below the map limits' smallest barrier width (1e-3 workspace diagonals). There
// d is a minimum of two distances, V has a kink, and the kink is a valley of V along which the
// gradient flow can stop without grad V ever vanishing (the critical-point search cannot see
// it). Closer pairs with room between them get per-obstacle widths instead (MapFields) and are
// accepted. One sentence per pair; the hybrid construction assumes there are none.
std::vector<std::string> meetingSupports(const EnvironmentSpec& env, double width);

// The hybrid controller of the map's construction, without checkHybridConstruction: for
// benchmarks and tests of the controller itself (forest20's is refused for its traps but its
// evaluation cost is still measured). Throws std::invalid_argument for impossible parameters (the
// hybrid contender turns it into a ParameterError).
std::shared_ptr<const Controller> makeBladeHybrid(const EnvironmentSpec& env,
                                                  const MapFields& fields,
                                                  const HysteresisParameters& hysteresis);

}  // namespace hb
