#include "planners/planning_context.hpp"

#include <vector>

namespace hb {
PlanningContext makePlanningContext(const EnvironmentSpec& env,
                                    std::shared_ptr<const DistanceField> obstacles) {
  PlanningContext c;
  c.obstacles = std::move(obstacles);
  c.lo = env.boundsLo;
  c.hi = env.boundsHi;
  c.goal = env.target;
  if (env.dimension() != 2) return c;  // homotopy classes are a planar notion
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

}  // namespace hb
