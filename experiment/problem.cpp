#include "experiment/problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "environments/map_limits.hpp"
#include "plants/plant_registry.hpp"
#include "plants/realised_controller.hpp"

namespace hb {

std::string vehicleFlag(const std::string& key) {
  std::string f = "--" + key;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

std::shared_ptr<const Plant> makeVehicle(const VehicleSpec& vehicle, int dimension) {
  if (!(vehicle.maxSpeed >= 0) || !std::isfinite(vehicle.maxSpeed))
    throw UsageError("--max-speed: must be a finite number >= 0 (got " +
                     formatNumber(vehicle.maxSpeed) + ")");
  if (vehicle.bounded() &&
      (vehicle.maxSpeed < map_limits::kMinSpeed || vehicle.maxSpeed > map_limits::kMaxSpeed))
    throw UsageError(
        "--max-speed: must be 0 (unbounded) or in [" + formatNumber(map_limits::kMinSpeed) + ", " +
        formatNumber(map_limits::kMaxSpeed) + "] m/s (got " + formatNumber(vehicle.maxSpeed) + ")");
  if (const auto why = checkVehicle(vehicle))
    throw UsageError(vehicleFlag(why->first) + ": " + why->second);
  const std::vector<int> d = plantType(vehicle).dimensions();
  if (std::find(d.begin(), d.end(), dimension) == d.end())
    throw UsageError(vehicleFlag("plant") + ": " + vehicle.plant + " is planar; " +
                     std::to_string(dimension) + "-D maps take plant " +
                     PlantRegistry::global().namesText(dimension));
  return buildPlant(vehicle, dimension);
}

void attachPlant(Problem& p, const VehicleSpec& vehicle, int dimension) {
  p.vehicle = vehicle;
  p.plant = makeVehicle(vehicle, dimension);
  p.realiser = buildRealiser(vehicle);
  p.workspaceController = p.controller;
  p.workspaceSystem = std::make_shared<ClosedLoop>(std::make_shared<SingleIntegrator>(dimension),
                                                   p.workspaceController);
  if (!p.realiser->isIdentity())
    p.controller = std::make_shared<RealisedController>(p.workspaceController, p.realiser);
  p.system = std::make_shared<ClosedLoop>(p.plant, p.controller);
}

Vec Problem::decisionPoint(const Vec& x) const {
  // The single integrator decides from its own state, in the plane or in space (3-D maps).
  if (realiser && realiser->isIdentity()) return x;
  Vec z(2);
  if (realiser && x.size() == plant->stateDim()) {
    realiser->decisionPoint(x, z);
    return z;
  }
  return x.head(std::min<Eigen::Index>(2, x.size()));
}

Vec Problem::startState(const Vec& z0) const {
  double heading = 0.0;
  // A plant with a heading may declare `initial_heading`; unset, the start faces its target.
  const auto given = vehicle.settings.numbers().find("initial_heading");
  if (given != vehicle.settings.numbers().end()) {
    heading = given->second;
  } else if (!environment.targets.empty()) {
    const Vec* best = &environment.targets.front();
    for (const Vec& t : environment.targets)
      if ((t - z0).norm() < (*best - z0).norm()) best = &t;
    const Vec d = *best - z0;
    if (d.norm() > 0) heading = std::atan2(d[1], d[0]);
  }
  return realiser ? realiser->startState(z0, heading) : z0;
}

Problem makeExample51(const ControllerSpec& spec, const VehicleSpec& vehicle) {
  Problem p;
  makeVehicle(vehicle);  // the vehicle's errors before the contender's
  p.environment = example51();
  const Vec origin = Vec::Zero(2);
  Vec e1 = Vec::Zero(2);
  e1[0] = 1.0;
  p.boundary = std::make_shared<HyperplaneBoundary>(origin, e1);
  ContenderContext ctx;
  ctx.example = "5.1";
  ctx.boundary = p.boundary;
  ctx.targets = p.environment.targets;
  ctx.vehicle = vehicle;
  const ContenderType* type = nullptr;
  ContenderBuild b = buildContender(spec.kind, spec.params, ctx, &type);
  p.controller = std::move(b.controller);
  p.family = type->family();
  p.parameters = std::move(b.resolved);
  attachPlant(p, vehicle);
  return p;
}

const Problem::SaddleBoundary* Problem::saddleFor(const Vec& start) const {
  if (attackSaddles.empty()) return nullptr;
  const Vec z = decisionPoint(start);
  const SaddleBoundary* best = &attackSaddles.front();
  for (const SaddleBoundary& s : attackSaddles)
    if ((s.saddle - z).norm() < (best->saddle - z).norm()) best = &s;
  return best;
}

Problem makeExample(const std::string& example, const ControllerSpec& spec,
                    const VehicleSpec& vehicle) {
  if (example == "5.1") return makeExample51(spec, vehicle);
  throw UsageError("--example: unknown example '" + example + "' (known: 5.1)");
}

}  // namespace hb
