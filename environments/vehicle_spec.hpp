// VehicleSpec: the vehicle every contender of a suite cell drives, as plain data - a map's
// `vehicle:` block, overridden by the suite's (see suite/suite_spec.hpp) and by `--max-speed` on
// the command line. Today the plant is the single integrator x' = sat(u)
// (core/single_integrator.hpp); the speed bound is the one property every contender's output
// is held to, by the plant itself, so no contender can outrun another. Metres per second.
#pragma once

#include <string>

namespace hb {

struct VehicleSpec {
  double maxSpeed = 0.0;  // m/s, > 0; 0 = unbounded (the paper's x' = u)
  bool bounded() const { return maxSpeed > 0; }
};

// "unbounded" or the bound with its unit, e.g. "max_speed 2 m/s": how result files name it.
std::string describe(const VehicleSpec& v);

}  // namespace hb
