// LyapunovFunction: a C^1 function V on an open set O (V = +inf outside O) with its gradient,
// the building block of the paper's controllers: kappa = -grad V for a single integrator,
// and the family {V_q} of the hybrid controller of Section IV.
#pragma once

#include <limits>
#include <memory>

#include "core/vec.hpp"

namespace hb {

class LyapunovFunction {
 public:
  virtual ~LyapunovFunction() = default;
  virtual double value(const Vec& x) const = 0;
  // Writes grad V(x); only called where value(x) is finite.
  virtual void gradient(const Vec& x, Vec& g) const = 0;
  // V(x), and grad V(x) when V(x) is finite. Override when both share expensive work (a
  // distance query) so that a controller pays for it once.
  virtual double valueAndGradient(const Vec& x, Vec& g) const {
    const double v = value(x);
    if (v < std::numeric_limits<double>::infinity()) gradient(x, g);
    return v;
  }
  // The distance (units of x) from x to where V becomes +inf (the edge of O); +inf when O is
  // everything. The simulator bounds each step's travel by a fraction of it.
  virtual double domainClearance(const Vec& /*x*/) const {
    return std::numeric_limits<double>::infinity();
  }
};

// V(x) = scale * |x - center|^2 (Example 5.1: scale 1, centers A_1, A_2).
class QuadraticLyapunov final : public LyapunovFunction {
 public:
  QuadraticLyapunov(const Vec& center, double scale = 1.0) : c_(center), k_(scale) {}
  double value(const Vec& x) const override { return k_ * (x - c_).squaredNorm(); }
  void gradient(const Vec& x, Vec& g) const override { g = 2.0 * k_ * (x - c_); }
  const Vec& center() const { return c_; }

 private:
  Vec c_;
  double k_;
};

}  // namespace hb
