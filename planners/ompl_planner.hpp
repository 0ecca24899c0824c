// OMPL geometric planning on an obstacle map in R^n (n = the PlanningContext's dimension: 2 for
// a planar map, 3 for a 3-D one): a RealVectorStateSpace(n) with the map's box bounds, states
// valid where the clearance of the vehicle (the map's radius) exceeds the spec's clearance
// margin, motions checked at spec.resolution x the space's extent. One call of plan() builds a
// fresh SpaceInformation, problem, objective and planner, so concurrent calls share nothing but
// OMPL's (mutex-guarded) global seed generator, whose draws are overwritten: every sampler the
// space allocates, the planner's own RNG (where OMPL exposes it as a protected member) and the
// path simplifier's RNG get seeds derived from `seed`, and the informed samplers of BIT* /
// Informed RRT* are replaced by a seeded direct sampler of the prolate hyperspheroid with foci
// start and goal (an ellipse in the plane). With an iteration budget the result then depends
// only on the seed (see planners/README.md for the planners where OMPL's own threads or timers
// still make it vary). Metres, seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "environments/distance_field.hpp"
#include "planners/planner_spec.hpp"
#include "planners/planning_context.hpp"

namespace ompl::base {
class SpaceInformation;
class ProblemDefinition;
class Planner;
}  // namespace ompl::base

namespace hb {

enum class PlanStatus { kExact, kApproximate, kNone };
const char* toString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kNone;
  std::string failure;              // why there is no exact plan ("" when exact): start_invalid,
                                    // goal_invalid, approximate, no_solution
  std::vector<Vec> path;            // as tracked: simplified, then interpolated to <= spacing
  int numStates = 0;                // states of the planner's path after simplification
  double planningTime = 0.0;        // s, wall clock of solve()
  double simplificationTime = 0.0;  // s
  double pathLength = 0.0;          // m, of `path`
  double minClearance = 0.0;        // m, clearance along `path` at resolution / 10
  bool timeCapHit = false;          // the wall-clock cap, not the iteration budget, ended it
  double startRepair = 0.0;         // m, how far an invalid start was moved (start_repair.hpp)
  std::uint64_t seed = 0;           // the seed every OMPL RNG of this plan derives from
};

// Validity as the planner sees it: a finite point of the context's dimension inside the bounds
// with clearance > margin.
bool isValidPoint(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& p);

// Plans from `start` (size ctx.dimension()) to ctx.goal. A start that is not valid is repaired
// (repairedStart): the plan starts from the repaired point and the tracked path from `start`.
// Never throws for a planning failure: a start that cannot be repaired, an invalid goal, or no
// exact solution within the budget gives status kNone / kApproximate with a reason. Throws
// std::invalid_argument for an invalid spec (see validate(PlannerSpec)) or one of the control
// family (planControl plans those).
PlanResult plan(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& start,
                std::uint64_t seed);

// Least clearance along a polyline, sampled every `step` metres on each segment (and at the
// vertices).
double pathClearance(const DistanceField& field, const std::vector<Vec>& path, double step);

double polylineLength(const std::vector<Vec>& path);

// The polyline with consecutive duplicate points removed and every segment cut into equal
// pieces of <= spacing (m): the path as the tracker follows it.
std::vector<Vec> interpolatePolyline(const std::vector<Vec>& in, double spacing);

// The OMPL objects plan() uses, exposed for the wrapper-overhead benchmark and plan-bench: a
// seeded space information with the validity checker set up, a problem definition with start,
// goal and objective, and a seeded planner by name.
struct OmplSetup {
  std::shared_ptr<ompl::base::SpaceInformation> si;
  std::shared_ptr<ompl::base::ProblemDefinition> pdef;
  std::shared_ptr<ompl::base::Planner> planner;
};
std::shared_ptr<ompl::base::SpaceInformation> makeSpaceInformation(const PlanningContext& ctx,
                                                                   const PlannerSpec& spec,
                                                                   std::uint64_t seed);
// progressProperties = false drops the planner's progress properties (see ompl_benchmark.cpp).
std::shared_ptr<ompl::base::Planner> makePlanner(
    const std::string& name, const std::shared_ptr<ompl::base::SpaceInformation>& si,
    std::uint64_t seed, bool progressProperties = true);
OmplSetup makeOmplSetup(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& start,
                        std::uint64_t seed);

// Sets OMPL's console to errors only (once per process): suites run thousands of plans.
void quietOmpl();

}  // namespace hb
