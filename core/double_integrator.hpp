// DoubleIntegrator: a point mass in the plane, p'' = a, with state (p, v) = (x1, x2, v1, v2) in
// (m, m/s) and input the acceleration a in m/s^2, radially saturated to |a| <= a_max (the
// direction of a kept, as the single integrator keeps the direction of u). An optional speed
// bound v_max holds |v| <= v_max the way a drag-limited vehicle does: at |v| >= v_max the
// component of a that would speed the vehicle up is removed (turning and braking stay), so
// |v| cannot grow past v_max along a solution (up to the integrator's error in one step).
#pragma once

#include <cmath>
#include <stdexcept>

#include "core/plant.hpp"

namespace hb {

class DoubleIntegrator final : public Plant {
 public:
  // maxAccel (m/s^2) and maxSpeed (m/s): 0 or +inf = unbounded. Throws std::invalid_argument
  // for negative or NaN bounds.
  DoubleIntegrator(double maxAccel, double maxSpeed)
      : aMax_(unboundedIfZero(maxAccel, "max_accel")),
        vMax_(unboundedIfZero(maxSpeed, "max_speed")) {}
  int stateDim() const override { return 4; }
  int inputDim() const override { return 2; }
  int positionDim() const override { return 2; }
  std::string componentName(int i) const override {
    return i < 2 ? Plant::componentName(i) : "v" + std::to_string(i - 1);
  }
  void dynamics(const Vec& x, const Vec& u, Vec& xdot) const override {
    double a1 = u[0], a2 = u[1];
    const double an = std::hypot(a1, a2);
    if (an > aMax_) a1 *= aMax_ / an, a2 *= aMax_ / an;
    const double vn = std::hypot(x[2], x[3]);
    if (vn >= vMax_ && vn > 0) {
      const double outward = (a1 * x[2] + a2 * x[3]) / vn;
      if (outward > 0) a1 -= outward * x[2] / vn, a2 -= outward * x[3] / vn;
    }
    xdot.resize(4);
    xdot << x[2], x[3], a1, a2;
  }
  double maxAccel() const { return aMax_; }  // m/s^2, +inf when unbounded
  double maxSpeed() const { return vMax_; }  // m/s, +inf when unbounded

 private:
  static double unboundedIfZero(double b, const char* what) {
    if (!(b >= 0)) throw std::invalid_argument(std::string(what) + ": must be >= 0");
    return b == 0.0 ? INFINITY : b;
  }
  double aMax_, vMax_;
};

}  // namespace hb
