#include "experiment/own_saddles.hpp"

#include <cmath>
#include <tuple>

#include "analysis/equilibria.hpp"
#include "analysis/equilibria_nd.hpp"
#include "analysis/stable_manifold_curve.hpp"
#include "construction/map_fields.hpp"  // criticalSearchSeeds
#include "core/polyline_boundary.hpp"

namespace hb {
namespace {

Vec vec(const Eigen::Vector2d& y) {
  Vec v(2);
  v << y.x(), y.y();
  return v;
}

// The field of `c` in mode 0 as a PlanarField (no allocation per call: Vec is inline).
PlanarField planarField(const Controller& c) {
  return [&c](const Eigen::Vector2d& y) {
    Vec u(2);
    c.control(vec(y), 0, u);
    return Eigen::Vector2d(u[0], u[1]);
  };
}

// The boundary of saddle e: its traced stable manifold, oriented along the unstable direction.
Problem::SaddleBoundary boundaryOf(const Equilibrium& e, const PlanarField& u,
                                   const PlanarDomain& free, const DistanceField& obstacles) {
  const Eigen::Vector2d v = e.stableDirection;
  const Eigen::Vector2d across(-v.y(), v.x());
  const double orientation = across.dot(e.unstableDirection) >= 0 ? 1.0 : -1.0;
  Problem::SaddleBoundary b;
  b.saddle = vec(e.position);
  b.unstableRate = e.eigenvaluesReal[1];
  b.stableRate = e.eigenvaluesReal[0];
  const std::vector<Eigen::Vector2d> curve = stableManifoldCurve(u, free, e.position, v);
  std::vector<Vec> points;
  for (const Eigen::Vector2d& p : curve) points.push_back(vec(p));
  if (points.size() >= 3)
    b.boundary = std::make_shared<PolylineBoundary>(points, orientation);
  else
    b.boundary = std::make_shared<HyperplaneBoundary>(b.saddle, vec(orientation * across));
  // A saddle next to an obstacle: its start set goes to the clear point of its stable manifold
  // nearest to it, on either branch (as on 3-D maps).
  if (obstacles.clearance(b.saddle).distance < kStartClearance)
    for (const Vec& p : points)
      if (obstacles.clearance(p).distance >= kStartClearance &&
          (b.startAt.size() == 0 || (p - b.saddle).norm() < (b.startAt - b.saddle).norm()))
        b.startAt = p;
  return b;
}

}  // namespace

std::vector<Problem::SaddleBoundary> ownSaddles(const Controller& field, const EnvironmentSpec& map,
                                                const DistanceField& obstacles,
                                                const std::vector<Vec>& hints, int grid,
                                                int randomSeeds) {
  if (map.dimension() != 2) return ownSaddlesNd(field, map, obstacles, hints, grid, randomSeeds);
  EquilibriumOptions o;
  o.lo = Eigen::Vector2d(map.boundsLo[0], map.boundsLo[1]);
  o.hi = Eigen::Vector2d(map.boundsHi[0], map.boundsHi[1]);
  o.gridPerAxis = grid > 0 ? grid : kOwnSaddleGrid;
  o.randomSeeds = randomSeeds > 0 ? randomSeeds : kOwnSaddleRandomSeeds;
  if (const auto coarse = criticalSearchSeeds()) std::tie(o.gridPerAxis, o.randomSeeds) = *coarse;
  for (const Vec& h : hints) o.extraSeeds.emplace_back(h[0], h[1]);
  const PlanarDomain free = [&obstacles, &o](const Eigen::Vector2d& y) {
    return (y.array() >= o.lo.array()).all() && (y.array() <= o.hi.array()).all() &&
           obstacles.clearance(vec(y)).distance > 0;
  };
  const PlanarField u = planarField(field);
  std::vector<Problem::SaddleBoundary> out;
  for (const Equilibrium& e : equilibriaOfController(field, 0, free, o))
    if (e.kind == EquilibriumKind::kSaddle) out.push_back(boundaryOf(e, u, free, obstacles));
  return out;
}

namespace {

// One branch of a 1-D stable manifold in R^n, traced by the backward flow in arc length
// (dy/ds = -u / |u|, RK4, 5 mm steps, at most 1 m) from s + 1e-5 v, until `free` fails or u
// vanishes: the first point at least kStartClearance from the obstacles, or empty.
Vec firstClearPoint(const FieldNd& u, const DomainNd& free, const DistanceField& obstacles,
                    const Vec& s, const Vec& v, double& length) {
  constexpr double kStep = 0.005, kMaxLength = 1.0;
  const auto slope = [&u](const Vec& y, Vec& d) {
    if (!u(y, d) || !d.allFinite() || !(d.norm() > 0)) return false;
    d = -d / d.norm();
    return true;
  };
  Vec y = s + 1e-5 * v, k1, k2, k3, k4;
  for (length = 0.0; length < kMaxLength && free(y); length += kStep) {
    if (obstacles.clearance(y).distance >= kStartClearance) return y;
    if (!slope(y, k1) || !slope(y + 0.5 * kStep * k1, k2) || !slope(y + 0.5 * kStep * k2, k3) ||
        !slope(y + kStep * k3, k4))
      break;
    y += kStep / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return Vec();
}

}  // namespace

std::vector<Problem::SaddleBoundary> ownSaddlesNd(const Controller& field,
                                                  const EnvironmentSpec& map,
                                                  const DistanceField& obstacles,
                                                  const std::vector<Vec>& hints, int grid,
                                                  int randomSeeds) {
  EquilibriumOptionsNd o;
  o.lo = map.boundsLo;
  o.hi = map.boundsHi;
  o.gridPerAxis = grid > 0 ? grid : kOwnSaddleGridNd;
  o.randomSeeds = randomSeeds > 0 ? randomSeeds : kOwnSaddleRandomSeedsNd;
  const auto coarse = criticalSearchSeeds();
  if (coarse)
    std::tie(o.gridPerAxis, o.randomSeeds) =
        std::make_pair(std::max(2, coarse->first / 2), coarse->second);
  // Each hint and a cloud of 3^n points within kOwnSaddleHintCloud of it (the coarse search of
  // the fuzz harnesses keeps the hints alone: it checks the code path, not the saddle count).
  const int n = static_cast<int>(o.lo.size());
  const int cloud = coarse ? 0 : static_cast<int>(std::pow(3, n));
  for (const Vec& h : hints) {
    o.extraSeeds.push_back(h);
    for (int i = 0; i < cloud; ++i) {
      Vec x = h;
      for (int j = 0, k = i; j < n; ++j, k /= 3) x[j] += kOwnSaddleHintCloud * (k % 3 - 1);
      o.extraSeeds.push_back(x);
    }
  }
  const FieldNd u = [&field](const Vec& y, Vec& out) {
    field.control(y, 0, out);
    return true;
  };
  const DomainNd free = [&obstacles, &o](const Vec& y) {
    return (y.array() >= o.lo.array()).all() && (y.array() <= o.hi.array()).all() &&
           obstacles.clearance(y).distance > 0;
  };
  std::vector<Problem::SaddleBoundary> out;
  for (const EquilibriumNd& e : findEquilibriaNd(u, free, o)) {
    if (e.kind != EquilibriumKind::kSaddle) continue;
    Problem::SaddleBoundary b;
    b.saddle = e.position;
    b.unstable = e.acrossBasis;
    b.stable = e.stableBasis.col(0);
    b.unstableRate = e.eigenvalues[e.eigenvalues.size() - 1].real();
    b.stableRate = e.eigenvalues[0].real();
    b.boundary = std::make_shared<HyperplaneBoundary>(b.saddle, Vec(b.unstable.col(0)));
    // A saddle next to an obstacle (a CBF-QP's lies on it): its start set goes to the nearest
    // point of its stable curve that is clear, on either branch.
    if (obstacles.clearance(b.saddle).distance < kStartClearance && e.stableBasis.cols() == 1) {
      double best = INFINITY, length = 0.0;
      for (double sign : {1.0, -1.0}) {
        const Vec p = firstClearPoint(u, free, obstacles, b.saddle, sign * b.stable, length);
        if (p.size() > 0 && length < best) best = length, b.startAt = p;
      }
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace hb
