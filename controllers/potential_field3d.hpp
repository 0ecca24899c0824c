// PotentialField3d: Khatib's artificial potential field (O. Khatib, "Real-time obstacle
// avoidance for manipulators and mobile robots", IJRR 5(1), 1986) in R^3, the 3-D counterpart of
// controllers/potential_field.hpp:
//   U(x) = 1/2 k_att |x - x_g|^2 + sum_i U_i(x),
//   U_i(x) = 1/2 eta (1/rho_i(x) - 1/rho0)^2  for rho_i(x) <= rho0,  0 beyond,
// rho_i the clearance of the vehicle ball from obstacle i alone (its ObstaclePiece3d field; FCL
// in the contender). Khatib superposes the obstacles' FIRAS potentials: the sum over obstacles is
// evaluated. U is C^1 and +inf where some rho_i <= 0. Units: x m, k_att 1/s, eta m^4/s, rho0 m,
// so u = -grad U is in m/s. Obstacle i is queried only where |x - c_i| - R_i <= rho0 (its
// bounding ball, grown by the vehicle, says rho_i > rho0 elsewhere). Koren and Borenstein's
// local minima (ICRA 1991) exist in 3-D as in 2-D (concave arrangements).
#pragma once

#include <memory>
#include <vector>

#include "controllers/lyapunov_function.hpp"
#include "controllers/obstacle_pieces3d.hpp"
#include "controllers/potential_field.hpp"  // PotentialFieldParameters (same keys and ranges)
#include "core/closed_loop.hpp"

namespace hb {

class PotentialField3d final : public LyapunovFunction {
 public:
  // all: the field of every obstacle (domain clearance and escape direction). Throws
  // std::invalid_argument for bad parameters or missing fields.
  PotentialField3d(const Eigen::Vector3d& target, std::vector<ObstaclePiece3d> pieces,
                   std::shared_ptr<const DistanceField> all, const PotentialFieldParameters& p);
  double value(const Vec& x) const override;
  void gradient(const Vec& x, Vec& g) const override;
  double valueAndGradient(const Vec& x, Vec& g) const override;
  double domainClearance(const Vec& x) const override;  // the least rho_i(x)
  Eigen::Vector3d escapeDirection(const Vec& x) const;  // out of the nearest obstacle

 private:
  double evaluate(const Eigen::Vector3d& x, Eigen::Vector3d* grad) const;
  Eigen::Vector3d target_;
  std::vector<ObstaclePiece3d> pieces_;
  std::shared_ptr<const DistanceField> all_;
  PotentialFieldParameters p_;
};

// The contender's controller: a GradientController named "potential-field" on U (unsaturated:
// the plant's bound applies). Throws std::invalid_argument for bad parameters.
std::shared_ptr<const Controller> makePotentialField3d(const Eigen::Vector3d& target,
                                                       std::vector<ObstaclePiece3d> pieces,
                                                       std::shared_ptr<const DistanceField> all,
                                                       const PotentialFieldParameters& p);

}  // namespace hb
