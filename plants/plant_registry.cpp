#include "plants/plant_registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plants/builtin_plants.hpp"

namespace hb {

PlantRegistry& PlantRegistry::global() {
  static PlantRegistry* r = [] {
    auto* reg = new PlantRegistry;
    registerSingleIntegrator(*reg);
    registerUnicycle(*reg);
    registerDoubleIntegrator(*reg);
    return reg;
  }();
  return *r;
}

void PlantRegistry::add(std::shared_ptr<const PlantType> type) {
  if (!type || find(type->name()))
    throw std::invalid_argument("PlantRegistry: null or duplicate plant");
  types_.push_back(std::move(type));
}

void PlantRegistry::remove(const std::string& name) {
  std::erase_if(types_, [&](const auto& t) { return t->name() == name; });
}

const PlantType* PlantRegistry::find(const std::string& name) const {
  for (const auto& t : types_)
    if (t->name() == name) return t.get();
  return nullptr;
}

std::vector<std::string> PlantRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& t : types_) n.push_back(t->name());
  return n;
}

std::string PlantRegistry::namesText() const {
  std::string s;
  for (const auto& t : types_) s += (s.empty() ? "" : ", ") + t->name();
  return s;
}

std::string PlantRegistry::namesText(int dimension) const {
  std::string s;
  for (const auto& t : types_) {
    const std::vector<int> d = t->dimensions();
    if (std::find(d.begin(), d.end(), dimension) != d.end())
      s += (s.empty() ? "" : ", ") + t->name();
  }
  return s;
}

VehicleProblem checkVehicle(const VehicleSpec& v, const std::vector<std::string>& presentKeys) {
  const PlantType* t = PlantRegistry::global().find(v.plant);
  if (!t)
    return std::make_pair(std::string("plant"), "unknown plant '" + v.plant + "' (known: " +
                                                    PlantRegistry::global().namesText() + ")");
  const std::vector<std::string> keys = t->keys();
  for (const std::string& k : presentKeys) {
    if (k == "plant" || k == "max_speed") continue;
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    std::string known = "plant, max_speed";
    for (const std::string& o : keys) known += ", " + o;
    return std::make_pair(
        k, "the " + v.plant + " plant has no such setting (it reads: " + known + ")");
  }
  // The readers set only the settings they were given a key for (checked above), but a spec
  // built in code may hold any name.
  for (const auto& [name, value] : v.settings.numbers())
    if (std::find(keys.begin(), keys.end(), name) == keys.end())
      return std::make_pair(name, "the " + v.plant + " plant has no such setting");
  if (!(v.maxSpeed >= 0) || !std::isfinite(v.maxSpeed))
    return std::make_pair(std::string("max_speed"), std::string("must be a finite number >= 0"));
  return t->check(v);
}

const PlantType& plantType(const VehicleSpec& v) {
  if (auto why = checkVehicle(v)) throw std::invalid_argument(why->first + ": " + why->second);
  return *PlantRegistry::global().find(v.plant);
}

std::shared_ptr<const Plant> buildPlant(const VehicleSpec& v, int dimension) {
  const PlantType& type = plantType(v);
  const std::vector<int> d = type.dimensions();
  if (std::find(d.begin(), d.end(), dimension) == d.end())
    throw std::invalid_argument(v.plant + ": no " + std::to_string(dimension) + "-D workspace");
  return type.plant(v, dimension);
}

std::shared_ptr<const Realiser> buildRealiser(const VehicleSpec& v) {
  return plantType(v).realiser(v);
}

VehicleProblem PlantType::check(const VehicleSpec& v) const {
  if (v.realiser.empty()) return std::nullopt;
  const std::vector<std::string> r = realisers();
  if (std::find(r.begin(), r.end(), v.realiser) != r.end()) return std::nullopt;
  std::string known;
  for (const std::string& o : r) known += (known.empty() ? "" : ", ") + o;
  return std::make_pair(std::string("realiser"), "unknown realiser '" + v.realiser + "' for the " +
                                                     name() + " plant (known: " + known + ")");
}

}  // namespace hb

namespace hb {

const std::vector<ParameterSpec>& PlantType::parameters() const {
  static const std::vector<ParameterSpec> none;
  return none;
}

std::vector<std::string> PlantType::keys() const {
  std::vector<std::string> k;
  if (readsRealiser()) k.push_back("realiser");
  for (const ParameterSpec& p : parameters()) k.push_back(p.name);
  return k;
}

double vehicleNumber(const PlantType& type, const VehicleSpec& v, const std::string& name) {
  const auto it = v.settings.numbers().find(name);
  if (it != v.settings.numbers().end()) return it->second;
  for (const ParameterSpec& p : type.parameters())
    if (p.name == name) return p.defaultValue;
  throw std::logic_error("the " + type.name() + " plant declares no setting '" + name + "'");
}

std::string describe(const VehicleSpec& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "max_speed %.6g m/s", v.maxSpeed);
  const std::string speed = v.bounded() ? std::string(buf) : "unbounded";
  if (v.plant == VehicleSpec{}.plant) return speed;  // the paper's x' = u: the bound says it all
  std::string s = v.plant + ", " + speed;
  if (const PlantType* t = PlantRegistry::global().find(v.plant)) s += t->describe(v);
  if (!v.realiser.empty()) s += ", realiser " + v.realiser;
  return s;
}

VehicleProblem checkVehicleNumber(const std::string& key, double value, bool zeroMeansUnbounded) {
  if (zeroMeansUnbounded && value == 0.0) return std::nullopt;
  if (std::isfinite(value) && value >= vehicle_limits::kMinBound &&
      value <= vehicle_limits::kMaxBound)
    return std::nullopt;
  char buf[160];
  std::snprintf(buf, sizeof buf, "must be %sin [%g, %g] (got %.10g)",
                zeroMeansUnbounded ? "0 (unbounded) or " : "", vehicle_limits::kMinBound,
                vehicle_limits::kMaxBound, value);
  return std::make_pair(key, std::string(buf));
}

}  // namespace hb
