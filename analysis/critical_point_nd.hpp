// CriticalPointNd: a critical point (grad V = 0) of a LyapunovFunction on R^n, classified by its
// Hessian's eigen-decomposition - the n-dimensional counterpart of CriticalPoint
// (analysis/critical_points.hpp), for 3-D workspaces. For the gradient flow x' = -grad V the
// unstable subspace is spanned by the eigenvectors of the negative eigenvalues (a ball's
// single-barrier saddle in R^3: two, the plane across its stable curve), the stable subspace by
// the positive ones. Positions in the state's units, eigenvalues in V per unit length squared.
#pragma once

#include <Eigen/Core>

#include "analysis/critical_points.hpp"  // CriticalKind
#include "core/vec.hpp"

namespace hb {

struct CriticalPointNd {
  Vec position;
  CriticalKind kind = CriticalKind::kDegenerate;
  Vec eigenvalues;               // of the Hessian, ascending
  Eigen::MatrixXd eigenvectors;  // unit columns, in the order of eigenvalues; signs fixed so
                                 // that each column's largest-magnitude component is positive
  double gradientNorm = 0.0;
  double value = 0.0;
  // Columns of `eigenvectors` with eigenvalue < 0 (unstable for the descent flow) and > 0.
  Eigen::MatrixXd unstableBasis() const;
  Eigen::MatrixXd stableBasis() const;
  int morseIndex() const { return static_cast<int>((eigenvalues.array() < 0).count()); }
};

}  // namespace hb
