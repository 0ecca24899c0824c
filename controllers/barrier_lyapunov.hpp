// BarrierLyapunov: eq. (11) of the paper, V(x) = 1/2 |x - x_t|^2 + B(d(x)), with
// B(z) = (z/w - 1)^2 ln(w/z) for 0 < z <= w and 0 beyond (w the barrier width; the paper's
// w = 1), V = +inf where d <= 0. With d the clearance from the obstacles this is the single
// barrier function of Example 5.2 (C^1; its gradient flow has a saddle behind each obstacle);
// with d = d̄_q, the distance to the complement of a region O_q, it is the hybrid controller's V_q.
// One class for every dimension: x, the target and the field's points are of the field's
// dimension (2 on a planar map, 3 on a 3-D one; in R^3 the saddle behind a ball has a stable
// curve and an unstable plane).
// On a field with per-obstacle widths (environments/barrier_clearance_field.hpp: d scaled to the
// reference width w of `barrier`) it is V = 1/2 |x - x_t|^2 + sum_i B_{w_i}(d_i), still C^1.
// Metres; V in m^2.
#pragma once

#include <memory>
#include <vector>

#include "controllers/lyapunov_function.hpp"
#include "environments/distance_field.hpp"

namespace hb {

class Barrier {
 public:
  explicit Barrier(double width = 1.0);
  double width() const { return w_; }
  // B(z), +inf for z <= 0.
  double value(double z) const;
  // dB/dz, for z > 0 (0 beyond the width).
  double derivative(double z) const;

 private:
  double w_;
};

// Per-obstacle barrier widths of a map (environments/barrier_widths.hpp) as the hybrid
// controller takes them: one per obstacle, and one per blade pair (the width of the obstacle
// the pair is anchored to). Both empty when every obstacle has the Barrier's width: then the
// controllers read plain clearances, exactly as before per-obstacle widths existed.
struct BarrierWidths {
  std::vector<double> obstacles;
  std::vector<double> pairs;
  bool uniform() const { return obstacles.empty() && pairs.empty(); }
};

class BarrierLyapunov final : public LyapunovFunction {
 public:
  // Throws std::invalid_argument without a field or with a target not of its dimension.
  BarrierLyapunov(const Vec& target, std::shared_ptr<const DistanceField> field, Barrier barrier);
  double value(const Vec& x) const override;
  void gradient(const Vec& x, Vec& g) const override;
  double valueAndGradient(const Vec& x, Vec& g) const override;  // one distance query
  double domainClearance(const Vec& x) const override;           // d(x)
  const Vec& target() const { return target_; }
  const DistanceField& field() const { return *field_; }
  const Barrier& barrier() const { return barrier_; }

 private:
  const Vec& point(const Vec& x, Vec& scratch) const;
  Vec target_;
  std::shared_ptr<const DistanceField> field_;
  int n_;  // the field's dimension
  Barrier barrier_;
};

}  // namespace hb
