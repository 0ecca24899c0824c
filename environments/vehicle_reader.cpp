#include "environments/vehicle_reader.hpp"

#include "core/errors.hpp"
#include "environments/map_limits.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

const std::vector<std::string> kVehicleKeys = {
    "plant",    "max_speed",  "max_turn_rate", "reverse",       "max_accel",
    "realiser", "look_ahead", "heading_gain",  "velocity_gain", "initial_heading"};

}  // namespace

VehicleSpec readVehicle(const YamlReader& r, const Field& block, bool requireSpeed) {
  const MapView view = r.map(block);
  r.checkKeys(view, kVehicleKeys, "");
  VehicleSpec v;
  if (const Field* f = view.find("plant")) v.plant = r.text(*f);
  const Field* speed = view.find("max_speed");
  if (requireSpeed && !speed) r.required(view, "max_speed");  // throws "missing"
  if (speed) {
    v.maxSpeed = r.positive(*speed);
    if (v.maxSpeed < map_limits::kMinSpeed || v.maxSpeed > map_limits::kMaxSpeed)
      r.fail(*speed, "must be in [" + formatNumber(map_limits::kMinSpeed) + ", " +
                         formatNumber(map_limits::kMaxSpeed) + "] m/s (got " +
                         speed->node.Scalar() + ")");
  }
  if (const Field* f = view.find("max_turn_rate")) v.maxTurnRate = r.nonNegative(*f);
  if (const Field* f = view.find("reverse")) v.reverse = r.boolean(*f);
  if (const Field* f = view.find("max_accel")) v.maxAccel = r.nonNegative(*f);
  if (const Field* f = view.find("realiser")) v.realiser = r.text(*f);
  if (const Field* f = view.find("look_ahead")) v.lookAhead = r.positive(*f);
  if (const Field* f = view.find("heading_gain")) v.headingGain = r.positive(*f);
  if (const Field* f = view.find("velocity_gain")) v.velocityGain = r.positive(*f);
  if (const Field* f = view.find("initial_heading")) {
    if (!(f->node.IsScalar() && f->node.Scalar() == "target")) v.initialHeading = r.number(*f);
  }
  if (const auto why = checkVehicle(v, view.order)) {
    const Field* at = view.find(why->first);
    r.fail(at ? *at : view.self, why->second);
  }
  return v;
}

}  // namespace hb
