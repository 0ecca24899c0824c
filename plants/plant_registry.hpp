// PlantRegistry: every PlantType by name. The suite loader, the map loader (`vehicle:` blocks),
// the command line (`--plant`) and `hybridbench plants` read it; nothing above it switches on a
// plant's name. Built-in plants register in plant_registry.cpp; a test or an embedding program
// may add its own with PlantRegistry::global().add().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plants/plant_type.hpp"

namespace hb {

class PlantRegistry {
 public:
  static PlantRegistry& global();
  // Throws std::invalid_argument for a duplicate name.
  void add(std::shared_ptr<const PlantType> type);
  // Removes a plant added by add() (tests that register their own clean up with it).
  void remove(const std::string& name);
  const PlantType* find(const std::string& name) const;  // nullptr if unknown
  std::vector<std::string> names() const;                // registration order
  // "single_integrator, unicycle, double_integrator"
  std::string namesText() const;
  // The plants with a workspace of `dimension`, as namesText gives them.
  std::string namesText(int dimension) const;

 private:
  std::vector<std::shared_ptr<const PlantType>> types_;
};

// The plant's type, or a refusal naming the field: ("plant", "unknown plant 'X' (known: ...)"),
// or a key the plant does not read, or the type's own check. `presentKeys` are the `vehicle:`
// keys the spec was read from (empty: not from a file, no key check).
VehicleProblem checkVehicle(const VehicleSpec& v, const std::vector<std::string>& presentKeys = {});

// The spec's plant and realiser; throw std::invalid_argument for a spec checkVehicle refuses.
// buildPlant also throws for a workspace dimension the plant does not have.
std::shared_ptr<const Plant> buildPlant(const VehicleSpec& v, int dimension = 2);
std::shared_ptr<const Realiser> buildRealiser(const VehicleSpec& v);
const PlantType& plantType(const VehicleSpec& v);

// How result files name the vehicle: "unbounded", "max_speed 2 m/s", or for other plants
// "unicycle, max_speed 2 m/s, max_turn_rate 4 rad/s" (the plant's own describe()), with the
// realiser when one was chosen.
std::string describe(const VehicleSpec& v);

// The bounds every plant's `vehicle:` block may give (m/s, rad/s, m/s^2, m, 1/s).
namespace vehicle_limits {
inline constexpr double kMinBound = 1e-3;
inline constexpr double kMaxBound = 1e3;
}  // namespace vehicle_limits

}  // namespace hb
