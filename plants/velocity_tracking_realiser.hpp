// VelocityTrackingRealiser: a double integrator (p, v) that tracks the contender's reference
// velocity at its position with a proportional velocity loop,
//   a = k_v (sat(w(p)) - v),      sat: the radial saturation to the plant's speed bound,
// and the plant's own radial saturation |a| <= a_max. It is the first step of a backstepping
// design without the feed-forward term dw/dp v (the contenders' fields are only piecewise
// smooth, and their jumps would put impulses into it): the position lags the reference by about
// 1/k_v seconds, and a vehicle at speed s needs s^2 / (2 a_max) metres to stop, which is how
// inertia carries it into a barrier (results/README.md, plants). z = p (Lipschitz constant 1);
// the contender sees the map's obstacles as they are.
#pragma once

#include <cmath>

#include "plants/realiser.hpp"

namespace hb {

class VelocityTrackingRealiser final : public Realiser {
 public:
  // k_v > 0 (1/s); maxSpeed (m/s), +inf = unbounded.
  VelocityTrackingRealiser(double gain, double maxSpeed) : k_(gain), vMax_(maxSpeed) {}
  std::string name() const override { return "velocity_tracking"; }
  void decisionPoint(const Vec& y, Vec& z) const override { z = y.head(2); }
  void realise(const Vec& y, const Vec& w, Vec& u) const override {
    double w0 = w[0], w1 = w[1];
    const double n = std::hypot(w0, w1);
    if (n > vMax_) w0 *= vMax_ / n, w1 *= vMax_ / n;
    u.resize(2);
    u << k_ * (w0 - y[2]), k_ * (w1 - y[3]);
  }
  Vec startState(const Vec& z0, double /*heading*/) const override {
    Vec x = Vec::Zero(4);
    x.head(2) = z0.head(2);
    return x;
  }

 private:
  double k_, vMax_;
};

}  // namespace hb
