// LookAheadRealiser: a unicycle (x, y, theta) steered by the velocity of the point l metres ahead
// of it, z = (x, y) + l (cos theta, sin theta). Since
//   z' = R(theta) [v; l omega],   R(theta) the rotation by theta,
// the map (v, omega) -> z' is invertible for l > 0 (a near-identity diffeomorphism of the state
// as l -> 0), and the realiser sets [v; l omega] = R(theta)^T w, so z' = w exactly while the
// bounds allow: z is a single integrator. Past a bound it scales (v, omega) by one factor, so z'
// keeps the direction of w (the single integrator's radial saturation); a vehicle that cannot
// reverse stops (v = 0) and only turns when w points behind it. The contender sees obstacles
// inflated by l: z at clearance >= 0 from them puts the body, l behind z, at clearance >= 0.
//
// Lipschitz constant of z in the state (x, y, theta): sqrt(1 + l^2). Source: the standard
// "look-ahead" or "hand position" feedback linearisation (Lawton, Beard, Young, IEEE T-RA 2003;
// d'Andrea-Novel, Bastin, Campion, ICRA 1991).
#pragma once

#include <algorithm>
#include <cmath>

#include "plants/realiser.hpp"

namespace hb {

class LookAheadRealiser final : public Realiser {
 public:
  // l > 0 (m); bounds as the plant's (core/unicycle.hpp): +inf = unbounded, minSpeed 0 or -max.
  LookAheadRealiser(double lookAhead, double maxSpeed, double minSpeed, double maxTurnRate)
      : l_(lookAhead), vMax_(maxSpeed), vMin_(minSpeed), wMax_(maxTurnRate) {}
  std::string name() const override { return "look_ahead"; }
  void decisionPoint(const Vec& y, Vec& z) const override {
    z.resize(2);
    z << y[0] + l_ * std::cos(y[2]), y[1] + l_ * std::sin(y[2]);
  }
  void realise(const Vec& y, const Vec& w, Vec& u) const override {
    const double c = std::cos(y[2]), s = std::sin(y[2]);
    double v = c * w[0] + s * w[1];
    double omega = (-s * w[0] + c * w[1]) / l_;
    if (v < 0 && vMin_ == 0) v = 0;  // forward only: no direction to keep, turn in place
    double k = 1.0;
    if (v > vMax_) k = std::min(k, vMax_ / v);
    if (v < vMin_) k = std::min(k, vMin_ / v);
    if (std::abs(omega) > wMax_) k = std::min(k, wMax_ / std::abs(omega));
    u.resize(2);
    u << k * v, k * omega;
  }
  double inflation() const override { return l_; }
  double decisionLipschitz() const override { return std::sqrt(1 + l_ * l_); }
  Vec startState(const Vec& z0, double heading) const override {
    Vec x(3);
    x << z0[0] - l_ * std::cos(heading), z0[1] - l_ * std::sin(heading), heading;
    return x;
  }
  double lookAhead() const { return l_; }

 private:
  double l_, vMax_, vMin_, wMax_;
};

}  // namespace hb
