// VelocityTrackingRealiser: a double integrator (p, v) that tracks the contender's reference
// velocity at its position with a proportional velocity loop,
//   a = k_v (sat(w(p)) - v),      sat: the radial saturation to the plant's speed bound,
// and the plant's own radial saturation |a| <= a_max. It is the first step of a backstepping
// design without the feed-forward term dw/dp v (the contenders' fields are only piecewise
// smooth, and their jumps would put impulses into it): the position lags the reference by about
// 1/k_v seconds, and a vehicle at speed s needs s^2 / (2 a_max) metres to stop, which is how
// inertia carries it into a barrier (results/README.md, plants). z = p (Lipschitz constant 1);
// the contender sees the map's obstacles as they are.
//
// Its loop's stable manifold at a saddle of w is a hypersurface of the state (p, v) in R^4, not
// the planar one times the velocities: at rest near a saddle where dw/dp has the unstable
// eigenvalue mu > 0 with left eigenvector omega, the linearised loop p' = v, v' = k_v (J p - v)
// has the unstable eigenvalue lambda = (-k_v + sqrt(k_v^2 + 4 k_v mu)) / 2 with left eigenvector
// ((lambda + k_v) omega, omega), so the side of a state is that of the point
// p + v / (lambda + k_v) (sidePoint), and s = omega . (p + v / (lambda + k_v) - p*) obeys
// s' = lambda (s + omega . e) under position noise e - the planar adversary's equation.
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
  void sidePoint(const Vec& x, const SaddleRates& rates, const Vec& /*w*/, Vec& z) const override {
    const double lead = leadTime(rates.unstable);
    z.resize(2);
    z << x[0] + lead * x[2], x[1] + lead * x[3];
  }
  // 1 / (lambda + k_v) (s): how far ahead of p its velocity carries the decision; 0 for mu <= 0.
  double leadTime(double unstableRate) const {
    if (!(unstableRate > 0)) return 0.0;
    const double lambda = 0.5 * (-k_ + std::sqrt(k_ * k_ + 4 * k_ * unstableRate));
    return 1.0 / (lambda + k_);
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
