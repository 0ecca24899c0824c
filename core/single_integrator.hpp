// SingleIntegrator: xdot = sat(u), the vehicle of Examples 5.1 and 5.2 (x in metres, u in m/s),
// with an optional speed bound v_max applied as a radial saturation,
//   sat(u) = u                      if |u| <= v_max,
//            u * v_max / |u|        otherwise.
// The saturation keeps the direction of u and scales it by a positive factor, so a closed loop's
// solutions trace the same paths as without the bound, only slower where |u| > v_max: the decrease
// of each V_q along them, the controller's sets C_c, D_c (functions of the measurement alone) and
// the points where jumps happen are unchanged (tests/test_vehicle.cpp checks it). v_max = 0 (or
// +inf) is the paper's unbounded x' = u.
#pragma once

#include <cmath>
#include <stdexcept>

#include "core/plant.hpp"

namespace hb {

class SingleIntegrator final : public Plant {
 public:
  // maxSpeed in m/s; 0 or +inf = unbounded. Throws std::invalid_argument if negative or NaN.
  explicit SingleIntegrator(int n, double maxSpeed = 0.0)
      : n_(n), maxSpeed_(maxSpeed == 0.0 ? INFINITY : maxSpeed) {
    if (!(maxSpeed >= 0)) throw std::invalid_argument("max_speed: must be >= 0");
  }
  int stateDim() const override { return n_; }
  int inputDim() const override { return n_; }
  // The bound in m/s, +inf when unbounded.
  double maxSpeed() const { return maxSpeed_; }
  void dynamics(const Vec& /*x*/, const Vec& u, Vec& xdot) const override {
    xdot = u;
    if (maxSpeed_ == INFINITY) return;
    const double n = u.norm();
    if (n > maxSpeed_) xdot *= maxSpeed_ / n;
  }

 private:
  int n_;
  double maxSpeed_;
};

}  // namespace hb
