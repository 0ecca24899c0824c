// PlanningContext: a map as the OMPL planners see it, in R^n with n = dimension() (2 for a
// planar map, 3 for a 3-D one), as RealVectorStateSpace(n) and the obstacles' DistanceField are:
// the box bounds lo <= x <= hi, the goal, and the clearance of the vehicle (its radius already
// subtracted by the field: FCL's ObstacleField in the contenders). Planar maps
// also give the homotopy classes of paths among their obstacles (planners/homotopy.hpp), which
// replanning counts switches of; a 3-D map has none (winding numbers are a planar notion), so
// its plans report no homotopy switches. Metres, the map's world frame.
#pragma once

#include <memory>

#include "core/vec.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "planners/homotopy.hpp"

namespace hb {

struct PlanningContext {
  std::shared_ptr<const DistanceField> obstacles;
  Vec lo, hi;  // the bounds, size dimension()
  Vec goal;    // size dimension()
  // Planar maps only (null on 3-D maps): a point inside each obstacle, for homotopy classes.
  std::shared_ptr<const HomotopyClasses> homotopy;

  int dimension() const { return static_cast<int>(lo.size()); }
  double extent() const { return (hi - lo).maxCoeff(); }
};

// The context of a map: its box bounds, target and obstacle field, and on a planar map the
// homotopy classes (a point inside each obstacle: the centre of a disk or box, the centroid of a
// polygon's first convex part).
PlanningContext makePlanningContext(const EnvironmentSpec& env,
                                    std::shared_ptr<const DistanceField> obstacles);

}  // namespace hb
