// The JSON report of a planar map (`hybridbench check-env --json`, and envs/<map>.json in suite
// results): the map's own part (experiment/map_json.hpp), the blocking blades W_q,
// the critical points of the single-barrier V and of V_q, and whether the hybrid construction is
// valid, the trap search of the hybrid construction (construction/trap_search.hpp) and its
// robustness margins per saddle (analysis/map_margins.hpp). Coordinates in metres, in the
// map's frame.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/map_margins.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/map_json.hpp"

namespace hb {

nlohmann::json criticalJson(const CriticalPoint& c);
// The hybrid controller's margins per saddle (empty without saddles or when the controller
// cannot be built on the map).
std::vector<SiteMargins> mapMargins(const EnvironmentSpec& env, const MapFields& f,
                                    const MapMarginOptions& options = {});
nlohmann::json marginsJson(const std::vector<SiteMargins>& margins);
nlohmann::json trapSearchJson(const TrapSearchReport& traps);
// check-env's text lines for the trap search and the margins.
void printTrapsAndMargins(const HybridValidity& h, const std::vector<SiteMargins>& margins);
nlohmann::json envJson(const EnvironmentSpec& env, const MapFields& f, const HybridValidity& h);

}  // namespace hb
