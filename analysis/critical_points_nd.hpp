// Critical points (grad V = 0) of a LyapunovFunction on R^n inside a box: the n-dimensional
// counterpart of findCriticalPoints (analysis/critical_points.hpp), for 3-D workspaces.
//
// Method: seeds on a regular grid (gridPerAxis^n cell centres) plus seeded random points
// (hb::Rng, so the result depends only on the options). Each seed is refined by damped Newton /
// Levenberg-Marquardt on grad V = 0 with an Armijo backtracking line search on |grad V|^2 / 2
// whose trials stay inside the box, the caller's domain and where V is finite. The Hessian is the
// symmetrised central difference of the analytic gradient (2n gradient calls). To keep 3-D
// affordable a run is local: it is abandoned once it moves farther than `localRadius` from its
// seed (a point that far away is some other seed's to find), so most seeds cost a few
// iterations. Accepted points are merged, classified by the Hessian's eigenvalues
// (CriticalPointNd) and sorted by kind, then coordinates. Units as in critical_points.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/critical_point_nd.hpp"
#include "controllers/lyapunov_function.hpp"

namespace hb {

struct CriticalPointOptionsNd {
  Vec lo, hi;                   // search box (inclusive), same dimension n >= 1
  int gridPerAxis = 16;         // grid seeds per axis (gridPerAxis^n of them)
  std::uint64_t seed = 1;       // seed of the random seeds' hb::Rng
  int randomSeeds = 200;        // uniform random seeds in the box
  double mergeDistance = 1e-5;  // accepted points closer than this are one point
  int maxIterations = 100;      // Newton / LM iterations per seed
  // A run ends (rejected) once |x - seed| exceeds this; <= 0: twice the grid cell's diagonal.
  double localRadius = 0.0;
  double gradientTolerance = 1e-10;   // relative, as CriticalPointOptions::gradientTolerance
  double hessianStep = 1e-6;          // central-difference step, relative to max(1, |x_i|)
  double degenerateTolerance = 1e-6;  // |lambda| <= this * max|lambda|: kDegenerate
  std::vector<Vec> extraSeeds;  // tried after the grid and the random seeds (a finer local look)
};

// Critical points of v in [o.lo, o.hi] where v is finite and inDomain holds (an empty function:
// everywhere), sorted by kind (enum order), then lexicographically by position. Deterministic
// for fixed options. Throws std::invalid_argument for a box that is not finite with lo <= hi, of
// dimension 0 or above kMaxStateDim, or non-positive steps and tolerances.
std::vector<CriticalPointNd> findCriticalPointsNd(const LyapunovFunction& v,
                                                  const std::function<bool(const Vec&)>& inDomain,
                                                  const CriticalPointOptionsNd& o);

// The symmetrised central-difference Hessian of v's analytic gradient at x (relative step h),
// false where a stencil point has infinite V. Shared with tests and the trap check.
bool centralHessian(const LyapunovFunction& v, const Vec& x, double h, Eigen::MatrixXd& out);

// Classifies a point with Hessian `hessian` (eigen-decomposition, canonical signs, kind).
CriticalPointNd classifyCriticalPoint(const Vec& x, const Eigen::MatrixXd& hessian,
                                      double gradientNorm, double value,
                                      double degenerateTolerance);

}  // namespace hb
