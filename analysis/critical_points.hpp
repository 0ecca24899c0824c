// Critical points (grad V = 0) of a planar LyapunovFunction inside a box.
//
// The gradient flow x' = -grad V of the paper's steepest-descent controller (Example 5.2,
// eq. (11)) converges to the target only from outside the stable manifolds of V's other
// critical points; with one obstacle there is exactly one, a saddle behind it. This module
// locates and classifies all critical points in a region so that such saddles (and any
// spurious minima) can be found for any V, not only closed forms.
//
// Method (the solver of analysis/planar_newton.hpp, shared with analysis/equilibria.hpp):
// seeds on a regular grid plus seeded random points (hb::Rng, so the result depends
// only on the options), each refined by damped Newton / Levenberg-Marquardt on grad V = 0 with
// a backtracking line search on |grad V|^2 that keeps iterates inside the box, inside the
// caller's domain and where V is finite. The Hessian is the symmetrised central difference of
// the analytic gradient. Points are merged, classified by the Hessian's eigenvalues and sorted.
// Units: positions are those of the state, gradient in V per unit length, eigenvalues in V per
// unit length squared.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/planar_newton.hpp"
#include "controllers/lyapunov_function.hpp"

namespace hb {

enum class CriticalKind { kMinimum, kSaddle, kMaximum, kDegenerate };

struct CriticalPoint {
  Eigen::Vector2d position;
  CriticalKind kind = CriticalKind::kDegenerate;
  Eigen::Vector2d eigenvalues;  // of the Hessian, ascending
  // Unit eigenvectors of the Hessian, named for the gradient flow x' = -grad V. Uniform rule:
  // stableDirection is the eigenvector of eigenvalues[1] (lambda_max), unstableDirection that
  // of eigenvalues[0] (lambda_min). For a saddle these are exactly the stable and unstable
  // directions; for a minimum (both stable) they are the fastest- and slowest-contracting
  // directions, for a maximum (both unstable) the slowest- and fastest-expanding ones. Signs
  // are fixed so that the component of largest magnitude is positive (deterministic output).
  Eigen::Vector2d stableDirection;
  Eigen::Vector2d unstableDirection;
  double gradientNorm = 0.0;  // |grad V| at position
  double value = 0.0;         // V(position), always finite
};

// The search (box, seeds, merge distance, iterations: analysis/planar_newton.hpp) and the
// tolerances of findCriticalPoints.
struct CriticalPointOptions : MultistartSearch {
  // A run is accepted when |grad V| <= gradientTolerance * max(1, |H|_2 * max(1, |x|_inf)):
  // relative scaling, i.e. a gradient no larger than a relative position error of
  // gradientTolerance would cause; absolute (1e-10) for well-scaled V near the origin.
  double gradientTolerance = 1e-10;
  double hessianStep = 1e-6;  // central-difference step, relative to max(1, |x_i|)
  // An eigenvalue with |lambda| <= degenerateTolerance * max|lambda| makes the point
  // kDegenerate (also when the Hessian vanishes).
  double degenerateTolerance = 1e-6;
};

// Critical points of the 2-D function v in [o.lo, o.hi] where v is finite and inDomain holds,
// sorted by kind (enum order), then x, then y. Deterministic for fixed options.
std::vector<CriticalPoint> findCriticalPoints(
    const LyapunovFunction& v, const std::function<bool(const Eigen::Vector2d&)>& inDomain,
    const CriticalPointOptions& o);

const char* toString(CriticalKind kind);

}  // namespace hb
