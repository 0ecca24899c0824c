#include "experiment/own_saddles.hpp"

#include <tuple>

#include "analysis/equilibria.hpp"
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
  const std::vector<Eigen::Vector2d> curve = stableManifoldCurve(u, free, e.position, v);
  std::vector<Vec> points;
  for (const Eigen::Vector2d& p : curve) points.push_back(vec(p));
  if (points.size() >= 3)
    b.boundary = std::make_shared<PolylineBoundary>(points, orientation);
  else
    b.boundary = std::make_shared<HyperplaneBoundary>(b.saddle, vec(orientation * across));
  if (obstacles.clearance(b.saddle).distance < kStartClearance)
    for (const Vec& p : points)
      if (obstacles.clearance(p).distance >= kStartClearance) {
        b.startAt = p;
        break;
      }
  return b;
}

}  // namespace

std::vector<Problem::SaddleBoundary> ownSaddles(const Controller& field, const EnvironmentSpec& map,
                                                const DistanceField& obstacles,
                                                const std::vector<Vec>& hints, int grid,
                                                int randomSeeds) {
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

}  // namespace hb
