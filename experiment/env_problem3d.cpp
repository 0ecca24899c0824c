#include "experiment/env_problem3d.hpp"

#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "core/single_integrator.hpp"
#include "environments/hazard_sets.hpp"
#include "plants/direct_realiser.hpp"

namespace hb {
namespace {

Vec toVec(const Eigen::Vector3d& p) {
  return Vec(p);
}

// The single integrator in R^3 with the vehicle's speed bound; the registry's checks first, so
// that a bad bound is refused with the same message as on a 2-D map.
void attachPlant3d(Problem& p, const VehicleSpec& vehicle) {
  makeVehicle(vehicle);
  if (vehicle.plant != "single_integrator")
    throw UsageError(vehicleFlag("plant") + ": " + vehicle.plant +
                     " is planar; 3-D maps take plant single_integrator");
  p.vehicle = vehicle;
  p.plant = std::make_shared<SingleIntegrator>(3, vehicle.maxSpeed);
  p.realiser = std::make_shared<DirectRealiser>();
  p.workspaceController = p.controller;
  p.system = std::make_shared<ClosedLoop>(p.plant, p.controller);
  p.workspaceSystem = p.system;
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
  makeVehicle(v);  // the vehicle's errors before the contender's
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
  attachPlant3d(p, v);
  addSaddles(p, fields);
  p.hazards = {std::make_shared<CollisionSet>(fields.obstacles),
               std::make_shared<WorkspaceExit>(env.boundsLo, env.boundsHi)};
  return p;
}

}  // namespace hb
