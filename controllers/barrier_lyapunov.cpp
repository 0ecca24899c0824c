#include "controllers/barrier_lyapunov.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

Barrier::Barrier(double width) : w_(width) {
  if (!(width > 0) || !std::isfinite(width))
    throw std::invalid_argument("barrier_width: must be a finite number > 0");
}

double Barrier::value(double z) const {
  if (!(z > 0)) return std::numeric_limits<double>::infinity();
  const double s = z / w_;
  if (s >= 1.0) return 0.0;
  return (s - 1.0) * (s - 1.0) * -std::log(s);
}

double Barrier::derivative(double z) const {
  const double s = z / w_;
  if (s >= 1.0) return 0.0;
  // d/ds [(s - 1)^2 ln(1/s)] = 2 (s - 1) ln(1/s) - (s - 1)^2 / s.
  return (2.0 * (s - 1.0) * -std::log(s) - (s - 1.0) * (s - 1.0) / s) / w_;
}

BarrierLyapunov::BarrierLyapunov(const Vec& target, std::shared_ptr<const DistanceField> field,
                                 Barrier barrier)
    : target_(target), field_(std::move(field)), barrier_(barrier) {
  if (!field_) throw std::invalid_argument("BarrierLyapunov: no distance field");
  n_ = field_->dimension();
  if (target_.size() != n_)
    throw std::invalid_argument("BarrierLyapunov: target not of the field's dimension");
}

// The workspace point of x: x itself when it has the field's dimension (no copy on the
// per-step path), else its leading coordinates.
const Vec& BarrierLyapunov::point(const Vec& x, Vec& scratch) const {
  if (x.size() == n_) return x;
  scratch = x.head(n_);
  return scratch;
}

double BarrierLyapunov::value(const Vec& x) const {
  Vec scratch;
  const Vec& p = point(x, scratch);
  const Clearance c = field_->clearance(p);
  return 0.5 * (p - target_).squaredNorm() + barrier_.value(c.distance);
}

void BarrierLyapunov::gradient(const Vec& x, Vec& g) const {
  Vec scratch;
  const Vec& p = point(x, scratch);
  const Clearance c = field_->clearance(p);
  g = (p - target_) + barrier_.derivative(c.distance) * c.gradient;
}

double BarrierLyapunov::domainClearance(const Vec& x) const {
  Vec scratch;
  return field_->clearance(point(x, scratch)).distance;
}

double BarrierLyapunov::valueAndGradient(const Vec& x, Vec& g) const {
  Vec scratch;
  const Vec& p = point(x, scratch);
  const Clearance c = field_->clearance(p);
  const double v = 0.5 * (p - target_).squaredNorm() + barrier_.value(c.distance);
  if (v < std::numeric_limits<double>::infinity())
    g = (p - target_) + barrier_.derivative(c.distance) * c.gradient;
  return v;
}

}  // namespace hb
