// NearestSaddleNoise: a saddle-aimed noise model (the Theorem 2.6 adversary, binary noise across
// a stable manifold) on a closed loop with several saddles. It holds one model per saddle and
// lets the one whose saddle is nearest the state's decision point set e: the adversary attacks
// the decision boundary the state is at, not the one its trial started nearest. A trial that
// leaves one obstacle's saddle behind and meets another's stable manifold is attacked there.
//
// Which model is in force changes only when another saddle is nearer than the current one by
// the hysteresis h > 0 (m): a state event on min_j |z - s_j| - |z - s_a| + h, which is
// 2-Lipschitz in z, so a state moving at bounded speed switches finitely often on bounded
// intervals. Every part sees every time event and jump (their hold times and channel streams
// stay in step, so the parts' random channels agree); only the active part's state events are
// watched, and a part coming into force re-reads the state (NoiseModel::reaim). Units of x.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/noise_model.hpp"

namespace hb {

class NearestSaddleNoise final : public NoiseModel {
 public:
  struct Part {
    Vec saddle;  // in the decision point's coordinates (m)
    std::unique_ptr<NoiseModel> model;
  };
  // z = Z(x): the decision point of the state x, written into z without allocating.
  using Locate = std::function<void(const Vec& x, Vec& z)>;
  // Throws std::invalid_argument for no parts, a null model, parts of different eps, a
  // hysteresis that is not finite and > 0, or no locator.
  NearestSaddleNoise(std::vector<Part> parts, Locate locate, double hysteresis);
  std::string name() const override { return parts_.front().model->name(); }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem& system) override;
  double nextChangeTime() const override;
  void onTimeEvent(double t, const Vec& x, int q) override;
  bool hasStateEvent() const override { return true; }
  double stateEventValue(const Vec& x) const override;
  void onStateEvent(double t, const Vec& x, int q) override;
  void onJump(double t, const Vec& x, int q) override;
  void reaim(const Vec& x, int q) override;

  int active() const { return active_; }
  long handovers() const { return handovers_; }

 private:
  // min over j != active of |z - s_j| - |z - s_active| + h: <= 0 once another saddle is nearer
  // by h.
  double handoverValue(const Vec& x) const;
  int nearest(const Vec& x) const;
  void adopt();  // e = the active part's e, counting a change
  std::vector<Part> parts_;
  Locate locate_;
  double h_;
  int active_ = 0;
  long handovers_ = 0;
  mutable Vec z_;  // scratch: the event function runs every step and must not allocate
};

}  // namespace hb
