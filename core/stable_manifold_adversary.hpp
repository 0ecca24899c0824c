// StableManifoldAdversary: the Theorem 2.6 adversary in R^n. It holds the state of a feedback
// flow near a saddle s whose unstable subspace is span U (U an n x k orthonormal basis; in R^3 a
// ball's single-barrier saddle has k = 2, the plane across its stable curve): the measurement is
// pushed across the stable manifold, y = x + e with e = -eps * d, d a remembered unit direction
// in span U, so that the controller always sees the state on the far side and steers it back.
// d is re-aimed to P(x - s) / |P(x - s)| (P the orthogonal projection onto span U) only when
// <d, P(x - s)> crosses -eps/2: a hysteresis band of width eps/2 on each side, so e has finitely
// many switches on bounded intervals (as SeparatrixAdversary, to which it reduces for k = 1:
// d = sigma * n, <d, P(x - s)> = sigma * s(x)). The crossings are state events. At reset d is
// the direction of P(x0 - s), or U's first column when x0 - s is normal to span U. Units of x.
#pragma once

#include <Eigen/Core>

#include "core/noise_model.hpp"

namespace hb {

class StableManifoldAdversary final : public NoiseModel {
 public:
  // Throws std::invalid_argument when eps is negative or not finite, U has no columns, its
  // rows differ from the saddle's dimension or its columns are not orthonormal (1e-9).
  StableManifoldAdversary(double eps, const Vec& saddle, const Eigen::MatrixXd& unstableBasis);
  std::string name() const override { return "stable-manifold"; }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem&) override;
  bool hasStateEvent() const override { return eps_ > 0; }
  double stateEventValue(const Vec& x) const override;
  void onStateEvent(double t, const Vec& x, int q) override;
  void reaim(const Vec& x, int /*q*/) override { aim(x); }
  const Vec& direction() const { return d_; }

 private:
  Vec project(const Vec& x) const;  // P(x - s)
  void aim(const Vec& x);
  Vec s_;
  Eigen::MatrixXd u_;
  Vec d_;
};

}  // namespace hb
