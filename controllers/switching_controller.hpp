// SwitchingController: the pure (discontinuous) state feedback of Example 5.1,
//   u = kappa_b(y) if s(y) >= 0, else kappa_a(y),   kappa_i = -grad V_i,
// with s the signed value of a DecisionBoundary (Example 5.1: s(y) = y_1, a = A_1, b = A_2).
// One mode, C everything, D empty: it has no memory, which is what Theorem 2.6 exploits. The
// decision boundary is declared as a flow-map discontinuity so the integrator restarts on it.
#pragma once

#include <memory>
#include <string>

#include "controllers/lyapunov_function.hpp"
#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"

namespace hb {

class SwitchingController final : public Controller {
 public:
  SwitchingController(std::shared_ptr<const LyapunovFunction> va,
                      std::shared_ptr<const LyapunovFunction> vb,
                      std::shared_ptr<const DecisionBoundary> boundary)
      : va_(std::move(va)), vb_(std::move(vb)), s_(std::move(boundary)) {}

  std::string name() const override { return "switching"; }
  void control(const Vec& y, int, Vec& u) const override {
    (s_->signedValue(y) >= 0.0 ? vb_ : va_)->gradient(y, u);
    u = -u;
  }
  int numDiscontinuities() const override { return 1; }
  double discontinuityValue(const Vec& y, int, int) const override { return s_->signedValue(y); }

 private:
  std::shared_ptr<const LyapunovFunction> va_, vb_;
  std::shared_ptr<const DecisionBoundary> s_;
};

}  // namespace hb
