// readVehicle: a `vehicle:` block of a map or a suite file as a VehicleSpec, checked against the
// plant registry (plants/plant_registry.hpp): an unknown plant lists the known ones, a key the
// plant does not read names the keys it does, and every bound is refused with its range. The
// keys are `plant`, `max_speed`, `realiser` and the settings the plants declare
// (PlantType::parameters); `initial_heading` is radians or `target`. Throws FileError
// `FILE:LINE: FIELD: reason`.
#pragma once

#include "environments/yaml_fields.hpp"
#include "plants/vehicle_spec.hpp"

namespace hb {

// `requireSpeed`: max_speed must be given (suites say the bound explicitly).
VehicleSpec readVehicle(const YamlReader& reader, const Field& block, bool requireSpeed);

}  // namespace hb
