// PolylineBoundary: a planar decision boundary given as a curve - the stable manifold of a saddle
// traced as a polyline (analysis/stable_manifold_curve.hpp) - for the Theorem 2.6 adversary and
// binary noise: which side of the curve a point lies on, and the curve's normal there.
//
// signedValue(x) is the signed distance from x to the polyline, its end segments extended to
// rays (so the value stays continuous past the curve's ends, as the adversary's root finding
// needs), positive on the side the normal points to; normal(x) is the unit normal of the nearest
// segment. The normal of segment (a, b) is (b - a) rotated by +90 degrees, times `orientation`
// (+1 or -1). Near the curve, where one segment is nearest, this is the exact signed distance;
// at a corner the nearer of the two segments decides, which is continuous for a curve traced in
// steps much shorter than its radius of curvature. 2-D, the units of x (metres on maps).
#pragma once

#include <vector>

#include "core/noise_model.hpp"

namespace hb {

class PolylineBoundary final : public DecisionBoundary {
 public:
  // Throws std::invalid_argument for fewer than two points, points not of size 2 or not finite,
  // two consecutive equal points, or an orientation other than +-1.
  PolylineBoundary(std::vector<Vec> points, double orientation);
  double signedValue(const Vec& x) const override;
  Vec normal(const Vec& x) const override;
  const std::vector<Vec>& points() const { return points_; }

 private:
  // The nearest segment i (0 .. size-2) and the signed distance to it.
  std::pair<int, double> nearest(const Vec& x) const;
  std::vector<Vec> points_;
  std::vector<Vec> normals_;  // one per segment, unit
};

}  // namespace hb
