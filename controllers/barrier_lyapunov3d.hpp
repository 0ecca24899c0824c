// BarrierLyapunov3d: eq. (11) of the paper in R^3, V(x) = 1/2 |x - x_t|^2 + B(d(x)) with the
// Barrier B of controllers/barrier_lyapunov.hpp and d a DistanceField3d: with d the clearance
// from a 3-D map's obstacles the single barrier function (a saddle behind each obstacle, its
// stable manifold a curve and its unstable subspace a plane); with d the distance to the
// complement of a region O_q the 3-D hybrid controller's V_q. States are Vec of size 3
// (metres, the map's world frame); V in m^2, V = +inf where d <= 0.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "controllers/barrier_lyapunov.hpp"
#include "controllers/lyapunov_function.hpp"
#include "environments/distance_field3d.hpp"

namespace hb {

class BarrierLyapunov3d final : public LyapunovFunction {
 public:
  // Throws std::invalid_argument without a field.
  BarrierLyapunov3d(const Eigen::Vector3d& target, std::shared_ptr<const DistanceField3d> field,
                    Barrier barrier);
  double value(const Vec& x) const override;
  void gradient(const Vec& x, Vec& g) const override;
  double valueAndGradient(const Vec& x, Vec& g) const override;  // one distance query
  double domainClearance(const Vec& x) const override;           // d(x)
  const Eigen::Vector3d& target() const { return target_; }
  const DistanceField3d& field() const { return *field_; }
  const Barrier& barrier() const { return barrier_; }

 private:
  Eigen::Vector3d target_;
  std::shared_ptr<const DistanceField3d> field_;
  Barrier barrier_;
};

}  // namespace hb
