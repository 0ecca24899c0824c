// CbfQpController: the control-barrier-function safety filter of Ames, Coogan, Egerstedt,
// Notomista, Sreenath and Tabuada, "Control barrier functions: theory and applications" (ECC
// 2019, arXiv 1903.11199, Section III, the QP that minimally modifies a nominal input), for the
// single integrator x' = u in R^n, n = 2 (a planar map) or 3 (a 3-D map), the dimension of the
// goal (metres, seconds, world frame):
//
//   u_nom(y) = -K (y - x_goal)
//   u(y)     = argmin_u |u - u_nom(y)|^2   subject to   grad h_i(y) . u >= -alpha h_i(y)
//
// with one constraint per obstacle i, h_i(y) = d_i(y) the clearance of the vehicle from
// obstacle i alone (its ObstaclePiece's field; FCL in the contender: the distance from the
// point y to the obstacle grown by the vehicle radius, negative inside; |grad h_i| = 1), and the
// linear class-K function alpha(h) = alpha h. The QP is solved exactly by core/small_qp.hpp
// (SmallQp<n>: the one place the code is a template on n). One mode, C_c everything, D_c empty:
// a pure state feedback. The vehicle's speed bound is applied by the plant
// (core/single_integrator.hpp), not here.
//
// Exact pruning of far obstacles. Only obstacles that can matter are queried. First the nearest
// one, through a field holding every obstacle (DistanceField::clearanceBelow: FCL's broadphase
// on planar maps), cut off at |u_nom| / alpha: if nothing is nearer, no constraint can bind
// (n . u_nom >= -|u_nom| >= -alpha h) and u = u_nom; else its row starts the QP. Then: obstacle
// i lies in its piece's ball B(c_i, R_i), so h_i(y) >= |y - c_i| - R_i - r_vehicle =: l_i and
// grad h_i(y) lies in the cone of directions from B(c_i, R_i) to y. Given the minimiser u* of
// the QP over the obstacles queried so far, an obstacle whose worst direction n in that cone
// has n . u* >= -alpha l_i is satisfied by u*; of the others (and those with l_i <= 0) the least
// sure is queried and added, and the QP re-solved if u* violates its row, until none is left.
// The final u* solves a relaxation and satisfies every constraint, so it is the minimiser of the
// full QP: the pruning changes the cost, never the answer (tests/test_cbf_qp.cpp compares it
// with the unpruned QP in 2-D and 3-D).
//
// Inside an obstacle (h_i <= 0, which measurement noise can cause): the constraint stays as it
// is, grad h_i . u >= alpha |h_i| > 0 asks for an outward speed proportional to the depth (the
// zeroing barrier's attractivity of the safe set), and the QP answer is used. Where the QP is
// infeasible (only possible where y is inside an obstacle: with every h_i >= 0, u = 0 is
// feasible; e.g. inside two overlapping obstacles whose outward directions oppose) or needs more
// than SmallQp's 64 rows, or the solver hits its step safeguard, the controller drives straight out
// of the obstacle of least clearance along its gradient at the escape speed (as
// controllers/gradient_controller.hpp does inside obstacles), and counts the event: step() names it
// per call, outcomeCounts() totals them over all calls (atomic, across threads). Never a silent
// zero. A non-finite y gives a NaN u (the simulator's `non_finite` outcome).
//
// control() allocates nothing: the QP and the per-call obstacle lists live on the stack, and the
// FCL queries of environments/obstacle_field.hpp do not allocate.
// Thread safe (const).
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/obstacle_piece.hpp"
#include "core/closed_loop.hpp"
#include "core/small_qp.hpp"

namespace hb {

// The CBF-QP's parameters (suite keys in brackets). Every value is checked by validate().
//   alpha        [alpha]         1/s  (0, 1e3], default 1: class-K gain, h' >= -alpha h
//   k            [k]             1/s  (0, 1e3], default 1 when no full K is given: K = k I
//   kxx, kxy, kyy [kxx, kxy, kyy] 1/s  the full symmetric K, each finite with |.| <= 1e3, not
//   kxz, kyz, kzz [kxz, kyz, kzz]      together with k, no default: in the plane the first
//                                      three, K = [[kxx, kxy], [kxy, kyy]]; in R^3 all six,
//                                      K = [[kxx, kxy, kxz], [kxy, kyy, kyz], [kxz, kyz, kzz]];
//                                      K positive definite (its leading minors > 0).
//   escapeSpeed  [escape_speed]  m/s  [0, 1e3], default 0 = 1 m/s (the contender resolves 0 to
//                                      the vehicle's bound): the speed of the fallback.
struct CbfQpParameters {
  double alpha = 1.0;
  std::optional<double> k;
  std::optional<double> kxx, kxy, kyy;
  std::optional<double> kxz, kyz, kzz;
  double escapeSpeed = 0.0;
};

// Throws std::invalid_argument "FIELD: reason (allowed range ...)" for the first bad field,
// e.g. "alpha: must be > 0 (got -1)". dimension 2 or 3: the full K of that dimension; 0: the
// dimension the entries given imply (3 when any of kxz, kyz, kzz is given, else 2).
void validate(const CbfQpParameters& p, int dimension = 0);
// The gain matrix K (n x n, n <= 3) of valid parameters: k I, or the full K.
using GainMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
GainMatrix gainMatrix(const CbfQpParameters& p, int dimension = 2);

// How one evaluation ended.
enum class CbfQpOutcome {
  kFiltered,      // the QP's minimiser (possibly u_nom itself, no constraint active)
  kInfeasible,    // the QP has no solution: escape along the least-clearance obstacle's gradient
  kOverCapacity,  // more than SmallQp's 64 constraints needed: escape
  kSolverLimit,   // SmallQp's step safeguard: escape
};
inline constexpr int kCbfQpOutcomes = 4;
// "filtered", "infeasible", "over_capacity", "solver_limit".
const char* toString(CbfQpOutcome o);

// One evaluation in full: what control() returns, and why.
struct CbfQpStep {
  CbfQpOutcome outcome = CbfQpOutcome::kFiltered;
  Vec u;                                    // m/s, size n
  Vec nominal;                              // u_nom(y), m/s
  int activeCount = 0;                      // obstacles whose constraint is active at u (<= n)
  std::array<int, 3> active{{-1, -1, -1}};  // their indices in the map's obstacle list
  int queried = 0;                          // distance queries this evaluation made
  double leastClearance = INFINITY;         // min h_i over the queried obstacles, m (+inf if none)
  int leastObstacle = -1;                   // its index
};

class CbfQpController final : public Controller {
 public:
  // goal: x_goal (n = 2 or 3); pieces: one per obstacle (the map's order); nearest: the
  // clearance from every obstacle, whose `obstacle` index is the piece's (null: no nearest-first
  // query, the pruning alone decides). Throws std::invalid_argument for invalid parameters
  // (validate(p, n)), a piece without a field or a dimension that is not the goal's.
  CbfQpController(const Vec& goal, std::vector<ObstaclePiece> pieces,
                  std::shared_ptr<const DistanceField> nearest, const CbfQpParameters& p);

  std::string name() const override { return "cbf-qp"; }
  void control(const Vec& y, int q, Vec& u) const override;
  // The whole answer at the measurement y (size n, finite).
  CbfQpStep step(const Vec& y) const;

  // The same QP without the pruning: every obstacle queried and constrained (tests only; throws
  // std::length_error beyond 64 obstacles).
  CbfQpStep stepUnpruned(const Vec& y) const;

  const GainMatrix& gain() const { return gain_; }
  double alpha() const { return alpha_; }
  double escapeSpeed() const { return escapeSpeed_; }
  const Vec& goal() const { return goal_; }
  int dimension() const { return static_cast<int>(goal_.size()); }
  int obstacleCount() const { return static_cast<int>(pieces_.size()); }

  // Evaluations that ended in each outcome since construction (or the last reset), over all
  // threads; index by static_cast<int>(CbfQpOutcome).
  std::array<long, kCbfQpOutcomes> outcomeCounts() const;
  void resetCounts() const;

 private:
  template <int N>
  CbfQpStep stepIn(const Vec& y) const;
  template <int N>
  CbfQpStep unprunedIn(const Vec& y) const;
  template <int N>
  double pruneMargin(int i, const Eigen::Matrix<double, N, 1>& y,
                     const Eigen::Matrix<double, N, 1>& u, double un) const;
  void finish(CbfQpStep& s, const Vec& y) const;  // the fallback and the outcome count

  GainMatrix gain_;
  double alpha_, escapeSpeed_;
  Vec goal_;
  std::vector<ObstaclePiece> pieces_;
  std::shared_ptr<const DistanceField> nearest_;
  mutable std::array<std::atomic<long>, kCbfQpOutcomes> counts_{};
};

}  // namespace hb
