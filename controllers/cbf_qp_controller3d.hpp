// CbfQpController3d: the control-barrier-function safety filter of Ames, Coogan, Egerstedt,
// Notomista, Sreenath and Tabuada, "Control barrier functions: theory and applications" (ECC
// 2019, arXiv 1903.11199, Section III: the QP that minimally modifies a nominal input), in R^3
// for the single integrator x' = u (metres, seconds, world frame): the 3-D counterpart of
// controllers/cbf_qp_controller.hpp.
//
//   u_nom(y) = -k (y - x_goal)
//   u(y)     = argmin_u |u - u_nom(y)|^2   subject to   grad h_i(y) . u >= -alpha h_i(y)
//
// one constraint per obstacle i, h_i = the clearance of the vehicle ball from obstacle i alone
// (its ObstaclePiece3d field: FCL in the contender; |grad h_i| = 1), alpha(h) = alpha h. The QP
// in 3 variables is solved exactly by SmallQp<3> (core/small_qp.hpp). One mode, C everything,
// D empty. The vehicle's speed bound is the plant's (core/single_integrator.hpp), as in 2-D.
//
// Exact pruning: obstacle i lies in its bounding ball, so h_i(y) >= l_i = |y - c_i| - R_i. A
// constraint with alpha l_i >= |u| holds for u whatever grad h_i is (n . u >= -|u| >= -alpha h).
// Starting from u = u_nom, every obstacle that this test cannot clear is queried and added, the
// QP re-solved, and the test repeated against the new minimiser until it clears every obstacle
// left: the final u satisfies every constraint and minimises a relaxation, so it is the full
// QP's minimiser (tests/test_cbf_qp3d.cpp compares it with the unpruned QP).
//
// Inside an obstacle or where the QP is infeasible / over SmallQp's 64 rows / at its step
// safeguard: the same fallback as in 2-D (drive out of the least-clearance obstacle along its
// gradient at the escape speed), counted per outcome. Thread safe (const), no heap per call.
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <memory>
#include <vector>

#include "controllers/cbf_qp_controller.hpp"  // CbfQpOutcome, kCbfQpOutcomes
#include "controllers/obstacle_pieces3d.hpp"
#include "core/closed_loop.hpp"
#include "core/small_qp.hpp"

namespace hb {

// Parameters (suite keys as in 2-D): alpha 1/s (0, 1e3], default 1; k 1/s (0, 1e3], default 1
// (isotropic K = k I; the 2-D anisotropic kxx/kxy/kyy have no 3-D form here); escape_speed m/s
// [0, 1e3], default 0 = 1 m/s. validate() throws "FIELD: reason (got ...; allowed range ...)".
struct CbfQp3dParameters {
  double alpha = 1.0;
  double k = 1.0;
  double escapeSpeed = 0.0;
};
void validate(const CbfQp3dParameters& p);

struct CbfQp3dStep {
  CbfQpOutcome outcome = CbfQpOutcome::kFiltered;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();        // m/s
  Eigen::Vector3d nominal = Eigen::Vector3d::Zero();  // u_nom(y), m/s
  int activeCount = 0;                                // active constraints (<= 3)
  std::array<int, 3> active{{-1, -1, -1}};            // their obstacle indices
  int queried = 0;                                    // obstacle fields queried
  double leastClearance = INFINITY;                   // min h_i over the queried ones, m
  int leastObstacle = -1;
};

class CbfQpController3d final : public Controller {
 public:
  // Throws std::invalid_argument for invalid parameters or a piece without a field.
  CbfQpController3d(const Eigen::Vector3d& goal, std::vector<ObstaclePiece3d> pieces,
                    const CbfQp3dParameters& p);

  std::string name() const override { return "cbf-qp"; }
  void control(const Vec& y, int q, Vec& u) const override;
  CbfQp3dStep step(const Eigen::Vector3d& y) const;
  // Every obstacle queried and constrained (tests; throws std::length_error beyond 64).
  CbfQp3dStep stepUnpruned(const Eigen::Vector3d& y) const;

  double alpha() const { return alpha_; }
  double gain() const { return k_; }
  int obstacleCount() const { return static_cast<int>(pieces_.size()); }
  std::array<long, kCbfQpOutcomes> outcomeCounts() const;

 private:
  CbfQp3dStep finish(CbfQp3dStep s, const Eigen::Vector3d& y) const;
  double alpha_, k_, escapeSpeed_;
  Eigen::Vector3d goal_;
  std::vector<ObstaclePiece3d> pieces_;
  mutable std::array<std::atomic<long>, kCbfQpOutcomes> counts_{};
};

}  // namespace hb
