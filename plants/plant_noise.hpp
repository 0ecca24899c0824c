// PlantNoise: the measurement noise of a plant whose state is more than a position. y = x + e
// with e = (e_p, e_c): e_p (m) on the position components comes from a workspace noise model
// (zero, uniform, gaussian, binary, the Theorem 2.6 separatrix adversary, the mode-aware
// adversary) that sees, in place of the state, the decision point z = Z(x) of the true state
// and, for the mode-aware adversary, the workspace contender's own jump set; e_c on each further
// channel (a heading in rad, a velocity in m/s) is uniform in the channel's ball of radius
// eps_c, redrawn every tau seconds from its own seeded stream.
//
// Why the adversaries keep their meaning: the realisers move z by exactly e_p under position
// noise (plants/realiser.hpp), so the contender measures Z(x) + e_p (plus what heading noise
// adds through the look-ahead lever) - the adversary's attack on the decision boundary through
// the saddle of the contender's V, or on its jump set, is the planar one, made at the point the
// contender decides from.
//
// Where the realiser lags the contender (the double integrator's velocity loop), the Theorem 2.6
// adversary's boundary is the loop's own stable manifold in the full state, not the planar one:
// given the attacked saddle's unstable rate, the workspace model sees the realiser's side point
// (plants/realiser.hpp: sidePoint, z led by the velocity) in place of z. The unicycle's heading
// loop lags the same way across the flow (plants/heading_realiser.hpp).
#pragma once

#include <memory>
#include <vector>

#include "core/noise_model.hpp"
#include "core/rng.hpp"
#include "plants/realiser.hpp"

namespace hb {

class PlantNoise final : public NoiseModel {
 public:
  struct Channel {
    int first = 2, count = 1;
    double eps = 0.0;  // in the channel's unit
  };
  // `workspaceSystem` is the contender as a planar system (its jump set), for the mode-aware
  // adversary; `stateDim` the plant's; channels with eps = 0 are ignored; tau > 0 (s);
  // `rates` the attacked saddle's, for the side point (none: the model sees z).
  PlantNoise(std::unique_ptr<NoiseModel> workspace, std::shared_ptr<const Realiser> realiser,
             std::shared_ptr<const HybridSystem> workspaceSystem, int stateDim,
             std::vector<Channel> channels, double tau, SaddleRates rates = {});
  std::string name() const override { return workspace_->name(); }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem& system) override;
  double nextChangeTime() const override;
  void onTimeEvent(double t, const Vec& x, int q) override;
  bool hasStateEvent() const override { return workspace_->hasStateEvent(); }
  double stateEventValue(const Vec& x) const override {
    return workspace_->stateEventValue(seen(x));
  }
  void onStateEvent(double t, const Vec& x, int q) override;
  void onJump(double t, const Vec& x, int q) override;
  void reaim(const Vec& x, int q) override;

 private:
  // The point the workspace model reads: z = Z(x), or the side point for a lagging realiser
  // (given the contender's exact reference where the realiser reads it). Scratch members: the
  // event function runs every step, and must not allocate.
  const Vec& seen(const Vec& x) const {
    if (rates_.unstable > 0 && realiser_->sideReadsReference()) {
      realiser_->decisionPoint(x, z_);
      workspaceSystem_->flowMap(z_, q_, z_, w_);
    }
    realiser_->sidePoint(x, rates_, w_, seen_);
    return seen_;
  }
  void drawChannels();
  void compose();
  std::unique_ptr<NoiseModel> workspace_;
  std::shared_ptr<const Realiser> realiser_;
  std::shared_ptr<const HybridSystem> workspaceSystem_;
  int n_;
  std::vector<Channel> channels_;
  double tau_;
  SaddleRates rates_;
  int q_ = 0;  // the contender's mode, for its reference in seen()
  mutable Vec z_, w_, seen_;
  Vec ec_;  // the channels' part of e (zero on the position)
  double next_ = 0.0;
  long holds_ = 0, channelSwitches_ = 0;
  Rng rng_;
};

}  // namespace hb
