// GradientController: the steepest-descent feedback u = -grad V(y) of a single LyapunovFunction
// (Example 5.2's single-barrier controller), optionally saturated to |u| <= maxSpeed (m/s).
// One mode, C everything, D empty: a pure state feedback, as Theorem 2.6 considers. Where V(y)
// is infinite (the measurement lies inside an obstacle, which noise can cause) the gradient is
// not defined; the controller then drives straight out along `escape(y)` at maxSpeed (or at
// 1 m/s without saturation), which keeps u bounded and the closed loop defined. With `normalise`
// the feedback is u = -maxSpeed grad V / |grad V| (0 where grad V = 0): the same paths at a
// constant speed, for V whose gradient is tiny where it matters (navigation functions).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "controllers/lyapunov_function.hpp"
#include "core/closed_loop.hpp"

namespace hb {

class GradientController final : public Controller {
 public:
  using Escape = std::function<void(const Vec& y, Vec& direction)>;
  GradientController(std::string name, std::shared_ptr<const LyapunovFunction> v,
                     double maxSpeed = 0.0, Escape escape = {}, bool normalise = false);
  std::string name() const override { return name_; }
  void control(const Vec& y, int q, Vec& u) const override;
  double domainClearance(const Vec& y, int /*q*/) const override { return v_->domainClearance(y); }
  const LyapunovFunction& lyapunov() const { return *v_; }

 private:
  std::string name_;
  std::shared_ptr<const LyapunovFunction> v_;
  double maxSpeed_;  // <= 0: no saturation
  Escape escape_;
  bool normalise_;  // u = -maxSpeed grad V / |grad V|
};

}  // namespace hb
