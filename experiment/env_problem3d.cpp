#include "experiment/env_problem3d.hpp"

#include "contenders/contender_registry.hpp"
#include "environments/hazard_sets.hpp"

namespace hb {
namespace {

Vec toVec(const Eigen::Vector3d& p) {
  return Vec(p);
}

void addSaddles(Problem& p, const MapFields3d& fields) {
  for (const CriticalPointNd& c : fields.singleBarrierCritical) {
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
  if (!p.saddles.empty()) p.boundary = p.saddles.front().boundary;
}

}  // namespace

Problem makeMap3dProblem(const EnvironmentSpec3d& env, const MapFields3d& fields,
                         const ControllerSpec& spec, const std::optional<VehicleSpec>& vehicle) {
  Problem p;
  const VehicleSpec v = vehicle.value_or(env.vehicle);
  p.map3d = std::make_shared<const EnvironmentSpec3d>(env);
  p.environment = MultiTargetEnvironment{
      env.name, {toVec(env.target)}, Box{toVec(env.boundsLo), toVec(env.boundsHi)}};
  makeVehicle(v, 3);  // the vehicle's errors before the contender's
  ContenderContext ctx;
  ctx.map3d = p.map3d.get();
  ctx.fields3d = &fields;
  ctx.targets = p.environment.targets;
  ctx.vehicle = v;
  const ContenderType* type = nullptr;
  ContenderBuild b = buildContender(spec.kind, spec.params, ctx, &type);
  p.controller = std::move(b.controller);
  p.planning = std::move(b.planning);
  p.plannerSpec = std::move(b.plannerSpec);
  p.family = type->family();
  p.parameters = std::move(b.resolved);
  attachPlant(p, v, 3);
  addSaddles(p, fields);
  p.hazards = {std::make_shared<CollisionSet>(fields.obstacles),
               std::make_shared<WorkspaceExit>(env.boundsLo, env.boundsHi)};
  return p;
}

}  // namespace hb
