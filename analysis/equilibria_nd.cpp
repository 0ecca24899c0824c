// Equilibria of a vector field on R^n: multistart local Newton / Levenberg-Marquardt on u = 0
// (analysis/newton_nd.hpp), classified by the Jacobian's eigenvalues; see equilibria_nd.hpp.
#include "analysis/equilibria_nd.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/newton_nd.hpp"

namespace hb {
namespace {

using Eigen::MatrixXd;

bool finiteValue(const FieldNd& u, const Vec& y, Vec& out) {
  out.resize(y.size());
  return u(y, out) && out.size() == y.size() && out.allFinite();
}

double stepAt(const EquilibriumOptionsNd& o, const Vec& x, int j, double scale = 1.0) {
  return scale * o.jacobianStep * std::max(1.0, std::abs(x[j]));
}

bool centralJacobian(const FieldNd& u, const EquilibriumOptionsNd& o, const Vec& x, MatrixXd& j) {
  const int n = static_cast<int>(x.size());
  j.resize(n, n);
  Vec up, um;
  for (int c = 0; c < n; ++c) {
    Vec plus = x, minus = x;
    const double h = stepAt(o, x, c);
    plus[c] += h;
    minus[c] -= h;
    if (!finiteValue(u, plus, up) || !finiteValue(u, minus, um)) return false;
    j.col(c) = Eigen::VectorXd((up - um) / (plus[c] - minus[c]));
  }
  return true;
}

double spectralNorm(const MatrixXd& j) {
  return Eigen::JacobiSVD<MatrixXd>(j).singularValues()[0];
}

// max over the axes of |forward - backward difference of u| / |J|_2, at `scale` times the step
// (0 for an affine u, O(step) for a smooth one, O(1) across a kink); +inf where undefined.
double kinkRatio(const FieldNd& u, const EquilibriumOptionsNd& o, const Vec& x, double jNorm,
                 double scale) {
  Vec u0, up, um;
  if (!finiteValue(u, x, u0) || !(jNorm > 0)) return 0.0;
  double worst = 0.0;
  for (int c = 0; c < x.size(); ++c) {
    Vec plus = x, minus = x;
    const double h = stepAt(o, x, c, scale);
    plus[c] += h;
    minus[c] -= h;
    if (!finiteValue(u, plus, up) || !finiteValue(u, minus, um)) return INFINITY;
    worst = std::max(worst, ((up - u0) / h - (u0 - um) / h).norm() / jNorm);
  }
  return worst;
}

// An orthonormal basis of span(columns of a) and one of its orthogonal complement.
void splitSpace(const MatrixXd& a, int n, MatrixXd& span, MatrixXd& complement) {
  const int k = static_cast<int>(a.cols());
  if (k == 0) {
    span.resize(n, 0);
    complement = MatrixXd::Identity(n, n);
    return;
  }
  Eigen::HouseholderQR<MatrixXd> qr(a);
  const MatrixXd q = qr.householderQ() * MatrixXd::Identity(n, n);
  span = q.leftCols(k);
  complement = q.rightCols(n - k);
  for (int c = 0; c < span.cols(); ++c) span.col(c) = canonicalSignNd(span.col(c));
  for (int c = 0; c < complement.cols(); ++c)
    complement.col(c) = canonicalSignNd(complement.col(c));
}

EquilibriumNd classify(const Vec& x, const MatrixXd& j, double residual, double kink,
                       const EquilibriumOptionsNd& o) {
  const int n = static_cast<int>(x.size());
  EquilibriumNd e;
  e.position = x;
  e.jacobian = j;
  e.residual = residual;
  e.kinkRatio = kink;
  Eigen::EigenSolver<MatrixXd> es(j);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  const Eigen::VectorXcd lambda = es.eigenvalues();
  std::sort(order.begin(), order.end(), [&lambda](int a, int b) {
    if (lambda[a].real() != lambda[b].real()) return lambda[a].real() < lambda[b].real();
    return lambda[a].imag() < lambda[b].imag();
  });
  e.eigenvalues.resize(n);
  for (int i = 0; i < n; ++i) e.eigenvalues[i] = lambda[order[i]];
  if (kink > o.nonsmoothTolerance) {
    e.kind = EquilibriumKind::kNonsmooth;
    return e;
  }
  const double scale = e.eigenvalues.cwiseAbs().maxCoeff();
  const double tol = std::max(o.degenerateTolerance, std::min(kink, 1.0)) * scale;
  int stable = 0, unstable = 0;
  bool complex = false;
  for (int i = 0; i < n; ++i) {
    const double re = e.eigenvalues[i].real();
    if (std::abs(re) <= tol || scale == 0.0) {
      e.kind = EquilibriumKind::kDegenerate;
      return e;
    }
    (re < 0 ? stable : unstable) += 1;
    complex = complex || e.eigenvalues[i].imag() != 0.0;
  }
  if (stable == n)
    e.kind = complex ? EquilibriumKind::kStableFocus : EquilibriumKind::kStableNode;
  else if (unstable == n)
    e.kind = complex ? EquilibriumKind::kUnstableFocus : EquilibriumKind::kUnstableNode;
  else
    e.kind = EquilibriumKind::kSaddle;
  // The stable eigenvectors (a complex pair once, by its real and imaginary parts).
  MatrixXd stableVectors(n, 0);
  for (int i = 0; i < n; ++i) {
    const int k = order[i];
    if (!(lambda[k].real() < 0) || lambda[k].imag() < 0) continue;
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    stableVectors.conservativeResize(n, stableVectors.cols() + 1);
    stableVectors.rightCols(1) = v.real();
    if (lambda[k].imag() > 0) {
      stableVectors.conservativeResize(n, stableVectors.cols() + 1);
      stableVectors.rightCols(1) = v.imag();
    }
  }
  splitSpace(stableVectors, n, e.stableBasis, e.acrossBasis);
  return e;
}

void validate(const EquilibriumOptionsNd& o) {
  checkSearchNd("findEquilibriaNd", o.lo, o.hi, o.gridPerAxis, o.randomSeeds);
  if (!(o.jacobianStep > 0.0) || !(o.residualTolerance > 0.0) || !(o.mergeDistance >= 0.0) ||
      !(o.nonsmoothTolerance > 0.0) || !(o.degenerateTolerance > 0.0))
    throw std::invalid_argument("findEquilibriaNd: steps and tolerances must be positive");
}

}  // namespace

std::vector<EquilibriumNd> findEquilibriaNd(const FieldNd& u, const DomainNd& inDomain,
                                            const EquilibriumOptionsNd& o) {
  validate(o);
  NewtonNdField field;
  field.value = [&u](const Vec& y, Vec& out) { return finiteValue(u, y, out); };
  field.jacobian = [&u, &o](const Vec& y, MatrixXd& j) { return centralJacobian(u, o, y, j); };
  field.admissible = [&u, &inDomain](const Vec& y) {
    Vec out;
    return (!inDomain || inDomain(y)) && finiteValue(u, y, out);
  };
  const NewtonNdLimits limits{o.lo, o.hi, o.maxIterations, o.residualTolerance,
                              localRadiusNd(o.lo, o.hi, o.gridPerAxis, o.localRadius)};
  const std::vector<NewtonNdRun> merged = multistartNd(
      field, limits,
      multistartSeedsNd(o.lo, o.hi, o.gridPerAxis, o.seed, o.randomSeeds, o.extraSeeds),
      o.mergeDistance);
  std::vector<EquilibriumNd> out;
  for (const NewtonNdRun& r : merged) {
    const double jNorm = spectralNorm(r.j);
    double kink = kinkRatio(u, o, r.x, jNorm, 1.0);
    // A kink through the point keeps its jump at a quarter of the step; curvature does not.
    if (kink > o.nonsmoothTolerance && kinkRatio(u, o, r.x, jNorm, 0.25) <= 0.5 * kink)
      kink = std::min(kink, o.nonsmoothTolerance);
    out.push_back(classify(r.x, r.j, r.f.norm(), kink, o));
  }
  std::sort(out.begin(), out.end(), [](const EquilibriumNd& a, const EquilibriumNd& b) {
    if (a.kind != b.kind) return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    return lexLessNd(a.position, b.position);
  });
  return out;
}

}  // namespace hb
