#include "construction/map_fields.hpp"

#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include "construction/blocking_blade.hpp"
#include "construction/hybrid_construction3d.hpp"
#include "core/errors.hpp"
#include "environments/barrier_clearance_field.hpp"
#include "environments/barrier_widths.hpp"
#include "environments/map_limits.hpp"
#include "environments/obstacle_field.hpp"

namespace hb {
namespace {

constexpr double kDefaultWedgeHalfAngle = 37.5 * M_PI / 180.0;

// broadphasePiece: see ObstacleField (cuts the long blades for the broadphase only).
std::shared_ptr<const DistanceField> makeField(std::vector<ObstacleSpec> obstacles, double r,
                                               double broadphasePiece = 0.0) {
  return std::make_shared<ObstacleField>(std::move(obstacles), r, broadphasePiece);
}

// The normalised clearance of environments/barrier_clearance_field.hpp.
std::shared_ptr<const DistanceField> makeBarrierField(std::vector<ObstacleSpec> obstacles,
                                                      std::vector<double> widths, double r,
                                                      double width, double broadphasePiece = 0.0) {
  return std::make_shared<BarrierClearanceField>(
      ObstacleField(std::move(obstacles), r, broadphasePiece), ObstacleWidths(std::move(widths)),
      width);
}

}  // namespace

MapFields buildMapFields(const EnvironmentSpec& env) {
  if (env.dimension() == 3) {
    return buildMapFields3dWith(env, [](std::vector<SolidSpec> solids, double radius) {
      return std::make_shared<ObstacleField>(std::move(solids), radius);
    });
  }
  const double width = env.controller.barrierWidth.value_or(map_limits::kDefaultBarrierWidth);
  MapFields f;
  f.obstacles = makeField(env.obstacles, env.vehicleRadius);
  f.barrier = Barrier(width);
  f.barrierClearance = f.obstacles;
  if (const BarrierWidthPlan plan = barrierWidths(env, width); plan.reduced) {
    f.widths.obstacles = plan.widths;
    f.barrierClearance = makeBarrierField(env.obstacles, plan.widths, env.vehicleRadius, width);
  }
  f.singleBarrierCritical = criticalPoints(env, f);
  const double diag = (env.boundsHi - env.boundsLo).norm();
  const double h = env.controller.wedgeHalfAngle.value_or(kDefaultWedgeHalfAngle);
  // Long enough to leave the workspace grown by the barrier width from anywhere inside it.
  const double length = 1.2 * diag + 3 * width;
  const ObstacleField plain(env.obstacles, 0.0);  // the bodies the blades end in
  const double thickness = 1e-3 * diag;
  for (const CriticalPoint& c : f.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    // The obstacle whose barrier support holds the saddle (with per-obstacle widths not
    // necessarily the nearest one); its width is the blades'.
    const Clearance near = f.barrierClearance->clearance(c.position);
    const Point2 b = (c.position - near.nearest).normalized();
    const ObstacleSpec& o = env.obstacles[static_cast<std::size_t>(near.obstacle)];
    const auto w = blockingBlades(o.name, o.line, near.nearest, b, h, length, thickness);
    for (int q = 0; q < 2; ++q)
      f.wedges[static_cast<std::size_t>(q)].push_back(clippedAtObstacles(
          w[static_cast<std::size_t>(q)], near.nearest, plain, near.obstacle, 2 * thickness));
    if (!f.widths.uniform())
      f.widths.pairs.push_back(f.widths.obstacles[static_cast<std::size_t>(near.obstacle)]);
  }
  for (int q = 0; q < 2; ++q) {
    std::vector<ObstacleSpec> complement = env.obstacles;
    for (const ObstacleSpec& w : f.wedges[static_cast<std::size_t>(q)]) complement.push_back(w);
    // Every blade crosses the map: in the broadphase as pieces, or each query would evaluate all
    // of them (the O(saddles) per query that made check-env on 1000 disks take minutes).
    const double piece = std::max(width, length / 64);
    auto& field = f.regionComplement[static_cast<std::size_t>(q)];
    if (f.widths.uniform()) {
      field = makeField(std::move(complement), env.vehicleRadius, piece);
      continue;
    }
    std::vector<double> partWidths = f.widths.obstacles;
    partWidths.insert(partWidths.end(), f.widths.pairs.begin(), f.widths.pairs.end());
    field = makeBarrierField(std::move(complement), std::move(partWidths), env.vehicleRadius, width,
                             piece);
  }
  return f;
}

HysteresisParameters mapHysteresis(const EnvironmentSpec& env, const HysteresisParameters& d) {
  return HysteresisParameters{env.controller.mu.value_or(d.mu),
                              env.controller.lambda.value_or(d.lambda),
                              env.controller.gamma.value_or(d.gamma)};
}

namespace {
std::optional<std::pair<int, int>> searchSeeds;  // see setCriticalSearchSeeds
}  // namespace

std::optional<std::pair<int, int>> criticalSearchSeeds() {
  return searchSeeds;
}

void setCriticalSearchSeeds(int gridPerAxis, int randomSeeds) {
  searchSeeds = {gridPerAxis, randomSeeds};
}

std::vector<CriticalPoint> criticalPoints(const EnvironmentSpec& env, const MapFields& fields,
                                          int mode) {
  const auto field =
      mode < 0 ? fields.barrierClearance : fields.regionComplement[static_cast<std::size_t>(mode)];
  const BarrierLyapunov v(env.target, field, fields.barrier);
  CriticalPointOptions o;
  o.lo = env.boundsLo;
  o.hi = env.boundsHi;
  if (searchSeeds) std::tie(o.gridPerAxis, o.randomSeeds) = *searchSeeds;
  auto free = [&](const Eigen::Vector2d& x) { return field->clearance(x).distance > 0; };
  return findCriticalPoints(v, free, o);
}

void checkFreeSpace(const EnvironmentSpec& env, const MapFields& fields) {
  auto where = [&](int line, const std::string& field) {
    return env.file + ":" + std::to_string(line) + ": " + field + ": ";
  };
  auto inside = [&](const Point2& p) {
    const Clearance c = fields.obstacles->clearance(p);
    return c.distance <= 0 ? env.obstacles[static_cast<std::size_t>(c.obstacle)].name : "";
  };
  if (const std::string o = inside(env.target); !o.empty())
    throw UsageError(where(env.targetLine, "target") + "inside obstacle '" + o +
                     "' (for vehicle radius " + formatNumber(env.vehicleRadius) + ")");
  for (std::size_t i = 0; i < env.starts.size(); ++i)
    if (const std::string o = inside(env.starts[i].position); !o.empty())
      throw UsageError(where(env.starts[i].line, "starts[" + std::to_string(i) + "]") + "start '" +
                       env.starts[i].name + "' inside obstacle '" + o + "'");
}

}  // namespace hb
