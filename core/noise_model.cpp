#include "core/noise_model.hpp"

#include <cmath>
#include <stdexcept>

namespace hb {

void ZeroNoise::reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) {
  e_ = Vec::Zero(x0.size());
  switches_ = 0;
}

void HeldRandomNoise::reset(const Vec& x0, int, std::uint64_t seed, const HybridSystem&) {
  rng_.reseed(seed);
  e_ = Vec::Zero(x0.size());
  draw(e_);
  holds_ = 1;
  next_ = tau_;
  switches_ = 0;
}

void HeldRandomNoise::onTimeEvent(double, const Vec&, int) {
  draw(e_);
  next_ = static_cast<double>(++holds_) * tau_;  // on the grid k tau, without drift
  ++switches_;
}

void UniformBallNoise::draw(Vec& e) {
  // Direction from a normal vector, radius eps * U^(1/n): uniform in the ball in any dimension.
  const int n = static_cast<int>(e.size());
  double norm2 = 0.0;
  do {
    for (int i = 0; i < n; ++i) e[i] = rng_.normal();
    norm2 = e.squaredNorm();
  } while (norm2 == 0.0);
  const double r = eps_ * std::pow(rng_.uniform(), 1.0 / n);
  e *= r / std::sqrt(norm2);
}

void ClippedGaussianNoise::draw(Vec& e) {
  for (int i = 0; i < e.size(); ++i) e[i] = sigma_ * rng_.normal();
  const double norm = e.norm();
  if (norm > eps_) e *= eps_ / norm;
}

BinaryNoise::BinaryNoise(double eps, double tau, const Vec& direction)
    : NoiseModel(eps), tau_(tau), d_(direction) {
  const double n = d_.norm();
  if (!(n > 0) || !std::isfinite(n)) throw std::invalid_argument("binary noise: zero direction");
  d_ /= n;
}

void BinaryNoise::reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) {
  if (d_.size() != x0.size()) throw std::invalid_argument("binary noise: direction dimension");
  sign_ = 1.0;
  e_ = eps_ * d_;
  holds_ = 1;
  next_ = tau_;
  switches_ = 0;
}

void BinaryNoise::onTimeEvent(double, const Vec&, int) {
  sign_ = -sign_;
  e_ = sign_ * eps_ * d_;
  next_ = static_cast<double>(++holds_) * tau_;
  ++switches_;
}

HyperplaneBoundary::HyperplaneBoundary(const Vec& point, const Vec& normal)
    : p_(point), n_(normal) {
  const double n = n_.norm();
  if (!(n > 0) || point.size() != normal.size())
    throw std::invalid_argument("hyperplane boundary: bad normal");
  n_ /= n;
}

SeparatrixAdversary::SeparatrixAdversary(double eps,
                                         std::shared_ptr<const DecisionBoundary> boundary)
    : NoiseModel(eps), boundary_(std::move(boundary)) {
  if (!boundary_) throw std::invalid_argument("separatrix adversary: no decision boundary");
}

void SeparatrixAdversary::reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) {
  sigma_ = boundary_->signedValue(x0) >= 0.0 ? 1.0 : -1.0;
  apply(x0);
  switches_ = 0;
}

double SeparatrixAdversary::stateEventValue(const Vec& x) const {
  // sigma = +1 flips once s(x) <= -eps/2; sigma = -1 once s(x) >= +eps/2.
  return sigma_ * boundary_->signedValue(x) + 0.5 * eps_;
}

void SeparatrixAdversary::onStateEvent(double, const Vec& x, int) {
  sigma_ = -sigma_;
  apply(x);
  ++switches_;
}

void SeparatrixAdversary::reaim(const Vec& x, int) {
  const double sigma = boundary_->signedValue(x) >= 0.0 ? 1.0 : -1.0;
  if (sigma != sigma_) ++switches_;
  sigma_ = sigma;
  apply(x);
}

void SeparatrixAdversary::apply(const Vec& x) {
  e_ = -eps_ * sigma_ * boundary_->normal(x);
}

void ModeAwareAdversary::reset(const Vec& x0, int q0, std::uint64_t, const HybridSystem& system) {
  system_ = &system;
  aim(x0, q0);
  holds_ = 1;
  next_ = tau_;
  switches_ = 0;
}

void ModeAwareAdversary::onTimeEvent(double, const Vec& x, int q) {
  aim(x, q);
  next_ = static_cast<double>(++holds_) * tau_;
  ++switches_;
}

void ModeAwareAdversary::onJump(double, const Vec& x, int q) {
  aim(x, q);
  ++switches_;
}

void ModeAwareAdversary::aim(const Vec& x, int q) {
  // Central differences of h_D at the true state: the adversary knows x and q exactly.
  const int n = static_cast<int>(x.size());
  Vec grad(n);
  Vec p = x;
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    p[i] = x[i] + h;
    const double fp = system_->jumpSetValue(p, q);
    p[i] = x[i] - h;
    const double fm = system_->jumpSetValue(p, q);
    p[i] = x[i];
    grad[i] = (fp - fm) / (2 * h);
  }
  const double norm = grad.norm();
  if (std::isfinite(norm) && norm > 0)
    e_ = -eps_ * grad / norm;
  else
    e_ = Vec::Zero(n);
}

}  // namespace hb
