#include "environments/vehicle_reader.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "environments/map_limits.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

// The keys a `vehicle:` block may hold: every plant's, in registration order. Whether the named
// plant reads one is checkVehicle's to say (with the keys it does read).
std::vector<std::string> vehicleKeys() {
  std::vector<std::string> keys = {"plant", "max_speed", "realiser"};
  for (const std::string& plant : PlantRegistry::global().names())
    for (const ParameterSpec& p : PlantRegistry::global().find(plant)->parameters())
      if (std::find(keys.begin(), keys.end(), p.name) == keys.end()) keys.push_back(p.name);
  return keys;
}

// The declaration of setting `key` by the block's plant, else by the first plant declaring it
// (so that the value is still read with its type before checkVehicle refuses the key).
const ParameterSpec* declaration(const std::string& plant, const std::string& key) {
  const PlantRegistry& r = PlantRegistry::global();
  std::vector<std::string> order = {plant};
  for (const std::string& n : r.names()) order.push_back(n);
  for (const std::string& n : order)
    if (const PlantType* t = r.find(n))
      for (const ParameterSpec& p : t->parameters())
        if (p.name == key) return &p;
  return nullptr;
}

// One setting's value, read with its declared type and lower end.
double settingValue(const YamlReader& r, const Field& f, const ParameterSpec& p) {
  if (p.type == ParameterType::kBool) return r.boolean(f) ? 1.0 : 0.0;
  if (p.lo == 0 && p.loOpen) return r.positive(f);
  if (p.lo == 0) return r.nonNegative(f);
  return r.number(f);
}

}  // namespace

VehicleSpec readVehicle(const YamlReader& r, const Field& block, bool requireSpeed) {
  const MapView view = r.map(block);
  r.checkKeys(view, vehicleKeys(), "");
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
  if (const Field* f = view.find("realiser")) v.realiser = r.text(*f);
  for (const std::string& key : view.order) {
    const ParameterSpec* p = declaration(v.plant, key);
    if (!p) continue;  // plant, max_speed, realiser
    const Field& f = *view.find(key);
    // `initial_heading: target`: the unicycle's default (facing the target) written out.
    if (f.node.IsScalar() && f.node.Scalar() == "target" && p->type == ParameterType::kReal)
      continue;
    v.settings.set(key, settingValue(r, f, *p));
  }
  if (const auto why = checkVehicle(v, view.order)) {
    const Field* at = view.find(why->first);
    r.fail(at ? *at : view.self, why->second);
  }
  return v;
}

}  // namespace hb
