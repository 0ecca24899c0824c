// Equilibria (u(y) = 0) of a closed-loop vector field on R^n inside a box, classified for the
// flow y' = u(y): the n-dimensional counterpart of findEquilibria (analysis/equilibria.hpp), for
// the own decision boundaries of feedbacks on 3-D maps (experiment/own_saddles.hpp).
//
// Method: the multistart local Newton / Levenberg-Marquardt runs of analysis/newton_nd.hpp on
// u = 0, J the central difference of u (2n calls). Accepted points are merged, classified by the
// eigenvalues of J and sorted (kind, then coordinates). A saddle's stable subspace (the tangent of
// its stable manifold) and that subspace's orthogonal complement (the directions across the
// manifold, along which a measurement error moves the state's side) come as orthonormal bases.
// Fields may be only piecewise smooth: where the one-sided differences of u disagree and the
// disagreement does not shrink with a quarter of the step, the point is kNonsmooth and not
// classified by a guess (as in the planar search). Units: positions in those of y, u in those of
// y per second, eigenvalues in 1/s.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/equilibria.hpp"  // EquilibriumKind
#include "core/vec.hpp"

namespace hb {

struct EquilibriumNd {
  Vec position;
  EquilibriumKind kind = EquilibriumKind::kDegenerate;
  Eigen::MatrixXd jacobian;      // du/dy by central differences (1/s)
  Eigen::VectorXcd eigenvalues;  // of `jacobian`, sorted by real part, then imaginary part
  // Orthonormal bases (columns): the span of the eigenvectors with negative real parts (real
  // and imaginary parts of a complex pair), and its orthogonal complement. Empty for a
  // kNonsmooth or kDegenerate point.
  Eigen::MatrixXd stableBasis, acrossBasis;
  double residual = 0.0;   // |u(position)|
  double kinkRatio = 0.0;  // as Equilibrium::kinkRatio
  int unstableCount() const { return static_cast<int>(acrossBasis.cols()); }
};

struct EquilibriumOptionsNd {
  Vec lo, hi;                   // search box (inclusive), same dimension n >= 1
  int gridPerAxis = 8;          // grid seeds per axis (gridPerAxis^n of them)
  std::uint64_t seed = 1;       // seed of the random seeds' hb::Rng
  int randomSeeds = 50;         // uniform random seeds in the box
  std::vector<Vec> extraSeeds;  // tried after the grid and the random seeds
  double mergeDistance = 1e-5;  // accepted points closer than this are one point
  int maxIterations = 100;      // Newton / LM iterations per seed
  double localRadius = 0.0;     // a run ends once |x - seed| exceeds it; <= 0: 2 cell diagonals
  double residualTolerance = 1e-10;   // relative, as EquilibriumOptions::residualTolerance
  double jacobianStep = 1e-6;         // central-difference step, relative to max(1, |y_i|)
  double degenerateTolerance = 1e-6;  // |Re lambda| <= this * max|lambda|: kDegenerate
  double nonsmoothTolerance = 1e-3;   // as EquilibriumOptions::nonsmoothTolerance
};

// u(y) into `out` (false, or non-finite values, outside its domain). Called often.
using FieldNd = std::function<bool(const Vec& y, Vec& out)>;
using DomainNd = std::function<bool(const Vec& y)>;

// Equilibria of u in [o.lo, o.hi] where inDomain holds (empty: everywhere) and u is finite.
// Deterministic for fixed options. Throws std::invalid_argument for a box that is not finite
// with lo <= hi, of dimension 0 or above kMaxStateDim, non-positive steps and tolerances, or more
// than 10^7 seeds.
std::vector<EquilibriumNd> findEquilibriaNd(const FieldNd& u, const DomainNd& inDomain,
                                            const EquilibriumOptionsNd& o);

}  // namespace hb
