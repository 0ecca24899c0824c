#include "bench/cli/env_problem.hpp"

#include <cmath>
#include <cstdio>

#include "bench/cli/errors.hpp"
#include "controllers/gradient_controller.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "environments/blocking_wedge.hpp"
#include "environments/hazard_sets.hpp"
#include "environments/obstacle_distance_field.hpp"

namespace hb {
namespace {

constexpr double kDefaultWedgeHalfAngle = 37.5 * M_PI / 180.0;

std::shared_ptr<const DistanceField> makeField(std::vector<ObstacleSpec> obstacles, double r) {
  return std::make_shared<ObstacleDistanceField>(ObstacleField(std::move(obstacles), r));
}

Vec toVec(const Point2& p) {
  Vec v(2);
  v << p.x(), p.y();
  return v;
}

}  // namespace

MapFields buildMapFields(const EnvironmentSpec& env) {
  const double width = env.controller.barrierWidth.value_or(1.0);
  MapFields f{makeField(env.obstacles, env.vehicleRadius), {}, Barrier(width), {}, {}};
  f.singleBarrierCritical = criticalPoints(env, f);
  const double diag = (env.boundsHi - env.boundsLo).norm();
  const double h = env.controller.wedgeHalfAngle.value_or(kDefaultWedgeHalfAngle);
  for (const CriticalPoint& c : f.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Clearance near = f.obstacles->clearance(c.position);
    const Point2 b = (c.position - near.nearest).normalized();
    const ObstacleSpec& o = env.obstacles[static_cast<std::size_t>(near.obstacle)];
    const auto w = blockingWedgesAt(o.name, o.line, near.nearest, b, h, 10 * diag + 10 * width);
    for (int q = 0; q < 2; ++q) f.wedges[static_cast<std::size_t>(q)].push_back(w[static_cast<std::size_t>(q)]);
  }
  for (int q = 0; q < 2; ++q) {
    std::vector<ObstacleSpec> complement = env.obstacles;
    for (const ObstacleSpec& w : f.wedges[static_cast<std::size_t>(q)]) complement.push_back(w);
    f.regionComplement[static_cast<std::size_t>(q)] =
        makeField(std::move(complement), env.vehicleRadius);
  }
  return f;
}

HysteresisParameters mapHysteresis(const EnvironmentSpec& env, const HysteresisParameters& d) {
  return HysteresisParameters{env.controller.mu.value_or(d.mu),
                              env.controller.lambda.value_or(d.lambda),
                              env.controller.gamma.value_or(d.gamma)};
}

std::vector<CriticalPoint> criticalPoints(const EnvironmentSpec& env, const MapFields& fields,
                                          int mode) {
  const auto field = mode < 0 ? fields.obstacles : fields.regionComplement[static_cast<std::size_t>(mode)];
  const BarrierLyapunov v(env.target, field, fields.barrier);
  CriticalPointOptions o;
  o.lo = env.boundsLo;
  o.hi = env.boundsHi;
  auto free = [&](const Eigen::Vector2d& x) { return field->clearance(x).distance > 0; };
  return findCriticalPoints(v, free, o);
}

namespace {

std::string pointText(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f)", p.x(), p.y());
  return buf;
}

}  // namespace

HybridValidity checkHybridConstruction(const EnvironmentSpec& env, const MapFields& fields,
                                       double spacing) {
  HybridValidity v;
  for (int q = 0; q < 2; ++q) {
    auto& points = v.critical[static_cast<std::size_t>(q)];
    points = criticalPoints(env, fields, q);
    for (const CriticalPoint& c : points) {
      const bool target = c.kind == CriticalKind::kMinimum && (c.position - env.target).norm() < 1e-6;
      if (target) continue;
      v.valid = false;
      v.reasons.push_back("V_" + std::to_string(q + 1) + " has a " + toString(c.kind) + " at " +
                          pointText(c.position) + " in O_" + std::to_string(q + 1) +
                          ", besides the target: a solution can stop there in mode " +
                          std::to_string(q + 1));
    }
  }
  const Point2 extent = env.boundsHi - env.boundsLo;
  const double h = spacing > 0 ? spacing : std::min(extent.x(), extent.y()) / 100.0;
  int uncovered = 0;
  Point2 first = Point2::Zero();
  for (double x = env.boundsLo.x(); x <= env.boundsHi.x(); x += h)
    for (double y = env.boundsLo.y(); y <= env.boundsHi.y(); y += h) {
      const Point2 p(x, y);
      if (fields.obstacles->clearance(p).distance <= 0) continue;
      if (fields.regionComplement[0]->clearance(p).distance > 0 ||
          fields.regionComplement[1]->clearance(p).distance > 0)
        continue;
      if (uncovered++ == 0) first = p;
    }
  if (uncovered > 0) {
    v.valid = false;
    v.reasons.push_back(std::to_string(uncovered) + " free grid point(s), e.g. " +
                        pointText(first) + ", lie in neither O_1 nor O_2 (two wedges cross)");
  }
  return v;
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
      throw UsageError(where(env.starts[i].line, "starts[" + std::to_string(i) + "]") +
                       "start '" + env.starts[i].name + "' inside obstacle '" + o + "'");
}

Problem makeMapProblem(const EnvironmentSpec& env, const MapFields& fields,
                       const ControllerSpec& spec) {
  Problem p;
  p.environment = MultiTargetEnvironment{env.name, {toVec(env.target)},
                                         Box{toVec(env.boundsLo), toVec(env.boundsHi)}};
  if (spec.kind == "single-barrier") {
    auto v = std::make_shared<BarrierLyapunov>(env.target, fields.obstacles, fields.barrier);
    auto obstacles = fields.obstacles;
    auto escape = [obstacles](const Vec& y, Vec& d) {
      const Clearance c = obstacles->clearance(Eigen::Vector2d(y[0], y[1]));
      d = toVec(c.gradient);
    };
    p.controller = std::make_shared<GradientController>("single-barrier", v, 0.0, escape);
  } else if (spec.kind == "hybrid") {
    const HybridValidity validity = checkHybridConstruction(env, fields);
    if (!validity.valid)
      throw UsageError("--controller hybrid: the two-region construction does not apply to " +
                       env.file + ": " + validity.reasons.front());
    std::vector<std::shared_ptr<const LyapunovFunction>> v;
    for (const auto& field : fields.regionComplement)
      v.push_back(std::make_shared<BarrierLyapunov>(env.target, field, fields.barrier));
    try {
      p.controller = std::make_shared<HybridLyapunovController>(v, spec.hysteresis);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  } else {
    throw UsageError("--controller: unknown controller '" + spec.kind +
                     "' for an environment file (known: single-barrier, hybrid)");
  }
  p.system = std::make_shared<ClosedLoop>(std::make_shared<SingleIntegrator>(2), p.controller);
  for (const CriticalPoint& c : fields.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Vec s = toVec(c.position);
    p.saddles.push_back({s, std::make_shared<HyperplaneBoundary>(s, toVec(c.unstableDirection))});
  }
  if (!p.saddles.empty()) p.boundary = p.saddles.front().boundary;
  p.hazards = {std::make_shared<CollisionSet>(fields.obstacles),
               std::make_shared<WorkspaceExit>(env.boundsLo, env.boundsHi)};
  return p;
}

}  // namespace hb
