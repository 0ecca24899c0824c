// One local Newton / Levenberg-Marquardt run on F = 0 in R^n and the multistart seeds, see
// newton_nd.hpp.
#include "analysis/newton_nd.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"

namespace hb {
namespace {

using Eigen::MatrixXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxHalvings = 30;
constexpr int kMaxDampingRaises = 8;
constexpr double kArmijo = 1e-4;

bool inBoxNd(const Vec& lo, const Vec& hi, const Vec& x) {
  return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
}

double spectralNorm(const MatrixXd& j, bool symmetric) {
  if (symmetric) {
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(j, Eigen::EigenvaluesOnly);
    return es.eigenvalues().cwiseAbs().maxCoeff();
  }
  Eigen::JacobiSVD<MatrixXd> svd(j);
  return svd.singularValues()[0];
}

double acceptThresholdNd(double tolerance, const Vec& x, double jNorm) {
  return tolerance * std::max(1.0, jNorm * std::max(1.0, x.cwiseAbs().maxCoeff()));
}

// F, J and admissibility (the box, then the caller's set) of one run.
class ProbeNd {
 public:
  ProbeNd(const NewtonNdField& f, const NewtonNdLimits& l) : f_(f), l_(l) {}
  std::optional<Vec> value(const Vec& x) const {
    Vec out(x.size());
    if (!f_.value(x, out)) return std::nullopt;
    return out;
  }
  std::optional<MatrixXd> jacobian(const Vec& x) const {
    MatrixXd j;
    if (!f_.jacobian(x, j)) return std::nullopt;
    return j;
  }
  bool admissible(const Vec& x) const {
    return inBoxNd(l_.lo, l_.hi, x) && (!f_.admissible || f_.admissible(x));
  }
  const NewtonNdLimits& limits() const { return l_; }
  bool symmetric() const { return f_.symmetric; }

 private:
  const NewtonNdField& f_;
  const NewtonNdLimits& l_;
};

// Largest alpha in (0, 1] keeping x + alpha s inside the box.
double boxStepLimit(const NewtonNdLimits& o, const Vec& x, const Vec& s) {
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
bool lineSearch(const ProbeNd& p, const NewtonNdRun& at, const Vec& s, Vec& x, Vec& f) {
  const double phi = 0.5 * at.f.squaredNorm();
  const double slope = (at.j.transpose() * Eigen::VectorXd(at.f)).dot(Eigen::VectorXd(s));
  if (!(slope < 0.0)) return false;
  double alpha = boxStepLimit(p.limits(), at.x, s);
  for (int k = 0; k < kMaxHalvings && alpha > 0.0; ++k, alpha *= 0.5) {
    const Vec trial = at.x + alpha * s;
    if (!p.admissible(trial)) continue;
    const auto ft = p.value(trial);
    if (!ft) continue;
    if (0.5 * ft->squaredNorm() <= phi + kArmijo * alpha * slope) {
      x = trial;
      f = *ft;
      return true;
    }
  }
  return false;
}

}  // namespace

void checkSearchNd(const char* who, const Vec& lo, const Vec& hi, int gridPerAxis,
                   int randomSeeds) {
  const auto n = lo.size();
  if (n < 1 || n > kMaxStateDim || hi.size() != n || !lo.allFinite() || !hi.allFinite() ||
      (hi.array() < lo.array()).any())
    throw std::invalid_argument(std::string(who) + ": box must be finite with lo <= hi");
  if (std::pow(std::max(gridPerAxis, 0), static_cast<double>(n)) > 1e7 || randomSeeds > 10000000)
    throw std::invalid_argument(std::string(who) + ": more than 10^7 seeds");
}

bool lexLessNd(const Vec& a, const Vec& b) {
  for (int i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
}

Eigen::VectorXd canonicalSignNd(Eigen::VectorXd v) {
  v.normalize();
  Eigen::Index i = 0;
  v.cwiseAbs().maxCoeff(&i);
  return v[i] < 0.0 ? Eigen::VectorXd(-v) : v;
}

std::optional<NewtonNdRun> newtonRunNd(const NewtonNdField& field, const NewtonNdLimits& o,
                                       const Vec& seed) {
  const ProbeNd p(field, o);
  auto f0 = p.value(seed);
  if (!f0) return std::nullopt;
  NewtonNdRun r{seed, *f0, MatrixXd()};
  double mu = 0.0;
  for (int it = 0; it < o.maxIterations && r.f.squaredNorm() > 0.0; ++it) {
    const auto j = p.jacobian(r.x);
    if (!j) return std::nullopt;
    r.j = *j;
    const double j2 = std::max(r.j.squaredNorm(), std::numeric_limits<double>::min());
    const bool converged = r.f.norm() <= acceptThresholdNd(o.tolerance, r.x, std::sqrt(j2));
    Vec x, f;
    bool stepped = false;
    for (int raise = 0; raise <= kMaxDampingRaises && !stepped; ++raise) {
      if (const auto s = direction(r.j, r.f, mu)) stepped = lineSearch(p, r, *s, x, f);
      if (!stepped && converged) break;
      if (!stepped) mu = (mu == 0.0) ? 1e-8 * j2 : 100.0 * mu;
    }
    if (!stepped) break;
    const double moved = (x - r.x).norm();
    r.x = x;
    r.f = f;
    if ((r.x - seed).norm() > o.radius) return std::nullopt;  // another seed's point
    mu = (mu < 1e-6 * j2) ? 0.0 : 0.1 * mu;
    if (moved <= 4.0 * kEps * std::max(1.0, r.x.norm())) break;
  }
  const auto j = p.jacobian(r.x);
  if (!j) return std::nullopt;
  r.j = *j;
  if (r.f.norm() > acceptThresholdNd(o.tolerance, r.x, spectralNorm(r.j, p.symmetric())))
    return std::nullopt;
  if (!p.admissible(r.x)) return std::nullopt;
  return r;
}

double localRadiusNd(const Vec& lo, const Vec& hi, int gridPerAxis, double localRadius) {
  const Vec cell = (hi - lo) / std::max(gridPerAxis, 1);
  return localRadius > 0 ? localRadius : 2.0 * std::max(cell.norm(), 1e-12);
}

std::vector<NewtonNdRun> multistartNd(const NewtonNdField& f, const NewtonNdLimits& limits,
                                      const std::vector<Vec>& seeds, double mergeDistance) {
  std::vector<NewtonNdRun> merged;
  for (const Vec& s : seeds) {
    if (!inBoxNd(limits.lo, limits.hi, s) || (f.admissible && !f.admissible(s))) continue;
    const auto r = newtonRunNd(f, limits, s);
    if (!r) continue;
    bool known = false;
    for (NewtonNdRun& m : merged)
      if ((m.x - r->x).norm() <= mergeDistance) {
        if (r->f.norm() < m.f.norm()) m = *r;  // ties keep the earlier seed's
        known = true;
        break;
      }
    if (!known) merged.push_back(*r);
  }
  return merged;
}

std::vector<Vec> multistartSeedsNd(const Vec& lo, const Vec& hi, int gridPerAxis,
                                   std::uint64_t seed, int randomSeeds,
                                   const std::vector<Vec>& extra) {
  const int n = static_cast<int>(lo.size());
  const int g = std::max(gridPerAxis, 0);
  std::vector<Vec> out;
  const Vec cell = (hi - lo) / std::max(g, 1);
  if (g > 0) {
    std::vector<int> idx(n, 0);
    while (true) {
      Vec x(n);
      for (int i = 0; i < n; ++i) x[i] = lo[i] + (idx[i] + 0.5) * cell[i];
      out.push_back(x);
      int i = 0;
      while (i < n && ++idx[i] == g) idx[i++] = 0;
      if (i == n) break;
    }
  }
  Rng rng(seed);
  for (int k = 0; k < randomSeeds; ++k) {
    Vec x(n);
    for (int i = 0; i < n; ++i) x[i] = rng.uniform(lo[i], hi[i]);  // fixed draw order
    out.push_back(x);
  }
  for (const Vec& x : extra)
    if (x.size() == lo.size()) out.push_back(x);
  return out;
}

}  // namespace hb
