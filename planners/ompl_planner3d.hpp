// OMPL geometric planning on a 3-D map: the 3-D counterpart of planners/ompl_planner.hpp. An
// ompl::base::RealVectorStateSpace(3) with the map's box bounds, states valid where the
// clearance of the vehicle ball (the map's DistanceField: FCL's ObstacleField3d in the
// contenders, environments/obstacle_field3d.hpp) exceeds the spec's clearance margin, motions
// checked at spec.resolution x the space's extent. Same planners by name (makePlanner of
// ompl_planner.hpp), same PlannerSpec, same budgets, objectives ("length", "clearance") and
// seeding as in 2-D: every sampler the space allocates, the planner's RNG, the simplifier's RNG
// and the informed sampler (a seeded direct sampler of the prolate spheroid with foci start and
// goal, for InformedRRTstar / BITstar) derive their seeds from `seed`, so with an iteration
// budget a plan depends on the seed alone (PRM, PRMstar and BITstar keep the 2-D caveats of
// planners/README.md). Homotopy classes are a planar notion (planners/homotopy.hpp): 3-D plans
// report no homotopy switches. Metres, seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "environments/distance_field.hpp"
#include "environments/environment_spec3d.hpp"
#include "planners/ompl_planner.hpp"  // PlanStatus, makePlanner, quietOmpl
#include "planners/planner_spec.hpp"

namespace hb {

using Point3 = Eigen::Vector3d;

// The 3-D map as the planner sees it: the vehicle ball's clearance, bounds and goal.
struct PlanningContext3d {
  std::shared_ptr<const DistanceField> obstacles;
  Point3 lo = Point3::Zero(), hi = Point3::Zero();
  Point3 goal = Point3::Zero();
  double extent() const { return (hi - lo).maxCoeff(); }
};

PlanningContext3d makePlanningContext3d(const EnvironmentSpec3d& env,
                                        std::shared_ptr<const DistanceField> obstacles);

struct PlanResult3d {
  PlanStatus status = PlanStatus::kNone;
  std::string failure;              // "start_invalid", "goal_invalid", "approximate",
                                    // "no_solution"; "" when exact
  std::vector<Point3> path;         // simplified, then interpolated to <= spacing
  int numStates = 0;                // after simplification
  double planningTime = 0.0;        // s, wall clock
  double simplificationTime = 0.0;  // s
  double pathLength = 0.0;          // m
  double minClearance = 0.0;        // m, along `path` every resolution / 10 x extent
  bool timeCapHit = false;
  std::uint64_t seed = 0;
};

// Inside the bounds and clearance > spec.clearanceMargin.
bool isValidPoint3d(const PlanningContext3d& ctx, const PlannerSpec& spec, const Point3& p);

// Plans from start to ctx.goal; never throws for a planning failure (status and failure say
// why); throws std::invalid_argument for an invalid spec.
PlanResult3d plan3d(const PlanningContext3d& ctx, const PlannerSpec& spec, const Point3& start,
                    std::uint64_t seed);

// Least clearance along a polyline sampled every `step` m (vertices included).
double pathClearance(const DistanceField& field, const std::vector<Point3>& path, double step);
double polylineLength3d(const std::vector<Point3>& path);
// Consecutive duplicates removed, every segment cut into equal pieces of <= spacing.
std::vector<Point3> interpolatePolyline3d(const std::vector<Point3>& in, double spacing);

// The seeded space information plan3d uses (validity checker and resolution set up).
std::shared_ptr<ompl::base::SpaceInformation> makeSpaceInformation3d(const PlanningContext3d& ctx,
                                                                     const PlannerSpec& spec,
                                                                     std::uint64_t seed);

}  // namespace hb
