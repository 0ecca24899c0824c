#include "planners/planning_context.hpp"

#include <vector>

namespace hb {
namespace {

// What every map gives the planner: its box bounds, target and obstacle field.
template <typename Map>
PlanningContext boxContext(const Map& env, std::shared_ptr<const DistanceField> obstacles) {
  PlanningContext c;
  c.obstacles = std::move(obstacles);
  c.lo = env.boundsLo;
  c.hi = env.boundsHi;
  c.goal = env.target;
  return c;
}

}  // namespace

PlanningContext makePlanningContext(const EnvironmentSpec& env,
                                    std::shared_ptr<const DistanceField> obstacles) {
  PlanningContext c = boxContext(env, std::move(obstacles));
  std::vector<Point2> inside;
  for (const ObstacleSpec& o : env.obstacles) {
    if (o.kind != ObstacleKind::kPolygon) {
      inside.push_back(o.center);
      continue;
    }
    // The centroid of a convex part lies inside the polygon.
    const auto& part = o.convexParts.empty() ? o.vertices : o.convexParts.front();
    Point2 m = Point2::Zero();
    for (const Point2& p : part) m += p;
    inside.push_back(m / static_cast<double>(part.size()));
  }
  c.homotopy = std::make_shared<const HomotopyClasses>(std::move(inside));
  return c;
}

PlanningContext makePlanningContext(const EnvironmentSpec3d& env,
                                    std::shared_ptr<const DistanceField> obstacles) {
  return boxContext(env, std::move(obstacles));
}

}  // namespace hb
