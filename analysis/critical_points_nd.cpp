// Critical points of a LyapunovFunction on R^n: multistart local Newton / Levenberg-Marquardt on
// grad V = 0, see critical_points_nd.hpp.
#include "analysis/critical_points_nd.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/rng.hpp"

namespace hb {
namespace {

using Eigen::MatrixXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxHalvings = 30;
constexpr int kMaxDampingRaises = 8;
constexpr double kArmijo = 1e-4;

// The unit vector along v with its largest-magnitude component positive (ties: the first).
Eigen::VectorXd canonicalSignNd(Eigen::VectorXd v) {
  v.normalize();
  Eigen::Index i = 0;
  v.cwiseAbs().maxCoeff(&i);
  return v[i] < 0.0 ? Eigen::VectorXd(-v) : v;
}

bool inBoxNd(const Vec& lo, const Vec& hi, const Vec& x) {
  return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
}

double spectralNorm(const MatrixXd& h) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(h, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

double acceptThresholdNd(double tolerance, const Vec& x, double jNorm) {
  return tolerance * std::max(1.0, jNorm * std::max(1.0, x.cwiseAbs().maxCoeff()));
}

// V, its gradient and Hessian on R^n, guarded by the box and the caller's domain.
class ProbeNd {
 public:
  ProbeNd(const LyapunovFunction& v, const std::function<bool(const Vec&)>& inDomain,
          const CriticalPointOptionsNd& o)
      : v_(v), inDomain_(inDomain), o_(o) {}

  std::optional<Vec> gradient(const Vec& x) const {
    Vec g(x.size());
    if (!std::isfinite(v_.valueAndGradient(x, g))) return std::nullopt;
    if (g.size() != x.size())
      throw std::invalid_argument("findCriticalPointsNd: gradient has the wrong dimension");
    if (!g.allFinite()) return std::nullopt;
    return g;
  }
  bool admissible(const Vec& x) const {
    return inBoxNd(o_.lo, o_.hi, x) && (!inDomain_ || inDomain_(x)) && std::isfinite(v_.value(x));
  }
  std::optional<MatrixXd> hessian(const Vec& x) const {
    MatrixXd h;
    if (!centralHessian(v_, x, o_.hessianStep, h)) return std::nullopt;
    return h;
  }
  double value(const Vec& x) const { return v_.value(x); }

 private:
  const LyapunovFunction& v_;
  const std::function<bool(const Vec&)>& inDomain_;
  const CriticalPointOptionsNd& o_;
};

struct RunNd {
  Vec x, f;
  MatrixXd j;
};

// Largest alpha in (0, 1] keeping x + alpha s inside the box.
double boxStepLimit(const CriticalPointOptionsNd& o, const Vec& x, const Vec& s) {
  double alpha = 1.0;
  for (int i = 0; i < x.size(); ++i) {
    if (s[i] > 0.0) alpha = std::min(alpha, (o.hi[i] - x[i]) / s[i]);
    if (s[i] < 0.0) alpha = std::min(alpha, (o.lo[i] - x[i]) / s[i]);
  }
  return std::max(alpha, 0.0);
}

std::optional<Vec> direction(const MatrixXd& j, const Vec& f, double mu) {
  Eigen::VectorXd s;
  const Eigen::VectorXd fx = f;
  if (mu == 0.0) {
    Eigen::FullPivLU<MatrixXd> lu(j);
    if (!lu.isInvertible()) return std::nullopt;
    s = lu.solve(-fx);
  } else {
    const MatrixXd a = j.transpose() * j + mu * MatrixXd::Identity(j.rows(), j.cols());
    s = a.ldlt().solve(-(j.transpose() * fx));
  }
  if (!s.allFinite()) return std::nullopt;
  return Vec(s);
}

// Armijo backtracking on |f|^2 / 2 along s, admissible trials only.
bool lineSearch(const ProbeNd& p, const CriticalPointOptionsNd& o, const RunNd& at, const Vec& s,
                Vec& x, Vec& f) {
  const double phi = 0.5 * at.f.squaredNorm();
  const double slope = (at.j.transpose() * Eigen::VectorXd(at.f)).dot(Eigen::VectorXd(s));
  if (!(slope < 0.0)) return false;
  double alpha = boxStepLimit(o, at.x, s);
  for (int k = 0; k < kMaxHalvings && alpha > 0.0; ++k, alpha *= 0.5) {
    const Vec trial = at.x + alpha * s;
    if (!p.admissible(trial)) continue;
    const auto ft = p.gradient(trial);
    if (!ft) continue;
    if (0.5 * ft->squaredNorm() <= phi + kArmijo * alpha * slope) {
      x = trial;
      f = *ft;
      return true;
    }
  }
  return false;
}

// One seed's local run (as planar_newton.cpp's newtonRun, plus the locality bound).
std::optional<RunNd> runFrom(const ProbeNd& p, const CriticalPointOptionsNd& o, double radius,
                             const Vec& seed) {
  auto f0 = p.gradient(seed);
  if (!f0) return std::nullopt;
  RunNd r{seed, *f0, MatrixXd()};
  double mu = 0.0;
  for (int it = 0; it < o.maxIterations && r.f.squaredNorm() > 0.0; ++it) {
    const auto j = p.hessian(r.x);
    if (!j) return std::nullopt;
    r.j = *j;
    const double j2 = std::max(r.j.squaredNorm(), std::numeric_limits<double>::min());
    const bool converged = r.f.norm() <= acceptThresholdNd(o.gradientTolerance, r.x, std::sqrt(j2));
    Vec x, f;
    bool stepped = false;
    for (int raise = 0; raise <= kMaxDampingRaises && !stepped; ++raise) {
      if (const auto s = direction(r.j, r.f, mu)) stepped = lineSearch(p, o, r, *s, x, f);
      if (!stepped && converged) break;
      if (!stepped) mu = (mu == 0.0) ? 1e-8 * j2 : 100.0 * mu;
    }
    if (!stepped) break;
    const double moved = (x - r.x).norm();
    r.x = x;
    r.f = f;
    if ((r.x - seed).norm() > radius) return std::nullopt;  // another seed's point
    mu = (mu < 1e-6 * j2) ? 0.0 : 0.1 * mu;
    if (moved <= 4.0 * kEps * std::max(1.0, r.x.norm())) break;
  }
  const auto j = p.hessian(r.x);
  if (!j) return std::nullopt;
  r.j = *j;
  if (r.f.norm() > acceptThresholdNd(o.gradientTolerance, r.x, spectralNorm(r.j)))
    return std::nullopt;
  if (!p.admissible(r.x)) return std::nullopt;
  return r;
}

// Grid cell centres (odometer order, first coordinate fastest), then random points.
std::vector<Vec> seeds(const CriticalPointOptionsNd& o) {
  const int n = static_cast<int>(o.lo.size());
  const int g = std::max(o.gridPerAxis, 0);
  std::vector<Vec> out;
  const Vec cell = (o.hi - o.lo) / std::max(g, 1);
  if (g > 0) {
    std::vector<int> idx(n, 0);
    while (true) {
      Vec x(n);
      for (int i = 0; i < n; ++i) x[i] = o.lo[i] + (idx[i] + 0.5) * cell[i];
      out.push_back(x);
      int i = 0;
      while (i < n && ++idx[i] == g) idx[i++] = 0;
      if (i == n) break;
    }
  }
  Rng rng(o.seed);
  for (int k = 0; k < o.randomSeeds; ++k) {
    Vec x(n);
    for (int i = 0; i < n; ++i) x[i] = rng.uniform(o.lo[i], o.hi[i]);  // fixed draw order
    out.push_back(x);
  }
  for (const Vec& x : o.extraSeeds)
    if (x.size() == o.lo.size()) out.push_back(x);
  return out;
}

void validate(const CriticalPointOptionsNd& o) {
  const auto n = o.lo.size();
  if (n < 1 || n > kMaxStateDim || o.hi.size() != n || !o.lo.allFinite() || !o.hi.allFinite() ||
      (o.hi.array() < o.lo.array()).any())
    throw std::invalid_argument("findCriticalPointsNd: box must be finite with lo <= hi");
  if (!(o.hessianStep > 0.0) || !(o.gradientTolerance > 0.0) || !(o.mergeDistance >= 0.0))
    throw std::invalid_argument("findCriticalPointsNd: steps and tolerances must be positive");
  // Bound the work: gridPerAxis^n seeds.
  if (std::pow(std::max(o.gridPerAxis, 0), static_cast<double>(n)) > 1e7 ||
      o.randomSeeds > 10000000)
    throw std::invalid_argument("findCriticalPointsNd: more than 10^7 seeds");
}

bool lexLess(const Vec& a, const Vec& b) {
  for (int i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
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
  const ProbeNd probe(v, inDomain, o);
  const Vec cell = (o.hi - o.lo) / std::max(o.gridPerAxis, 1);
  const double radius = o.localRadius > 0 ? o.localRadius : 2.0 * std::max(cell.norm(), 1e-12);
  std::vector<RunNd> merged;
  for (const Vec& s : seeds(o)) {
    if (!probe.admissible(s)) continue;
    const auto r = runFrom(probe, o, radius, s);
    if (!r) continue;
    bool known = false;
    for (RunNd& m : merged) {
      if ((m.x - r->x).norm() <= o.mergeDistance) {
        if (r->f.norm() < m.f.norm()) m = *r;  // ties keep the earlier seed's
        known = true;
        break;
      }
    }
    if (!known) merged.push_back(*r);
  }
  std::vector<CriticalPointNd> out;
  out.reserve(merged.size());
  for (const RunNd& r : merged)
    out.push_back(
        classifyCriticalPoint(r.x, r.j, r.f.norm(), probe.value(r.x), o.degenerateTolerance));
  std::sort(out.begin(), out.end(), [](const CriticalPointNd& a, const CriticalPointNd& b) {
    if (a.kind != b.kind) return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    return lexLess(a.position, b.position);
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
