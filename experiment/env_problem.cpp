#include "experiment/env_problem.hpp"

#include "contenders/contender_registry.hpp"
#include "environments/hazard_sets.hpp"
#include "environments/obstacle_field.hpp"
#include "experiment/own_saddles.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

// One decision boundary per saddle of the single-barrier V: the tangent of its stable manifold
// (normal = the unstable direction); in R^3 also the saddle's unstable plane and stable tangent.
void addSaddles(Problem& p, const MapFields& fields) {
  for (const CriticalPoint& c : fields.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Vec s = c.position;
    p.saddles.push_back(
        {s, std::make_shared<HyperplaneBoundary>(s, Vec(c.unstableDirection)), {}, {}, {}, 0.0});
  }
  for (const CriticalPointNd& c : fields.singleBarrierCriticalNd) {
    if (c.kind != CriticalKind::kSaddle) continue;
    Problem::SaddleBoundary s;
    s.saddle = c.position;
    s.unstable = c.unstableBasis();
    const Eigen::MatrixXd stable = c.stableBasis();
    if (s.unstable.cols() == 0 || stable.cols() == 0) continue;
    s.stable = stable.col(0);
    s.boundary = std::make_shared<HyperplaneBoundary>(s.saddle, Vec(s.unstable.col(0)));
    p.saddles.push_back(std::move(s));
  }
}

// What the adversaries attack (Problem::attackSaddles): a pure feedback's own saddles, a
// hybrid's the map's, a planner's none.
void addAttackSaddles(Problem& p, const ContenderBuild& b, const MapFields& fields) {
  if (p.plansPaths()) {
    p.attackSaddles.clear();
  } else if (p.workspaceController->numModes() == 1) {
    const Controller& field = b.boundaryField ? *b.boundaryField : *p.workspaceController;
    std::vector<Vec> hints;
    for (const CriticalPoint& c : fields.singleBarrierCritical) hints.push_back(Vec(c.position));
    for (const CriticalPointNd& c : fields.singleBarrierCriticalNd)
      if (c.kind == CriticalKind::kSaddle) hints.push_back(c.position);
    p.attackSaddles = ownSaddles(field, *p.contenderMap, *fields.obstacles, hints);
  } else {
    p.attackSaddles = p.saddles;
  }
  p.boundary = p.attackSaddles.empty() ? nullptr : p.attackSaddles.front().boundary;
}

}  // namespace

Problem makeMapProblem(const EnvironmentSpec& env, const MapFields& fields,
                       const ControllerSpec& spec, const std::optional<VehicleSpec>& vehicle) {
  Problem p;
  const int n = env.dimension();
  const VehicleSpec v = vehicle.value_or(env.vehicle);
  p.contenderMap = std::make_shared<const EnvironmentSpec>(contenderMap(env, v));
  p.vehicle = v;
  p.environment = MultiTargetEnvironment{env.name, {env.target}, Box{env.boundsLo, env.boundsHi}};
  ContenderContext ctx;
  ctx.map = p.contenderMap.get();
  ctx.fields = &fields;
  ctx.targets = p.environment.targets;
  ctx.vehicle = p.vehicle;
  const ContenderType* type = nullptr;
  ContenderBuild b = buildContender(spec.kind, spec.params, ctx, &type);
  p.controller = b.controller;
  p.planning = b.planning;
  p.plannerSpec = b.plannerSpec;
  p.family = type->family();
  p.parameters = b.resolved;
  attachPlant(p, v, n);
  addSaddles(p, fields);
  addAttackSaddles(p, b, fields);
  // The body's clearance: the contender's field when it sees the map as it is, else the map's own
  // obstacles for the vehicle's radius (the contender's are inflated by the look-ahead).
  std::shared_ptr<const DistanceField> body = fields.obstacles;
  if (p.realiser->inflation() > 0) body = fclObstacleField(env);
  p.hazards = {std::make_shared<CollisionSet>(body), std::make_shared<WorkspaceExit>(env)};
  return p;
}

EnvironmentSpec contenderMap(const EnvironmentSpec& env, const VehicleSpec& vehicle) {
  makeVehicle(vehicle, env.dimension());  // its errors first
  EnvironmentSpec m = env;
  m.vehicleRadius += buildRealiser(vehicle)->inflation();
  return m;
}

}  // namespace hb
