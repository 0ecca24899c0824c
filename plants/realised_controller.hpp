// RealisedController: a workspace contender (a Controller on the plane, output a reference
// velocity in m/s) made into a Controller of a plant through a Realiser. The contender's data
// (its flow and jump sets C_c, D_c, its jump map Q_c, its discontinuity surfaces, its Lyapunov
// functions) are evaluated at the decision point z = Z(y) of the measured state y, so the hybrid
// controller stays a hybrid system in the simulator's (C, F, D, G) sense on the plant's state;
// only its output passes through the realiser. The domain clearance is the contender's, divided
// by the realiser's Lipschitz constant: a step that moves x by less than it moves z by less than
// the contender's clearance.
#pragma once

#include <memory>

#include "core/closed_loop.hpp"
#include "plants/realiser.hpp"

namespace hb {

class RealisedController final : public Controller {
 public:
  RealisedController(std::shared_ptr<const Controller> workspace,
                     std::shared_ptr<const Realiser> realiser);
  std::string name() const override { return workspace_->name(); }
  int numModes() const override { return workspace_->numModes(); }
  void control(const Vec& y, int q, Vec& u) const override;
  double flowSetValue(const Vec& y, int q) const override {
    return workspace_->flowSetValue(z(y), q);
  }
  double jumpSetValue(const Vec& y, int q) const override {
    return workspace_->jumpSetValue(z(y), q);
  }
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override {
    workspace_->jumpModes(z(y), q, out);
  }
  int numDiscontinuities() const override { return workspace_->numDiscontinuities(); }
  double discontinuityValue(const Vec& y, int q, int i) const override {
    return workspace_->discontinuityValue(z(y), q, i);
  }
  int initialMode(const Vec& y0) const override { return workspace_->initialMode(z(y0)); }
  double domainClearance(const Vec& y, int q) const override {
    return workspace_->domainClearance(z(y), q) / realiser_->decisionLipschitz();
  }
  bool hasModeLyapunov() const override { return workspace_->hasModeLyapunov(); }
  double modeLyapunov(const Vec& y, int q) const override {
    return workspace_->modeLyapunov(z(y), q);
  }

  const Controller& workspace() const { return *workspace_; }
  const Realiser& realiser() const { return *realiser_; }

 private:
  Vec z(const Vec& y) const {
    Vec out(2);
    realiser_->decisionPoint(y, out);
    return out;
  }
  std::shared_ptr<const Controller> workspace_;
  std::shared_ptr<const Realiser> realiser_;
};

}  // namespace hb
