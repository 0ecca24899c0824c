// Per-obstacle barrier widths (see barrier_widths.hpp).
#include "environments/barrier_widths.hpp"

#include <algorithm>
#include <cmath>

namespace hb {
namespace {

// The largest coordinate magnitude of the map's obstacles (at least 1): FCL's distances are
// accurate to rounding at this scale.
double coordinateScale(const EnvironmentSpec& env) {
  double s = 1;
  for (const ObstacleSpec& o : env.obstacles) {
    s = std::max(s, o.center.cwiseAbs().maxCoeff() + std::max(o.radius, o.halfExtents.norm()));
    for (const Point2& v : o.vertices) s = std::max(s, v.cwiseAbs().maxCoeff());
  }
  return s;
}

}  // namespace

BarrierWidthPlan barrierWidths(const EnvironmentSpec& env, double width) {
  BarrierWidthPlan plan;
  plan.widths.assign(env.obstacles.size(), width);
  plan.meetings = meetingSupportPairs(env, 1.05 * width, kMaxWidthPairs, &plan.truncated);
  const double allowance = 1e-9 * coordinateScale(env);
  for (const SupportMeeting& m : plan.meetings) {
    const double gap = m.refinedGap - allowance;
    if (!(gap > 0)) continue;  // touching or overlapping: refused for the hybrid construction
    for (const int i : {m.first, m.second}) {
      double& w = plan.widths[static_cast<std::size_t>(i)];
      w = std::min(w, kWidthShare * gap);
    }
  }
  for (const double w : plan.widths) plan.reduced = plan.reduced || w < width;
  return plan;
}

}  // namespace hb
