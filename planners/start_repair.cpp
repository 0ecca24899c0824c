#include "planners/start_repair.hpp"

#include "planners/ompl_planner.hpp"

namespace hb {
namespace {

// Newton steps on clearance(q) = margin + overshoot. The signed distance has a unit gradient, so
// one step lands on the target level except across the kink between two obstacles (or two edges
// of a polygon), where the next step corrects it.
constexpr int kRepairSteps = 16;
// How far beyond the margin the repaired point lies, fraction of the extent: the planner's own
// validity test is strict (clearance > margin).
constexpr double kRepairOvershoot = 1e-6;

Vec clamped(const PlanningContext& ctx, const Vec& p) {
  return p.cwiseMax(ctx.lo).cwiseMin(ctx.hi);
}

}  // namespace

std::optional<Vec> repairedStart(const PlanningContext& ctx, const PlannerSpec& spec,
                                 const Vec& p) {
  if (p.size() != ctx.dimension() || !p.allFinite()) return std::nullopt;
  if (isValidPoint(ctx, spec, p)) return p;
  const double reach = spec.startRepair * ctx.extent();
  const double level = spec.clearanceMargin + kRepairOvershoot * ctx.extent();
  Vec q = clamped(ctx, p);
  for (int k = 0; k <= kRepairSteps && (q - p).norm() <= reach; ++k) {
    if (isValidPoint(ctx, spec, q)) return q;
    const Clearance c = ctx.obstacles->clearance(q);
    if (!(c.gradient.squaredNorm() > 0)) return std::nullopt;
    q = clamped(ctx, q + (level - c.distance) * c.gradient);
  }
  return std::nullopt;
}

}  // namespace hb
