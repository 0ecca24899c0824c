#include "core/stable_manifold_adversary.hpp"

#include <cmath>
#include <stdexcept>

namespace hb {

StableManifoldAdversary::StableManifoldAdversary(double eps, const Vec& saddle,
                                                 const Eigen::MatrixXd& unstableBasis)
    : NoiseModel(eps), s_(saddle), u_(unstableBasis) {
  if (!(eps >= 0) || !std::isfinite(eps))
    throw std::invalid_argument("stable-manifold adversary: eps must be finite and >= 0");
  if (u_.cols() < 1 || u_.rows() != s_.size())
    throw std::invalid_argument(
        "stable-manifold adversary: the unstable basis must have the saddle's dimension");
  const Eigen::MatrixXd gram = u_.transpose() * u_;
  const double offOrthonormal =
      (gram - Eigen::MatrixXd::Identity(u_.cols(), u_.cols())).cwiseAbs().maxCoeff();
  if (!(offOrthonormal <= 1e-9))
    throw std::invalid_argument("stable-manifold adversary: the unstable basis is not orthonormal");
}

Vec StableManifoldAdversary::project(const Vec& x) const {
  const Eigen::VectorXd r = x - s_;
  return Vec(u_ * (u_.transpose() * r));
}

void StableManifoldAdversary::aim(const Vec& x) {
  const Vec p = project(x);
  const double n = p.norm();
  d_ = n > 0 ? Vec(p / n) : Vec(u_.col(0));
  e_ = -eps_ * d_;
}

void StableManifoldAdversary::reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) {
  aim(x0);
  switches_ = 0;
}

double StableManifoldAdversary::stateEventValue(const Vec& x) const {
  // <= 0 once the state is eps/2 past the stable manifold on the far side of d.
  return d_.dot(project(x)) + 0.5 * eps_;
}

void StableManifoldAdversary::onStateEvent(double, const Vec& x, int) {
  aim(x);
  ++switches_;
}

}  // namespace hb
