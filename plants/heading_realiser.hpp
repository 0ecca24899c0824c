// HeadingRealiser: a unicycle (x, y, theta) that follows the reference velocity w at its body
// position by heading alignment,
//   v = clip(<w, (cos theta, sin theta)>, v_min, v_max),
//   omega = clip(k_omega * wrap(atan2(w) - theta), -omega_max, omega_max)   (0 where w = 0),
// driving along w only as far as it faces it and turning towards it at rate k_omega. The
// contender sees the body position (z = (x, y), Lipschitz constant 1) and the map's obstacles
// as they are: unlike the look-ahead point, nothing guarantees that the body follows the
// contender's flow lines, so a turn can carry it off them (the plants suite measures it).
// The usual "turn towards the field" realisation of a planar vector field on a unicycle (e.g.
// Pathak and Agrawal, IEEE T-RO 2005, Section III; Lindemann and LaValle, 2006).
#pragma once

#include <algorithm>
#include <cmath>

#include "plants/realiser.hpp"

namespace hb {

class HeadingRealiser final : public Realiser {
 public:
  // k_omega > 0 (1/s); bounds as the plant's (+inf = unbounded, minSpeed 0 or -max).
  HeadingRealiser(double gain, double maxSpeed, double minSpeed, double maxTurnRate)
      : k_(gain), vMax_(maxSpeed), vMin_(minSpeed), wMax_(maxTurnRate) {}
  std::string name() const override { return "heading"; }
  void decisionPoint(const Vec& y, Vec& z) const override { z = y.head(2); }
  void realise(const Vec& y, const Vec& w, Vec& u) const override {
    const double c = std::cos(y[2]), s = std::sin(y[2]);
    const double v = std::clamp(c * w[0] + s * w[1], vMin_, vMax_);
    double omega = 0.0;
    if (w[0] != 0 || w[1] != 0) {
      const double err = std::remainder(std::atan2(w[1], w[0]) - y[2], 2 * M_PI);
      omega = std::clamp(k_ * err, -wMax_, wMax_);
    }
    u.resize(2);
    u << v, omega;
  }
  Vec startState(const Vec& z0, double heading) const override {
    Vec x(3);
    x << z0[0], z0[1], heading;
    return x;
  }

 private:
  double k_, vMax_, vMin_, wMax_;
};

}  // namespace hb
