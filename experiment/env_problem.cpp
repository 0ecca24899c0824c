#include "experiment/env_problem.hpp"

#include "contenders/contender_registry.hpp"
#include "environments/hazard_sets.hpp"
#include "environments/obstacle_distance_field.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

Vec toVec(const Point2& p) {
  Vec v(2);
  v << p.x(), p.y();
  return v;
}

}  // namespace

Problem makeMapProblem(const EnvironmentSpec& env, const MapFields& fields,
                       const ControllerSpec& spec, const std::optional<VehicleSpec>& vehicle) {
  Problem p;
  const VehicleSpec v = vehicle.value_or(env.vehicle);
  p.contenderMap = std::make_shared<const EnvironmentSpec>(contenderMap(env, v));
  p.vehicle = v;
  p.environment = MultiTargetEnvironment{
      env.name, {toVec(env.target)}, Box{toVec(env.boundsLo), toVec(env.boundsHi)}};
  ContenderContext ctx;
  ctx.map = p.contenderMap.get();
  ctx.fields = &fields;
  ctx.targets = p.environment.targets;
  ctx.vehicle = p.vehicle;
  const ContenderType* type = nullptr;
  ContenderBuild b = buildContender(spec.kind, spec.params, ctx, &type);
  p.controller = std::move(b.controller);
  p.planning = std::move(b.planning);
  p.plannerSpec = std::move(b.plannerSpec);
  p.family = type->family();
  p.parameters = std::move(b.resolved);
  attachPlant(p, v);
  for (const CriticalPoint& c : fields.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Vec s = toVec(c.position);
    p.saddles.push_back(
        {s, std::make_shared<HyperplaneBoundary>(s, toVec(c.unstableDirection)), {}, {}});
  }
  if (!p.saddles.empty()) p.boundary = p.saddles.front().boundary;
  // The body's clearance: the contender's field when it sees the map as it is, else the map's own
  // obstacles for the vehicle's radius (the contender's are inflated by the look-ahead).
  std::shared_ptr<const DistanceField> body = fields.obstacles;
  if (p.realiser->inflation() > 0)
    body = std::make_shared<ObstacleDistanceField>(ObstacleField(env.obstacles, env.vehicleRadius));
  p.hazards = {std::make_shared<CollisionSet>(body), std::make_shared<WorkspaceExit>(env)};
  return p;
}

EnvironmentSpec contenderMap(const EnvironmentSpec& env, const VehicleSpec& vehicle) {
  makeVehicle(vehicle);  // its errors first
  EnvironmentSpec m = env;
  m.vehicleRadius += buildRealiser(vehicle)->inflation();
  return m;
}

}  // namespace hb
