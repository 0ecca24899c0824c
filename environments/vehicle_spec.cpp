#include "environments/vehicle_spec.hpp"

#include <cstdio>

namespace hb {

std::string describe(const VehicleSpec& v) {
  if (!v.bounded()) return "unbounded";
  char buf[48];
  std::snprintf(buf, sizeof buf, "max_speed %.6g m/s", v.maxSpeed);
  return buf;
}

}  // namespace hb
