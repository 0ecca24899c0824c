// Multistart damped Newton / Levenberg-Marquardt on a planar F(x) = 0, see planar_newton.hpp.
#include "analysis/planar_newton.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"

namespace hb {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxHalvings = 30;      // line-search backtracking steps per attempt
constexpr int kMaxDampingRaises = 8;  // LM damping increases per iteration before giving up
constexpr double kArmijo = 1e-4;

// Largest alpha in (0, 1] keeping x + alpha s inside the box: Newton from a far seed often
// overshoots, and clipping the step (then backtracking) keeps such seeds useful.
double boxStepLimit(const MultistartSearch& o, const Vector2d& x, const Vector2d& s) {
  double alpha = 1.0;
  for (int i = 0; i < 2; ++i) {
    if (s[i] > 0.0) alpha = std::min(alpha, (o.hi[i] - x[i]) / s[i]);
    if (s[i] < 0.0) alpha = std::min(alpha, (o.lo[i] - x[i]) / s[i]);
  }
  return std::max(alpha, 0.0);
}

// Newton direction for mu == 0 (nullopt if J is singular), Levenberg-Marquardt direction
// -(J^T J + mu I)^{-1} J^T f otherwise.
std::optional<Vector2d> direction(const Matrix2d& j, const Vector2d& f, double mu) {
  Vector2d s;
  if (mu == 0.0) {
    Eigen::FullPivLU<Matrix2d> lu(j);
    if (!lu.isInvertible()) return std::nullopt;
    s = lu.solve(-f);
  } else {
    s = (j.transpose() * j + mu * Matrix2d::Identity()).ldlt().solve(-(j.transpose() * f));
  }
  if (!s.allFinite()) return std::nullopt;
  return s;
}

struct Step {
  Vector2d x;
  Vector2d f;
};

// Backtracking line search on phi = |f|^2 / 2 along s (Armijo), admissible trials only.
std::optional<Step> lineSearch(const PlanarSystem& system, const MultistartSearch& o,
                               const Vector2d& x, const Vector2d& f, const Matrix2d& j,
                               const Vector2d& s) {
  const double phi = 0.5 * f.squaredNorm();
  const double slope = (j.transpose() * f).dot(s);  // d phi / d alpha at 0 (grad phi = J^T f)
  if (!(slope < 0.0)) return std::nullopt;
  double alpha = boxStepLimit(o, x, s);
  for (int k = 0; k < kMaxHalvings && alpha > 0.0; ++k, alpha *= 0.5) {
    const Vector2d trial = x + alpha * s;
    if (!system.admissible(trial)) continue;
    const auto ft = system.residual(trial);
    if (!ft) continue;
    if (0.5 * ft->squaredNorm() <= phi + kArmijo * alpha * slope) return Step{trial, *ft};
  }
  return std::nullopt;
}

}  // namespace

std::optional<NewtonRun> newtonRun(const PlanarSystem& system, const MultistartSearch& o,
                                   double tolerance, Vector2d x) {
  auto f = system.residual(x);
  if (!f) return std::nullopt;
  double mu = 0.0;
  for (int it = 0; it < o.maxIterations && f->squaredNorm() > 0.0; ++it) {
    const auto j = system.jacobian(x);
    if (!j) return std::nullopt;
    const double j2 = std::max(j->squaredNorm(), std::numeric_limits<double>::min());
    const bool converged = f->norm() <= acceptThreshold(tolerance, x, std::sqrt(j2));
    std::optional<Step> step;
    for (int raise = 0; raise <= kMaxDampingRaises && !step; ++raise) {
      if (const auto s = direction(*j, *f, mu)) step = lineSearch(system, o, x, *f, *j, *s);
      // At convergence a failed search means rounding noise, not bad damping: stop.
      if (!step && converged) break;
      if (!step) mu = (mu == 0.0) ? 1e-8 * j2 : 100.0 * mu;
    }
    if (!step) break;
    const double moved = (step->x - x).norm();
    x = step->x;
    f = step->f;
    mu = (mu < 1e-6 * j2) ? 0.0 : 0.1 * mu;  // back towards pure Newton after success
    if (moved <= 4.0 * kEps * std::max(1.0, x.norm())) break;
  }
  const auto j = system.jacobian(x);
  if (!j) return std::nullopt;
  return NewtonRun{x, *f, *j};
}

double acceptThreshold(double tolerance, const Vector2d& x, double jNorm) {
  return tolerance * std::max(1.0, jNorm * std::max(1.0, x.cwiseAbs().maxCoeff()));
}

std::optional<NewtonRun> acceptedRun(const PlanarSystem& system, const MultistartSearch& search,
                                     double tolerance, MatrixNorm norm, const Vector2d& x0) {
  const auto run = newtonRun(system, search, tolerance, x0);
  if (!run) return std::nullopt;
  if (run->f.norm() > acceptThreshold(tolerance, run->x, norm(run->j))) return std::nullopt;
  if (!system.admissible(run->x)) return std::nullopt;  // defensive: iterates are admissible
  return run;
}

std::vector<NewtonRun> multistartRoots(const PlanarSystem& system, const MultistartSearch& search,
                                       double tolerance, MatrixNorm norm, const char* who) {
  if (!search.lo.allFinite() || !search.hi.allFinite() ||
      (search.hi.array() < search.lo.array()).any())
    throw std::invalid_argument(std::string(who) + ": box must be finite with lo <= hi");
  if (!(search.mergeDistance >= 0.0))
    throw std::invalid_argument(std::string(who) + ": steps and tolerances must be positive");
  std::vector<NewtonRun> merged;
  for (const Vector2d& s : multistartSeeds(search)) {
    if (!system.admissible(s)) continue;
    if (const auto c = acceptedRun(system, search, tolerance, norm, s))
      mergeRoot(merged, *c, search.mergeDistance);
  }
  return merged;
}

std::vector<Vector2d> multistartSeeds(const MultistartSearch& o) {
  std::vector<Vector2d> out;
  const int n = std::max(o.gridPerAxis, 0);
  out.reserve(static_cast<std::size_t>(n) * n + std::max(o.randomSeeds, 0));
  const Vector2d cell = (o.hi - o.lo) / std::max(n, 1);
  // Cell centres: never exactly on the box boundary.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      out.push_back(o.lo + Vector2d((i + 0.5) * cell.x(), (j + 0.5) * cell.y()));
    }
  }
  Rng rng(o.seed);
  for (int k = 0; k < o.randomSeeds; ++k) {
    const double x = rng.uniform(o.lo.x(), o.hi.x());  // separate statements: fixed draw order
    const double y = rng.uniform(o.lo.y(), o.hi.y());
    out.emplace_back(x, y);
  }
  out.insert(out.end(), o.extraSeeds.begin(), o.extraSeeds.end());
  return out;
}

void mergeRoot(std::vector<NewtonRun>& roots, const NewtonRun& run, double mergeDistance) {
  for (NewtonRun& r : roots) {
    if ((r.x - run.x).norm() <= mergeDistance) {
      if (run.f.norm() < r.f.norm()) r = run;
      return;
    }
  }
  roots.push_back(run);
}

Vector2d canonicalSign(Vector2d v) {
  v.normalize();
  const int i = std::abs(v[0]) >= std::abs(v[1]) ? 0 : 1;
  return v[i] < 0.0 ? Vector2d(-v) : v;
}

bool inBox(const Vector2d& lo, const Vector2d& hi, const Vector2d& x) {
  return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
}

}  // namespace hb
