// The factories of the contenders shipped with hybridbench, one per file in this folder;
// builtin_contenders.cpp registers each once.
#pragma once

#include <memory>
#include <vector>

#include "contenders/contender_registry.hpp"

namespace hb {

std::shared_ptr<const ContenderType> hybridContender();
std::shared_ptr<const ContenderType> switchingContender();
std::shared_ptr<const ContenderType> singleBarrierContender();
std::shared_ptr<const ContenderType> cbfQpContender();
std::shared_ptr<const ContenderType> navigationFunctionContender();
std::shared_ptr<const ContenderType> potentialFieldContender();
std::shared_ptr<const ContenderType> avoidanceHybridContender();
void registerOmplContenders(ContenderRegistry& r);         // one per OMPL planner
void registerOmplControlContenders(ContenderRegistry& r);  // one per OMPL control planner

// Shared by the plan-and-track contenders (defined in ompl_contender.cpp): their parameters
// (budgets, validity, path, replanning, tracker; `geometric` adds objective and simplify), the
// PlannerSpec the parameters give (without the planner's name and family), and the build around
// a spec (the planning context, the path spacing and goal clearance checks, the tracker).
std::vector<ParameterSpec> planAndTrackParameters(bool geometric);
PlannerSpec planAndTrackSpec(const Parameters& p, bool geometric);
ContenderBuild buildPlanAndTrack(const ContenderContext& c, const Parameters& p, PlannerSpec ps);

}  // namespace hb
