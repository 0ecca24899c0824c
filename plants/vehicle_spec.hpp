// VehicleSpec: the vehicle every contender of a suite cell drives, as plain data - a map's
// `vehicle:` block, overridden by the suite's (see suite/suite_spec.hpp) and by the command line
// (`--plant`, `--max-speed`, ...). The plant (plants/plant_registry.hpp lists them) and its input
// bounds are the properties every contender's output is held to, by the plant itself, so no
// contender can outrun another; the realiser says how a workspace contender's reference velocity
// becomes the plant's input (plants/realiser.hpp). Metres, seconds, radians.
//
//   vehicle: {plant: single_integrator, max_speed: 2}
//   vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, reverse: false,
//             realiser: look_ahead, look_ahead: 0.1, heading_gain: 4, initial_heading: target}
//   vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}
#pragma once

#include <optional>
#include <string>

namespace hb {

struct VehicleSpec {
  double maxSpeed = 0.0;  // m/s, > 0; 0 = unbounded (the paper's x' = u)
  std::string plant = "single_integrator";
  double maxTurnRate = 0.0;   // unicycle: |omega| bound, rad/s; 0 = unbounded
  bool reverse = true;        // unicycle: v in [-max_speed, max_speed]; false: [0, max_speed]
  double maxAccel = 0.0;      // double integrator: |a| bound, m/s^2; 0 = unbounded
  std::string realiser;       // "" = the plant's default (plants/plant_registry.hpp)
  double lookAhead = 0.1;     // unicycle look_ahead realiser: l, m, > 0
  double headingGain = 4.0;   // unicycle heading realiser: k_omega, 1/s, > 0
  double velocityGain = 5.0;  // double integrator velocity tracking: k_v, 1/s, > 0
  // Unicycle: the heading at t = 0 (rad); none = facing the target from the start.
  std::optional<double> initialHeading;
  bool bounded() const { return maxSpeed > 0; }
  // The single integrator bounded at `maxSpeed` m/s (0 = unbounded).
  static VehicleSpec singleIntegrator(double maxSpeed) {
    VehicleSpec v;
    v.maxSpeed = maxSpeed;
    return v;
  }
};

// How result files name the vehicle: "unbounded", "max_speed 2 m/s", or for other plants
// "unicycle, max_speed 2 m/s, max_turn_rate 4 rad/s, look_ahead 0.1 m".
std::string describe(const VehicleSpec& v);

}  // namespace hb
