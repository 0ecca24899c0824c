#include "core/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace hb {

double Integrator::advance(const FlowField& f, const Vec& x, double hMax, Vec& xNew) {
  if (s_.kind == IntegratorKind::kRK4) {
    // Interval ends one rounding error past a whole step are taken in one step, not two.
    const double h = hMax <= s_.step * (1.0 + 1e-9) ? hMax : s_.step;
    rk4(f, x, h, xNew);
    return h;
  }
  double h = std::min({hNext_, s_.maxStep, hMax});
  const bool clamped = h < std::min(hNext_, s_.maxStep);
  for (;;) {
    const double err = dopri(f, x, h, xNew);
    if (!std::isfinite(err)) {
      if (h <= s_.minStep) return h;  // the caller sees the non-finite state
      h *= 0.25;
      ++rejected_;
      continue;
    }
    // Standard controller with safety 0.9 and growth in [0.2, 5].
    const double factor = err == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0);
    if (err <= 1.0 || h <= s_.minStep) {
      // A step cut short by hMax (an event or a noise change ahead) says little about the
      // next one: keep the earlier proposal unless this step asks for a smaller one.
      if (!clamped || factor < 1.0) hNext_ = std::min(h * factor, s_.maxStep);
      return h;
    }
    ++rejected_;
    h = std::max(h * factor, s_.minStep);
  }
}

void Integrator::step(const FlowField& f, const Vec& x, double h, Vec& xNew) const {
  if (s_.kind == IntegratorKind::kRK4)
    rk4(f, x, h, xNew);
  else
    dopri(f, x, h, xNew);
}

void Integrator::rk4(const FlowField& f, const Vec& x, double h, Vec& xNew) const {
  const int n = static_cast<int>(x.size());
  Vec k1(n), k2(n), k3(n), k4(n);
  f(x, k1);
  f(x + 0.5 * h * k1, k2);
  f(x + 0.5 * h * k2, k3);
  f(x + h * k3, k4);
  xNew = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

double Integrator::dopri(const FlowField& f, const Vec& x, double h, Vec& xNew) const {
  // Dormand & Prince (1980), RK5(4)7M.
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                   b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  const int n = static_cast<int>(x.size());
  Vec k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n);
  f(x, k1);
  f(x + h * (a21 * k1), k2);
  f(x + h * (a31 * k1 + a32 * k2), k3);
  f(x + h * (a41 * k1 + a42 * k2 + a43 * k3), k4);
  f(x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), k5);
  f(x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
  xNew = x + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
  f(xNew, k7);
  const Vec err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = s_.atol + s_.rtol * std::max(std::abs(x[i]), std::abs(xNew[i]));
    const double r = err[i] / scale;
    sum += r * r;
  }
  return std::sqrt(sum / n);
}

}  // namespace hb
