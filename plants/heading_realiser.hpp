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
//
// Its loop's stable manifold at a saddle of w is a surface in (x, y, theta), not the planar curve
// times every heading. Near a saddle where w = (-a x, mu y) in the eigenbasis (stable rate -a,
// unstable mu), approaching along the stable axis at speed v = a x with heading error psi: the
// slope eta = y / x obeys eta' = a (eta + psi) and psi' = k_omega (mu eta / a - psi), a linear
// system whose unstable eigenvalue is
//   lambda = ((a - k) + sqrt((a - k)^2 + 4 k (a + mu))) / 2,   k = k_omega,
// with left eigenvector ((lambda + k) / a, 1). So the side of a state is that of
// y + v psi / (lambda + k): the point p + v h(theta) / (lambda + k) (sidePoint, leadTime), v the
// speed the exact reference commands. At a = 0 (a flow of constant speed along the manifold)
// it is the double integrator's velocity-loop lead with k_v = k (velocity_tracking_realiser.hpp).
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
  bool sideReadsReference() const override { return true; }
  void sidePoint(const Vec& x, const SaddleRates& rates, const Vec& w, Vec& z) const override {
    const double lead = leadTime(rates);
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    const double v = lead > 0 ? std::clamp(c * w[0] + s * w[1], vMin_, vMax_) : 0.0;
    z.resize(2);
    z << x[0] + lead * v * c, x[1] + lead * v * s;
  }
  // 1 / (lambda + k_omega) (s) at a saddle of these rates; 0 without an unstable rate.
  double leadTime(const SaddleRates& rates) const {
    if (!(rates.unstable > 0)) return 0.0;
    const double a = std::max(0.0, -rates.stable), mu = rates.unstable;
    const double lambda = 0.5 * ((a - k_) + std::sqrt((a - k_) * (a - k_) + 4 * k_ * (a + mu)));
    return 1.0 / (lambda + k_);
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
