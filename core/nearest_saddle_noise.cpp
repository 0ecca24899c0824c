#include "core/nearest_saddle_noise.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

NearestSaddleNoise::NearestSaddleNoise(std::vector<Part> parts, Locate locate, double hysteresis)
    : NoiseModel(parts.empty() || !parts.front().model ? 0.0 : parts.front().model->eps()),
      parts_(std::move(parts)),
      locate_(std::move(locate)),
      h_(hysteresis) {
  if (parts_.empty()) throw std::invalid_argument("nearest-saddle noise: no parts");
  for (const Part& p : parts_) {
    if (!p.model) throw std::invalid_argument("nearest-saddle noise: a null part");
    if (p.model->eps() != eps_)
      throw std::invalid_argument("nearest-saddle noise: parts' eps differ");
    if (p.saddle.size() != parts_.front().saddle.size() || p.saddle.size() == 0)
      throw std::invalid_argument("nearest-saddle noise: saddles of different dimensions");
  }
  if (!(h_ > 0) || !std::isfinite(h_))
    throw std::invalid_argument("nearest-saddle noise: the hysteresis must be finite and > 0");
  if (!locate_) throw std::invalid_argument("nearest-saddle noise: no decision point");
  z_.resize(parts_.front().saddle.size());
}

int NearestSaddleNoise::nearest(const Vec& x) const {
  locate_(x, z_);
  int best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i) {
    const double d = (parts_[i].saddle - z_).norm();
    if (d < bestDistance) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

double NearestSaddleNoise::handoverValue(const Vec& x) const {
  locate_(x, z_);
  const double own = (parts_[active_].saddle - z_).norm();
  double other = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i)
    if (i != active_) other = std::min(other, (parts_[i].saddle - z_).norm());
  return other - own + h_;
}

void NearestSaddleNoise::adopt() {
  const Vec& e = parts_[active_].model->value();
  if (e_.size() != e.size() || (e_.array() != e.array()).any()) {
    if (e_.size() == e.size()) ++switches_;
    e_ = e;
  }
}

void NearestSaddleNoise::reset(const Vec& x0, int q0, std::uint64_t seed,
                               const HybridSystem& system) {
  // Every part from the same seed: their random channels (PlantNoise) are then one stream.
  for (Part& p : parts_) p.model->reset(x0, q0, seed, system);
  active_ = nearest(x0);
  handovers_ = 0;
  e_.resize(0);
  adopt();
  switches_ = 0;
}

double NearestSaddleNoise::nextChangeTime() const {
  double t = std::numeric_limits<double>::infinity();
  for (const Part& p : parts_) t = std::min(t, p.model->nextChangeTime());
  return t;
}

void NearestSaddleNoise::onTimeEvent(double t, const Vec& x, int q) {
  for (Part& p : parts_)
    if (p.model->nextChangeTime() <= t) p.model->onTimeEvent(t, x, q);
  adopt();
}

double NearestSaddleNoise::stateEventValue(const Vec& x) const {
  const double handover = parts_.size() > 1 ? handoverValue(x) : 1.0;
  const NoiseModel& m = *parts_[active_].model;
  return m.hasStateEvent() ? std::min(handover, m.stateEventValue(x)) : handover;
}

void NearestSaddleNoise::onStateEvent(double t, const Vec& x, int q) {
  if (parts_.size() > 1 && handoverValue(x) <= 0.0) {
    // Another saddle is nearer by h: its part comes into force on the state as it is now (the
    // old part's own event, if due as well, is moot).
    active_ = nearest(x);
    ++handovers_;
    parts_[active_].model->reaim(x, q);
  } else {
    parts_[active_].model->onStateEvent(t, x, q);
  }
  adopt();
}

void NearestSaddleNoise::onJump(double t, const Vec& x, int q) {
  for (Part& p : parts_) p.model->onJump(t, x, q);
  adopt();
}

void NearestSaddleNoise::reaim(const Vec& x, int q) {
  active_ = nearest(x);
  parts_[active_].model->reaim(x, q);
  adopt();
}

}  // namespace hb
