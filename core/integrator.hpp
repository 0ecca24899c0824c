// Integrators of the flow xdot = F(x, q, x + e) on one flow interval, where q and e are constant.
//
// Two methods: classical fixed-step RK4 (order 4, the reference for convergence tests) and the
// Dormand-Prince 5(4) embedded pair with error control (rtol, atol per component, mixed RMS norm).
// Both offer step(h), one step of exactly h, which the event locator calls to evaluate the state
// at any time inside the last step without interpolation error beyond the method's own.
#pragma once

#include "core/hybrid_system.hpp"
#include "core/vec.hpp"

namespace hb {

// The right-hand side on one flow interval: F(x, q, x + e) with q and e frozen.
class FlowField {
 public:
  FlowField(const HybridSystem& system, int q, const Vec& e) : sys_(system), q_(q), e_(e) {}
  void operator()(const Vec& x, Vec& xdot) const {
    ++evaluations_;
    sys_.flowMap(x, q_, x + e_, xdot);
  }
  long evaluations() const { return evaluations_; }

 private:
  const HybridSystem& sys_;
  int q_;
  const Vec& e_;
  mutable long evaluations_ = 0;
};

enum class IntegratorKind { kRK4, kDormandPrince };

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::kRK4;
  double step = 1e-2;      // RK4: the step; Dormand-Prince: the first trial step
  double maxStep = 0.1;    // Dormand-Prince: largest step
  double minStep = 1e-12;  // Dormand-Prince: below this the step is taken regardless of error
  double rtol = 1e-8;
  double atol = 1e-10;
};

class Integrator {
 public:
  explicit Integrator(const IntegratorSettings& s) : s_(s), hNext_(s.step) {}

  // Advances x by an accepted step no longer than hMax. Returns the step taken.
  double advance(const FlowField& f, const Vec& x, double hMax, Vec& xNew);

  // One step of exactly h (no error control).
  void step(const FlowField& f, const Vec& x, double h, Vec& xNew) const;

  long rejectedSteps() const { return rejected_; }
  const IntegratorSettings& settings() const { return s_; }

 private:
  void rk4(const FlowField& f, const Vec& x, double h, Vec& xNew) const;
  // Returns the scaled error norm of the embedded pair; writes the 5th-order solution.
  double dopri(const FlowField& f, const Vec& x, double h, Vec& xNew) const;

  IntegratorSettings s_;
  double hNext_;
  long rejected_ = 0;
};

}  // namespace hb
