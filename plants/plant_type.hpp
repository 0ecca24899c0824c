// PlantType: one kind of vehicle dynamics the suite can run every workspace contender on - its
// name in `vehicle: {plant: NAME}` and `--plant NAME`, its own `vehicle:` settings declared as
// ParameterSpecs (name, unit, default, doc: the map and suite readers, the command line's
// --NAME flags and `hybridbench plants` read them), its realisers (the first is its default),
// the plant and realiser built from a VehicleSpec, and the noise channels its state has besides
// the position (a heading in rad, a velocity in m/s). One file per plant (plants/*_plant.cpp)
// and one line in plant_registry.cpp; plants/README.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/parameter_spec.hpp"
#include "core/plant.hpp"
#include "plants/realiser.hpp"
#include "plants/vehicle_spec.hpp"

namespace hb {

// Noise on state components other than the position: `NAME_eps` in a suite's noise entry (and
// `--NAME-eps` on the command line) bounds it, in `unit`, on components [first, first + count).
struct NoiseChannel {
  std::string name;  // "heading", "velocity"
  std::string unit;  // "rad", "m/s"
  int first = 2;
  int count = 1;
};

// A refusal of a vehicle: the `vehicle:` key at fault and why.
using VehicleProblem = std::optional<std::pair<std::string, std::string>>;

class PlantType {
 public:
  virtual ~PlantType() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;
  // The plant's own `vehicle:` settings besides `plant`, `max_speed` and `realiser`. Real and
  // bool settings only; a real one may leave its default to a note ("facing the target"), and
  // is then unset unless given.
  virtual const std::vector<ParameterSpec>& parameters() const;
  // Whether `realiser:` may be given (false where there is only the direct one).
  virtual bool readsRealiser() const { return true; }
  // The `vehicle:` keys besides `plant` and `max_speed`: `realiser` (if read), then parameters().
  std::vector<std::string> keys() const;
  // How result files name the plant's own settings after "plant, max_speed ...": for example
  // ", max_turn_rate 4 rad/s, forward only"; "" for none.
  virtual std::string describe(const VehicleSpec& /*v*/) const { return ""; }
  virtual std::vector<std::string> realisers() const = 0;  // the first is the default
  virtual std::vector<NoiseChannel> noiseChannels() const { return {}; }
  // Names of the state components, as result files write them.
  virtual std::vector<std::string> stateNames() const = 0;
  // Plant-specific checks of a spec whose plant is this one (ranges, realiser names).
  virtual VehicleProblem check(const VehicleSpec& v) const;
  // The workspace dimensions the plant moves in: 2 (the plane) for every plant, 3 for those
  // that also move in space (a map's `dimension: 3`).
  virtual std::vector<int> dimensions() const { return {2}; }
  // The plant in a workspace of `dimension` (one of dimensions(), checked by the registry).
  virtual std::shared_ptr<const Plant> plant(const VehicleSpec& v, int dimension) const = 0;
  virtual std::shared_ptr<const Realiser> realiser(const VehicleSpec& v) const = 0;
};

}  // namespace hb

namespace hb {

// A bound or gain of a `vehicle:` block: finite and in [1e-3, 1e3] (plants/plant_registry.hpp's
// vehicle_limits), or 0 where `zeroMeansUnbounded`.
VehicleProblem checkVehicleNumber(const std::string& key, double value, bool zeroMeansUnbounded);

// A plant setting of `v`: the value given in v.settings, else the plant's declared default.
// Throws std::logic_error for a name the plant does not declare.
double vehicleNumber(const PlantType& type, const VehicleSpec& v, const std::string& name);

}  // namespace hb
