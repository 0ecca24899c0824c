#include "plants/vehicle_spec.hpp"

#include <cstdio>

namespace hb {

namespace {
std::string bound(const char* name, double v, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %.6g %s", name, v, unit);
  return buf;
}
}  // namespace

std::string describe(const VehicleSpec& v) {
  const std::string speed = v.bounded() ? bound("max_speed", v.maxSpeed, "m/s") : "unbounded";
  if (v.plant == "single_integrator") return speed;
  std::string s = v.plant + ", " + speed;
  if (v.plant == "unicycle") {
    s += ", " + (v.maxTurnRate > 0 ? bound("max_turn_rate", v.maxTurnRate, "rad/s")
                                   : std::string("turn rate unbounded"));
    if (!v.reverse) s += ", forward only";
  }
  if (v.plant == "double_integrator")
    s += ", " + (v.maxAccel > 0 ? bound("max_accel", v.maxAccel, "m/s^2")
                                : std::string("acceleration unbounded"));
  if (!v.realiser.empty()) s += ", realiser " + v.realiser;
  return s;
}

}  // namespace hb
