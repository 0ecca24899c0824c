// VehicleSpec: the vehicle every contender of a suite cell drives, as plain data - a map's
// `vehicle:` block, overridden by the suite's (see suite/suite_spec.hpp) and by the command line
// (`--plant`, `--max-speed`, ...). The plant (plants/plant_registry.hpp lists them) and its input
// bounds are the properties every contender's output is held to, by the plant itself, so no
// contender can outrun another; the realiser says how a workspace contender's reference velocity
// becomes the plant's input (plants/realiser.hpp). Every plant reads `plant`, `max_speed` and
// `realiser`; the rest are the plant's own settings, declared by its PlantType
// (plant_type.hpp, `parameters()`) and held here by name. Metres, seconds, radians.
//
//   vehicle: {plant: single_integrator, max_speed: 2}
//   vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, reverse: false,
//             realiser: look_ahead, look_ahead: 0.1, heading_gain: 4, initial_heading: target}
//   vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}
#pragma once

#include <string>

#include "core/parameter_values.hpp"

namespace hb {

struct VehicleSpec {
  double maxSpeed = 0.0;  // m/s, > 0; 0 = unbounded (the paper's x' = u)
  std::string plant = "single_integrator";
  std::string realiser;  // "" = the plant's default (plants/plant_registry.hpp)
  // The plant's own settings that were given (max_turn_rate, look_ahead, ...), by name; unset
  // ones take the plant's declared default (vehicleNumber in plant_registry.hpp reads both).
  ParameterValues settings;
  bool bounded() const { return maxSpeed > 0; }
  // The single integrator bounded at `maxSpeed` m/s (0 = unbounded).
  static VehicleSpec singleIntegrator(double maxSpeed) {
    VehicleSpec v;
    v.maxSpeed = maxSpeed;
    return v;
  }
};

}  // namespace hb
