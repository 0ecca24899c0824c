#include "construction/hybrid_construction3d.hpp"

#include <algorithm>

#include "construction/map_fields.hpp"  // criticalSearchSeeds

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/critical_points_nd.hpp"
#include "construction/blocking_walls3d.hpp"
#include "controllers/barrier_lyapunov.hpp"
#include "environments/map_limits.hpp"

namespace hb {
namespace {

constexpr double kDefaultWedgeHalfAngle = 37.5 * M_PI / 180.0;

Vec vec3(const Eigen::Vector3d& p) {
  Vec v(3);
  v << p[0], p[1], p[2];
  return v;
}

Eigen::Vector3d point(const Vec& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// How deep the body reaches below a along -b (bisection on the signed distance), capped.
double depthAlong(const DistanceField& body, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  double cap) {
  if (body.clearance(a - cap * b).distance <= 0) return cap;
  double lo = 0.0, hi = cap;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (body.clearance(a - mid * b).distance <= 0 ? lo : hi) = mid;
  }
  return lo;
}

// n: the saddle's most unstable direction (eigenvalues ascending: column 0), perpendicular to b.
Eigen::Vector3d sideDirection(const CriticalPointNd& c, const Eigen::Vector3d& b) {
  const Eigen::MatrixXd u = c.unstableBasis();
  for (int i = 0; i < u.cols(); ++i) {
    Eigen::Vector3d n = point(Vec(u.col(i)));
    n -= n.dot(b) * b;
    if (n.norm() > 1e-6) return n.normalized();
  }
  // Fallback: any unit vector perpendicular to b.
  const Eigen::Vector3d e =
      std::abs(b.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (e - e.dot(b) * b).normalized();
}

std::string formatPoint(const Vec& x) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}

}  // namespace

MapFields buildMapFields3dWith(const EnvironmentSpec& env, const DistanceFieldFactory& makeField) {
  const double width = env.controller.barrierWidth.value_or(map_limits::kDefaultBarrierWidth);
  MapFields f;
  f.obstacles = makeField(env.solids, env.vehicleRadius);
  f.barrier = Barrier(width);
  f.barrierClearance = f.obstacles;  // a single width in 3-D
  f.singleBarrierCriticalNd = criticalPoints3d(env, f);
  const double diag = (env.boundsHi - env.boundsLo).norm();
  const double h = env.controller.wedgeHalfAngle.value_or(kDefaultWedgeHalfAngle);
  const double length = 1.2 * diag + 3 * width;
  const double thickness = 1e-3 * diag;
  for (const CriticalPointNd& c : f.singleBarrierCriticalNd) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Clearance near = f.obstacles->clearance(point(c.position));
    if (near.obstacle < 0) continue;
    const Eigen::Vector3d a = near.nearest;
    const Eigen::Vector3d b = (point(c.position) - a).normalized();
    const Eigen::Vector3d n = sideDirection(c, b);
    const SolidSpec& o = env.solids[static_cast<std::size_t>(near.obstacle)];
    const auto body = makeField({o}, 0.0);
    // Edge depth: the saddle's distance from a (the walls then stay nearer than the obstacle
    // along the ray a + t b from t = depth sin(theta) / (1 - sin(theta)) < |s - a| on), at most
    // half the body's depth along -b (room for the edge's half-width). The edge must lie deeper
    // than the band where the two walls, inflated by the vehicle radius r, overlap: r/sin(theta).
    const double theta = M_PI / 2 - 2 * h;
    const double inside = thickness + env.vehicleRadius / std::sin(theta);
    const double depth = std::min(std::max((point(c.position) - a).norm(), 1.5 * inside),
                                  0.5 * depthAlong(*body, a, b, diag));
    const Eigen::Vector3d edge = a - depth * b;
    const double halfWidth = insideHalfWidth(*body, edge, b.cross(n), diag, inside);
    if (!(halfWidth > 0)) continue;  // a body too thin to hold the edge: reported by the check
    const auto w = blockingWalls3d(o.name, o.line, edge, b, n, h, length, halfWidth, thickness);
    for (int q = 0; q < 2; ++q) f.walls[static_cast<std::size_t>(q)].push_back(w[q]);
  }
  for (int q = 0; q < 2; ++q) {
    std::vector<SolidSpec> complement = env.solids;
    for (const SolidSpec& w : f.walls[static_cast<std::size_t>(q)]) complement.push_back(w);
    f.regionComplement[static_cast<std::size_t>(q)] =
        makeField(std::move(complement), env.vehicleRadius);
  }
  return f;
}

std::vector<CriticalPointNd> criticalPoints3d(const EnvironmentSpec& env, const MapFields& fields,
                                              int mode) {
  const auto field =
      mode < 0 ? fields.obstacles : fields.regionComplement[static_cast<std::size_t>(mode)];
  const BarrierLyapunov v(env.target, field, fields.barrier);
  CriticalPointOptionsNd o;
  o.lo = vec3(env.boundsLo);
  o.hi = vec3(env.boundsHi);
  // The fuzz harnesses' coarse search (construction/map_fields.hpp, setCriticalSearchSeeds): the
  // same code in milliseconds; results then differ from the real search's.
  if (const auto coarse = criticalSearchSeeds()) {
    o.gridPerAxis = std::max(2, coarse->first / 2);
    o.randomSeeds = coarse->second;
  }
  if (mode >= 0 && !criticalSearchSeeds()) {
    const double w = fields.barrier.width();
    constexpr int kLocal = 8;
    for (const CriticalPointNd& c : fields.singleBarrierCriticalNd) {
      if (c.kind != CriticalKind::kSaddle) continue;
      for (int i = 0; i < kLocal * kLocal * kLocal; ++i) {
        Vec x = c.position;
        const int idx[3] = {i % kLocal, (i / kLocal) % kLocal, i / (kLocal * kLocal)};
        for (int j = 0; j < 3; ++j) x[j] += w * (2.0 * (idx[j] + 0.5) / kLocal - 1.0);
        o.extraSeeds.push_back(x);
      }
    }
  }
  auto free = [&](const Vec& x) { return field->clearance(point(x)).distance > 0; };
  return findCriticalPointsNd(v, free, o);
}

HybridValidity3d checkHybridConstruction3d(const EnvironmentSpec& env, const MapFields& fields) {
  HybridValidity3d r;
  const Vec target = vec3(env.target);
  for (int q = 0; q < 2; ++q) {
    r.critical[static_cast<std::size_t>(q)] = criticalPoints3d(env, fields, q);
    for (const CriticalPointNd& c : r.critical[static_cast<std::size_t>(q)]) {
      if (c.kind == CriticalKind::kMinimum && (c.position - target).norm() <= 1e-6) continue;
      r.valid = false;
      r.reasons.push_back(std::string("V_") + std::to_string(q + 1) + " has a " + toString(c.kind) +
                          " at " + formatPoint(c.position) + " in O_" + std::to_string(q + 1));
    }
  }
  constexpr int kCells = 24;
  const Eigen::Vector3d cell = (env.boundsHi - env.boundsLo) / kCells;
  for (int i = 0; i < kCells * kCells * kCells; ++i) {
    const Eigen::Vector3d x =
        env.boundsLo + Eigen::Vector3d((i % kCells + 0.5) * cell.x(),
                                       ((i / kCells) % kCells + 0.5) * cell.y(),
                                       (i / (kCells * kCells) + 0.5) * cell.z());
    if (fields.obstacles->clearance(x).distance <= 0) continue;
    if (fields.regionComplement[0]->clearance(x).distance <= 0 &&
        fields.regionComplement[1]->clearance(x).distance <= 0)
      ++r.uncovered;
  }
  if (r.uncovered > 0) {
    r.valid = false;
    r.reasons.push_back(std::to_string(r.uncovered) +
                        " free sample points lie in neither O_1 nor O_2");
  }
  for (const CriticalPointNd& c : fields.singleBarrierCriticalNd)
    if (c.kind == CriticalKind::kSaddle && fields.walls[0].size() < 1) {
      r.valid = false;
      r.reasons.push_back("no blocking walls could be anchored at the saddle " +
                          formatPoint(c.position));
      break;
    }
  return r;
}

std::shared_ptr<const Controller> makeHybrid3d(const EnvironmentSpec& env, const MapFields& fields,
                                               const HysteresisParameters& hysteresis) {
  validate(hysteresis);
  std::vector<std::shared_ptr<const LyapunovFunction>> v;
  for (int q = 0; q < 2; ++q)
    v.push_back(std::make_shared<BarrierLyapunov>(
        env.target, fields.regionComplement[static_cast<std::size_t>(q)], fields.barrier));
  return std::make_shared<HybridLyapunovController>(v, hysteresis);
}

}  // namespace hb
