// OMPL geometric planning on an obstacle map: a 2-D real-vector state space with the map's
// bounds, states valid where the FCL clearance of the vehicle (the map's radius) exceeds the
// spec's clearance margin, motions checked at spec.resolution x the space's extent. One call of
// plan() builds a fresh SpaceInformation, problem, objective and planner, so concurrent calls
// share nothing but OMPL's (mutex-guarded) global seed generator, whose draws are overwritten:
// every sampler the space allocates, the planner's own RNG (where OMPL exposes it as a
// protected member) and the path simplifier's RNG get seeds derived from `seed`, and the
// informed samplers of BIT* / Informed RRT* are replaced by a seeded direct ellipse sampler. With
// an iteration budget the result then depends only on the seed (see planners/README.md for the
// planners where OMPL's own threads or timers still make it vary). Metres, seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "planners/planner_spec.hpp"

namespace ompl::base {
class SpaceInformation;
class ProblemDefinition;
class Planner;
}  // namespace ompl::base

namespace hb {

// The map as the planner sees it: clearance for the vehicle's radius, bounds, goal, and a point
// inside each obstacle (for homotopy classes).
struct PlanningContext {
  std::shared_ptr<const DistanceField> obstacles;
  Point2 lo = Point2::Zero(), hi = Point2::Zero();
  Point2 goal = Point2::Zero();
  std::vector<Point2> obstaclePoints;
  double extent() const { return (hi - lo).maxCoeff(); }
};

// Builds the context of a map from its spec and its obstacle field.
PlanningContext makePlanningContext(const EnvironmentSpec& env,
                                    std::shared_ptr<const DistanceField> obstacles);

enum class PlanStatus { kExact, kApproximate, kNone };
const char* toString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kNone;
  std::string failure;              // why there is no exact plan ("" when exact)
  std::vector<Point2> path;         // as tracked: simplified, then interpolated to <= spacing
  int numStates = 0;                // states of the planner's path after simplification
  double planningTime = 0.0;        // s, wall clock of solve()
  double simplificationTime = 0.0;  // s
  double pathLength = 0.0;          // m, of `path`
  double minClearance = 0.0;        // m, FCL clearance along `path` at resolution / 10
  bool timeCapHit = false;          // the wall-clock cap, not the iteration budget, ended it
  std::uint64_t seed = 0;           // the seed every OMPL RNG of this plan derives from
};

// Validity as the planner sees it: inside the bounds and clearance > margin.
bool isValidPoint(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& p);

// Plans from `start` to ctx.goal. Never throws for a planning failure: a start or goal that is
// invalid, or no exact solution within the budget, gives status kNone / kApproximate with a reason.
// Throws std::invalid_argument for an invalid spec (see validate(PlannerSpec)).
PlanResult plan(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& start,
                std::uint64_t seed);

// Least clearance along a polyline, sampled every `step` metres on each segment (and at the
// vertices).
double pathClearance(const DistanceField& field, const std::vector<Point2>& path, double step);

double polylineLength(const std::vector<Point2>& path);

// The polyline with consecutive duplicate points removed and every segment cut into equal
// pieces of <= spacing (m): the path as the tracker follows it.
std::vector<Point2> interpolatePolyline(const std::vector<Point2>& in, double spacing);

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
OmplSetup makeOmplSetup(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& start,
                        std::uint64_t seed);

// Sets OMPL's console to errors only (once per process): suites run thousands of plans.
void quietOmpl();

}  // namespace hb
