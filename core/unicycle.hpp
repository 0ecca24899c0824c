// Unicycle: the kinematic unicycle (a differential drive, or a car at low speed),
//   x' = v cos(theta),  y' = v sin(theta),  theta' = omega,
// with state (x, y, theta) in (m, m, rad) and input (v, omega) in (m/s, rad/s), both clipped to
// the plant's bounds: v in [-v_max, v_max] (or [0, v_max] for a vehicle that cannot reverse),
// omega in [-omega_max, omega_max]. The clip is the actuator's: a realiser that wants the
// direction of its command kept scales (v, omega) itself before it gets here. Its position p =
// (x, y) is the centre of the vehicle's body disk, the point collisions are checked at. theta is
// not wrapped (the dynamics are 2 pi periodic in it; plots and realisers wrap).
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/plant.hpp"

namespace hb {

class Unicycle final : public Plant {
 public:
  // maxSpeed (m/s) and maxTurnRate (rad/s): 0 or +inf = unbounded; reverse: v may be negative.
  // Throws std::invalid_argument for negative or NaN bounds.
  Unicycle(double maxSpeed, double maxTurnRate, bool reverse)
      : vMax_(unboundedIfZero(maxSpeed, "max_speed")),
        wMax_(unboundedIfZero(maxTurnRate, "max_turn_rate")),
        vMin_(reverse ? -vMax_ : 0.0) {}
  int stateDim() const override { return 3; }
  int inputDim() const override { return 2; }
  int positionDim() const override { return 2; }
  std::string componentName(int i) const override {
    return i == 2 ? "theta" : Plant::componentName(i);
  }
  void dynamics(const Vec& x, const Vec& u, Vec& xdot) const override {
    const double v = std::clamp(u[0], vMin_, vMax_);
    const double w = std::clamp(u[1], -wMax_, wMax_);
    xdot.resize(3);
    xdot << v * std::cos(x[2]), v * std::sin(x[2]), w;
  }
  double maxSpeed() const { return vMax_; }     // m/s, +inf when unbounded
  double minSpeed() const { return vMin_; }     // m/s: -maxSpeed, or 0 without reverse
  double maxTurnRate() const { return wMax_; }  // rad/s, +inf when unbounded

 private:
  static double unboundedIfZero(double b, const char* what) {
    if (!(b >= 0)) throw std::invalid_argument(std::string(what) + ": must be >= 0");
    return b == 0.0 ? INFINITY : b;
  }
  double vMax_, wMax_, vMin_;
};

}  // namespace hb
