#include "plants/plant_noise.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

PlantNoise::PlantNoise(std::unique_ptr<NoiseModel> workspace,
                       std::shared_ptr<const Realiser> realiser,
                       std::shared_ptr<const HybridSystem> workspaceSystem, int stateDim,
                       std::vector<Channel> channels, double tau, SaddleRates rates)
    : NoiseModel(workspace ? workspace->eps() : 0.0),
      workspace_(std::move(workspace)),
      realiser_(std::move(realiser)),
      workspaceSystem_(std::move(workspaceSystem)),
      n_(stateDim),
      tau_(tau),
      rates_(rates) {
  if (!workspace_ || !realiser_ || !workspaceSystem_)
    throw std::invalid_argument("PlantNoise: null part");
  if (!(tau_ > 0)) throw std::invalid_argument("PlantNoise: tau must be > 0");
  for (const Channel& c : channels) {
    if (c.first < 2 || c.count < 1 || c.first + c.count > n_)
      throw std::invalid_argument("PlantNoise: channel outside the state");
    if (c.eps > 0) channels_.push_back(c);
  }
}

void PlantNoise::reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem&) {
  q_ = q0;
  workspace_->reset(seen(x0), q0, seed, *workspaceSystem_);
  // Stream 7 of the trial's noise seed: independent of the workspace model's draws, so adding
  // heading noise leaves the position noise sequence as it was.
  rng_.reseed(deriveSeed(seed, 7));
  ec_ = Vec::Zero(n_);
  holds_ = 0;
  channelSwitches_ = 0;
  next_ = channels_.empty() ? std::numeric_limits<double>::infinity() : tau_;
  if (!channels_.empty()) drawChannels();
  compose();
}

double PlantNoise::nextChangeTime() const {
  return std::min(workspace_->nextChangeTime(), next_);
}

void PlantNoise::onTimeEvent(double t, const Vec& x, int q) {
  q_ = q;
  if (workspace_->nextChangeTime() <= t) workspace_->onTimeEvent(t, seen(x), q);
  if (next_ <= t) {
    drawChannels();
    ++channelSwitches_;
    next_ = static_cast<double>(++holds_ + 1) * tau_;
  }
  compose();
}

void PlantNoise::onStateEvent(double t, const Vec& x, int q) {
  q_ = q;
  workspace_->onStateEvent(t, seen(x), q);
  compose();
}

void PlantNoise::onJump(double t, const Vec& x, int q) {
  q_ = q;
  workspace_->onJump(t, seen(x), q);
  compose();
}

void PlantNoise::reaim(const Vec& x, int q) {
  q_ = q;
  workspace_->reaim(seen(x), q);
  compose();
}

// Uniform in the channel's closed ball: a direction from normals, a radius eps u^(1/k).
void PlantNoise::drawChannels() {
  for (const Channel& c : channels_) {
    double norm2 = 0.0;
    for (int i = 0; i < c.count; ++i) {
      ec_[c.first + i] = c.count == 1 ? rng_.uniform(-1.0, 1.0) : rng_.normal();
      norm2 += ec_[c.first + i] * ec_[c.first + i];
    }
    if (c.count == 1) {
      ec_[c.first] *= c.eps;
      continue;
    }
    const double r = c.eps * std::pow(rng_.uniform(), 1.0 / c.count) / std::sqrt(norm2);
    for (int i = 0; i < c.count; ++i) ec_[c.first + i] *= std::isfinite(r) ? r : 0.0;
  }
}

void PlantNoise::compose() {
  e_ = ec_;
  e_.head(2) += workspace_->value().head(2);
  switches_ = workspace_->switches() + channelSwitches_;
}

}  // namespace hb
