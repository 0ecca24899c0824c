// BarrierClearanceField: the clearance that the barrier of eq. (11) reads when each obstacle i
// has its own barrier width w_i (environments/barrier_widths.hpp), as a DistanceField.
//
// With B_w(z) = B_1(z / w), the sum of the obstacles' barriers is
//   sum_i B_{w_i}(d_i(x)) = B_w(d*(x)),  d*(x) = d_k(x) w / w_k,  k = argmin_i d_i(x) / w_i,
// provided the supports {d_i < w_i} are pairwise disjoint (w_i + w_j <= gap_ij, which the
// widths guarantee): at most one term is non-zero, and it belongs to the obstacle with the
// least normalised clearance d_i / w_i < 1. So this field answers distance = d*(x) and
// gradient = grad d_k (w / w_k) for a reference width w (the Barrier's), and a BarrierLyapunov
// with Barrier(w) on it is V = 1/2 |x - x_t|^2 + sum_i B_{w_i}(d_i), C^1 wherever the d_i are.
// The index k comes from the normalised query, not from the Euclidean-nearest obstacle: with
// unequal widths the nearest obstacle need not be the one whose support holds x.
//
// distance keeps the sign of the clearance (> 0 free, <= 0 in collision), nearest is obstacle
// k's nearest point; the gradient is not a unit vector where w_k < w. Where every w_i = w this
// is exactly the clearance of the nearest obstacle (the scale is 1.0), but buildMapFields then
// uses the plain ObstacleField anyway. In the field's dimension. Metres, world frame.
#pragma once

#include <cmath>
#include <stdexcept>
#include <utility>

#include "environments/distance_field.hpp"
#include "environments/obstacle_field.hpp"

namespace hb {

// The query of obstacle k scaled to the reference width (see above), in place; Query is a
// Clearance or the planar table's ClearanceQuery.
template <class Query>
Query toReferenceWidth(Query q, const ObstacleWidths& widths, double referenceWidth) {
  if (q.obstacle < 0) return q;
  const double scale = referenceWidth / widths[q.obstacle];
  q.distance *= scale;
  q.gradient *= scale;
  return q;
}

class BarrierClearanceField final : public DistanceField {
 public:
  // Throws std::invalid_argument when widths does not hold one width per obstacle or the
  // reference width is not a finite number > 0.
  BarrierClearanceField(ObstacleField field, ObstacleWidths widths, double referenceWidth)
      : field_(std::move(field)), widths_(std::move(widths)), reference_(referenceWidth) {
    if (widths_.size() != field_.size())
      throw std::invalid_argument("BarrierClearanceField: one width per obstacle needed");
    if (!(reference_ > 0) || !std::isfinite(reference_))
      throw std::invalid_argument("BarrierClearanceField: reference width must be > 0");
  }
  int dimension() const override { return field_.dimension(); }
  Clearance clearance(const Vec& x) const override {
    return toReferenceWidth(field_.queryNormalised(x, widths_), widths_, reference_);
  }
  const ObstacleField& field() const { return field_; }
  const ObstacleWidths& widths() const { return widths_; }

 private:
  ObstacleField field_;
  ObstacleWidths widths_;
  double reference_;
};

}  // namespace hb
