#include "controllers/barrier_lyapunov3d.hpp"

#include <limits>
#include <stdexcept>

namespace hb {
namespace {

Eigen::Vector3d point(const Vec& x) {
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

}  // namespace

BarrierLyapunov3d::BarrierLyapunov3d(const Eigen::Vector3d& target,
                                     std::shared_ptr<const DistanceField3d> field, Barrier barrier)
    : target_(target), field_(std::move(field)), barrier_(barrier) {
  if (!field_) throw std::invalid_argument("BarrierLyapunov3d: no distance field");
}

double BarrierLyapunov3d::value(const Vec& x) const {
  const Eigen::Vector3d p = point(x);
  return 0.5 * (p - target_).squaredNorm() + barrier_.value(field_->clearance(p).distance);
}

void BarrierLyapunov3d::gradient(const Vec& x, Vec& g) const {
  valueAndGradient(x, g);
}

double BarrierLyapunov3d::valueAndGradient(const Vec& x, Vec& g) const {
  const Eigen::Vector3d p = point(x);
  const Clearance3d c = field_->clearance(p);
  const double v = 0.5 * (p - target_).squaredNorm() + barrier_.value(c.distance);
  if (v < std::numeric_limits<double>::infinity()) {
    const Eigen::Vector3d grad = (p - target_) + barrier_.derivative(c.distance) * c.gradient;
    g.resize(3);
    g << grad[0], grad[1], grad[2];
  }
  return v;
}

double BarrierLyapunov3d::domainClearance(const Vec& x) const {
  return field_->clearance(point(x)).distance;
}

}  // namespace hb
