// Critical points of a LyapunovFunction on R^n: multistart local Newton / Levenberg-Marquardt on
// grad V = 0 (analysis/newton_nd.hpp), see critical_points_nd.hpp.
#include "analysis/critical_points_nd.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "analysis/newton_nd.hpp"

namespace hb {
namespace {

using Eigen::MatrixXd;

// grad V as the field F of newtonRunNd, its Hessian as J, admissible where V is finite.
NewtonNdField gradientField(const LyapunovFunction& v,
                            const std::function<bool(const Vec&)>& inDomain,
                            const CriticalPointOptionsNd& o) {
  NewtonNdField f;
  f.value = [&v](const Vec& x, Vec& g) {
    if (!std::isfinite(v.valueAndGradient(x, g))) return false;
    if (g.size() != x.size())
      throw std::invalid_argument("findCriticalPointsNd: gradient has the wrong dimension");
    return static_cast<bool>(g.allFinite());
  };
  f.jacobian = [&v, &o](const Vec& x, MatrixXd& h) {
    return centralHessian(v, x, o.hessianStep, h);
  };
  f.admissible = [&v, &inDomain](const Vec& x) {
    return (!inDomain || inDomain(x)) && std::isfinite(v.value(x));
  };
  f.symmetric = true;
  return f;
}

void validate(const CriticalPointOptionsNd& o) {
  checkSearchNd("findCriticalPointsNd", o.lo, o.hi, o.gridPerAxis, o.randomSeeds);
  if (!(o.hessianStep > 0.0) || !(o.gradientTolerance > 0.0) || !(o.mergeDistance >= 0.0))
    throw std::invalid_argument("findCriticalPointsNd: steps and tolerances must be positive");
}

}  // namespace

bool centralHessian(const LyapunovFunction& v, const Vec& x, double h, MatrixXd& out) {
  const int n = static_cast<int>(x.size());
  out.resize(n, n);
  Vec gp(n), gm(n);
  for (int j = 0; j < n; ++j) {
    const double step = h * std::max(1.0, std::abs(x[j]));
    Vec plus = x, minus = x;
    plus[j] += step;
    minus[j] -= step;
    if (!std::isfinite(v.valueAndGradient(plus, gp)) ||
        !std::isfinite(v.valueAndGradient(minus, gm)))
      return false;
    out.col(j) = Eigen::VectorXd((gp - gm) / (plus[j] - minus[j]));
  }
  out = 0.5 * (out + out.transpose()).eval();
  return out.allFinite();
}

CriticalPointNd classifyCriticalPoint(const Vec& x, const MatrixXd& hessian, double gradientNorm,
                                      double value, double degenerateTolerance) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(hessian);
  CriticalPointNd p;
  p.position = x;
  p.eigenvalues = es.eigenvalues();  // ascending
  p.eigenvectors = es.eigenvectors();
  for (int i = 0; i < p.eigenvectors.cols(); ++i)
    p.eigenvectors.col(i) = canonicalSignNd(p.eigenvectors.col(i));
  p.gradientNorm = gradientNorm;
  p.value = value;
  const double scale = p.eigenvalues.cwiseAbs().maxCoeff();
  const double floor = degenerateTolerance * scale;
  if (scale == 0.0 || (p.eigenvalues.cwiseAbs().array() <= floor).any())
    p.kind = CriticalKind::kDegenerate;
  else if (p.eigenvalues[0] > 0.0)
    p.kind = CriticalKind::kMinimum;
  else if (p.eigenvalues[p.eigenvalues.size() - 1] < 0.0)
    p.kind = CriticalKind::kMaximum;
  else
    p.kind = CriticalKind::kSaddle;
  return p;
}

std::vector<CriticalPointNd> findCriticalPointsNd(const LyapunovFunction& v,
                                                  const std::function<bool(const Vec&)>& inDomain,
                                                  const CriticalPointOptionsNd& o) {
  validate(o);
  const NewtonNdField field = gradientField(v, inDomain, o);
  const NewtonNdLimits limits{o.lo, o.hi, o.maxIterations, o.gradientTolerance,
                              localRadiusNd(o.lo, o.hi, o.gridPerAxis, o.localRadius)};
  const std::vector<NewtonNdRun> merged = multistartNd(
      field, limits,
      multistartSeedsNd(o.lo, o.hi, o.gridPerAxis, o.seed, o.randomSeeds, o.extraSeeds),
      o.mergeDistance);
  std::vector<CriticalPointNd> out;
  out.reserve(merged.size());
  for (const NewtonNdRun& r : merged)
    out.push_back(classifyCriticalPoint(r.x, r.j, r.f.norm(), v.value(r.x), o.degenerateTolerance));
  std::sort(out.begin(), out.end(), [](const CriticalPointNd& a, const CriticalPointNd& b) {
    if (a.kind != b.kind) return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    return lexLessNd(a.position, b.position);
  });
  return out;
}

Eigen::MatrixXd CriticalPointNd::unstableBasis() const {
  const int n = static_cast<int>(eigenvalues.size());
  Eigen::MatrixXd out(eigenvectors.rows(), morseIndex());
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (eigenvalues[i] < 0) out.col(k++) = eigenvectors.col(i);
  return out;
}

Eigen::MatrixXd CriticalPointNd::stableBasis() const {
  const int n = static_cast<int>(eigenvalues.size());
  const int m = static_cast<int>((eigenvalues.array() > 0).count());
  Eigen::MatrixXd out(eigenvectors.rows(), m);
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (eigenvalues[i] > 0) out.col(k++) = eigenvectors.col(i);
  return out;
}

}  // namespace hb
