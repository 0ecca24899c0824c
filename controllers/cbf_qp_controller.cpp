#include "controllers/cbf_qp_controller.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace hb {
namespace {

constexpr double kMaxRate = 1e3;  // 1/s: alpha, k and |K_ij|; m/s: the escape speed

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

[[noreturn]] void bad(const std::string& field, const std::string& reason, double got,
                      const std::string& range) {
  throw std::invalid_argument(field + ": " + reason + " (got " + num(got) + "; allowed range " +
                              range + ")");
}

void checkRate(const char* field, double v, const char* range) {
  if (!std::isfinite(v)) bad(field, "must be finite", v, range);
  if (!(v > 0)) bad(field, "must be > 0", v, range);
  if (v > kMaxRate) bad(field, "must be <= 1000", v, range);
}

// The names of the full K's entries in R^n, and how the error messages write K.
struct GainShape {
  std::vector<const char*> names;
  const char* list;       // "kxx, kxy and kyy"
  const char* commaList;  // "kxx, kxy, kyy"
  const char* matrix;     // "K = [[kxx, kxy], [kxy, kyy]]"
  const char* minors;     // the positive-definiteness condition
};

const GainShape& gainShape(int n) {
  static const GainShape plane{{"kxx", "kxy", "kyy"},
                               "kxx, kxy and kyy",
                               "kxx, kxy, kyy",
                               "K = [[kxx, kxy], [kxy, kyy]]",
                               "kxx > 0 and kxx kyy - kxy^2 > 0"};
  static const GainShape space{{"kxx", "kxy", "kxz", "kyy", "kyz", "kzz"},
                               "kxx, kxy, kxz, kyy, kyz and kzz",
                               "kxx, kxy, kxz, kyy, kyz, kzz",
                               "K = [[kxx, kxy, kxz], [kxy, kyy, kyz], [kxz, kyz, kzz]]",
                               "kxx > 0, kxx kyy - kxy^2 > 0 and det K > 0"};
  return n == 3 ? space : plane;
}

const std::optional<double>& entry(const CbfQpParameters& p, const std::string& name) {
  if (name == "kxx") return p.kxx;
  if (name == "kxy") return p.kxy;
  if (name == "kyy") return p.kyy;
  if (name == "kxz") return p.kxz;
  if (name == "kyz") return p.kyz;
  return p.kzz;
}

// K = [[kxx, kxy], [kxy, kyy]] (or its 3 x 3 form) positive definite: Sylvester's criterion,
// each leading minor above a relative tolerance.
void checkPositiveDefinite(const CbfQpParameters& p, const GainShape& g, int n) {
  const std::string pd = std::string(g.matrix) + " must be positive definite";
  if (!(*p.kxx > 0)) bad("kxx", pd + ", so kxx > 0", *p.kxx, g.minors);
  const double det = *p.kxx * *p.kyy - *p.kxy * *p.kxy;
  if (!(det > 1e-12 * (*p.kxx * *p.kxx + *p.kyy * *p.kyy)))
    bad("kyy", pd + ", but kxx kyy - kxy^2 is not > 0", det, g.minors);
  if (n < 3) return;
  const double xx = *p.kxx, xy = *p.kxy, xz = *p.kxz, yy = *p.kyy, yz = *p.kyz, zz = *p.kzz;
  const double det3 =
      xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
  const double scale = xx * xx + yy * yy + zz * zz;
  if (!(det3 > 1e-12 * scale * std::sqrt(scale)))
    bad("kzz", pd + ", but det K is not > 0", det3, g.minors);
}

}  // namespace

void validate(const CbfQpParameters& p, int dimension) {
  checkRate("alpha", p.alpha, "(0, 1000] 1/s");
  const bool anySpace = p.kxz || p.kyz || p.kzz;
  const int n = dimension != 0 ? dimension : (anySpace ? 3 : 2);
  const GainShape& g = gainShape(n);
  const bool anyFull = p.kxx || p.kxy || p.kyy || anySpace;
  if (p.k && anyFull)
    throw std::invalid_argument(std::string("k: give either k or the full gain ") + g.commaList +
                                ", not both (allowed: k in (0, 1000] 1/s, or " + g.matrix +
                                " positive definite)");
  if (p.k) checkRate("k", *p.k, "(0, 1000] 1/s");
  if (n == 2 && anySpace)
    throw std::invalid_argument(std::string(p.kxz   ? "kxz"
                                            : p.kyz ? "kyz"
                                                    : "kzz") +
                                ": the full gain of a planar map is K = [[kxx, kxy], [kxy, kyy]]; "
                                "kxz, kyz and kzz are for 3-D maps");
  if (anyFull) {
    for (const char* name : g.names) {
      const std::optional<double>& v = entry(p, name);
      if (!v)
        throw std::invalid_argument(std::string(name) + ": missing (" + g.list +
                                    " come together; allowed range [-1000, 1000] 1/s, K positive "
                                    "definite)");
      if (!std::isfinite(*v) || std::abs(*v) > kMaxRate)
        bad(name, "must be finite with |value| <= 1000", *v, "[-1000, 1000] 1/s");
    }
    checkPositiveDefinite(p, g, n);
  }
  if (!std::isfinite(p.escapeSpeed) || p.escapeSpeed < 0 || p.escapeSpeed > kMaxRate)
    bad("escape_speed", "must be a finite number in [0, 1000]", p.escapeSpeed,
        "[0, 1000] m/s, 0 = the vehicle's bound");
}

GainMatrix gainMatrix(const CbfQpParameters& p, int dimension) {
  const GainShape& g = gainShape(dimension);
  bool full = true;
  for (const char* name : g.names) full = full && entry(p, name).has_value();
  if (!full) return p.k.value_or(1.0) * GainMatrix::Identity(dimension, dimension);
  GainMatrix k(dimension, dimension);
  if (dimension == 2) {
    k << *p.kxx, *p.kxy, *p.kxy, *p.kyy;
  } else {
    k << *p.kxx, *p.kxy, *p.kxz, *p.kxy, *p.kyy, *p.kyz, *p.kxz, *p.kyz, *p.kzz;
  }
  return k;
}

const char* toString(CbfQpOutcome o) {
  switch (o) {
    case CbfQpOutcome::kFiltered:
      return "filtered";
    case CbfQpOutcome::kInfeasible:
      return "infeasible";
    case CbfQpOutcome::kOverCapacity:
      return "over_capacity";
    case CbfQpOutcome::kSolverLimit:
      return "solver_limit";
  }
  return "filtered";
}

CbfQpController::CbfQpController(const Vec& goal, std::vector<ObstaclePiece> pieces,
                                 std::shared_ptr<const DistanceField> nearest,
                                 const CbfQpParameters& p)
    : goal_(goal), pieces_(std::move(pieces)), nearest_(std::move(nearest)) {
  const int n = dimension();
  if (n != 2 && n != 3) throw std::invalid_argument("CbfQpController: the goal is not 2-D or 3-D");
  validate(p, n);
  gain_ = gainMatrix(p, n);
  alpha_ = p.alpha;
  escapeSpeed_ = p.escapeSpeed > 0 ? p.escapeSpeed : 1.0;
  for (const ObstaclePiece& piece : pieces_)
    if (!piece.field || piece.dimension() != n)
      throw std::invalid_argument("CbfQpController: an obstacle has no field of the dimension");
  if (nearest_ && nearest_->dimension() != n)
    throw std::invalid_argument(
        "CbfQpController: the obstacle field's dimension is not the goal's");
}

namespace {

// |axis x u|: the part of u across the unit axis, |u| sin(angle), as each dimension writes it.
double across(const Eigen::Vector2d& axis, const Eigen::Vector2d& u) {
  return std::abs(axis.x() * u.y() - axis.y() * u.x());
}

double across(const Eigen::Vector3d& axis, const Eigen::Vector3d& u) {
  return axis.cross(u).norm();
}

template <int N>
Eigen::Matrix<double, N, 1> fixed(const Vec& v) {
  return v.head<N>();
}

}  // namespace

// How surely obstacle i's constraint holds for u at y, judged from its bounding ball alone (see
// the header comment): > 0 only when every admissible gradient direction n and every admissible
// clearance h >= l satisfy n . u >= -alpha h, by that much (m/s); -inf where the ball holds or
// nearly touches y.
template <int N>
double CbfQpController::pruneMargin(int i, const Eigen::Matrix<double, N, 1>& y,
                                    const Eigen::Matrix<double, N, 1>& u, double un) const {
  using VecN = Eigen::Matrix<double, N, 1>;
  const ObstaclePiece& b = pieces_[static_cast<std::size_t>(i)];
  const VecN v = y - fixed<N>(b.centre);
  // Quick accept without a square root: l >= |u| / alpha satisfies n . u >= -alpha h for any n.
  const double reach = b.radius + b.vehicleRadius + un / alpha_;
  if (v.squaredNorm() > reach * reach * (1.0 + 1e-12)) return INFINITY;
  const double dist = v.norm();
  const double lower = dist - b.radius - b.vehicleRadius;  // <= h_i(y)
  if (!(lower > 0) || !(dist > b.radius)) return -INFINITY;
  const VecN axis = v / dist;
  const double s = b.radius / dist, cphi = std::sqrt(std::max(0.0, 1.0 - s * s));
  const double au = axis.dot(u);
  const double cross = across(axis, u);
  // Least n . u over unit n within angle asin(s) of `axis`.
  const double worst = au <= -cphi * un ? -un : au * cphi - cross * s;
  return worst + alpha_ * lower - 1e-12 * (1.0 + un);
}

void CbfQpController::finish(CbfQpStep& s, const Vec& y) const {
  if (s.outcome != CbfQpOutcome::kFiltered) {
    // Drive straight out of the obstacle of least clearance.
    Vec dir = Vec::Zero(y.size());
    if (s.leastObstacle >= 0)
      dir = pieces_[static_cast<std::size_t>(s.leastObstacle)].field->clearance(y).gradient;
    if (!(dir.norm() > 0)) {
      dir.setZero();
      dir[0] = 1;
    }
    s.u = escapeSpeed_ * dir.normalized();
    s.activeCount = 0;
  }
  counts_[static_cast<std::size_t>(s.outcome)].fetch_add(1, std::memory_order_relaxed);
}

namespace {

constexpr int kRows = 64;
static_assert(SmallQp<2>::kMaxConstraints == kRows && SmallQp<3>::kMaxConstraints == kRows);

// Re-solves the QP into u and s's active set. False when it did not end optimal: then s.outcome
// names the fallback (or s.u is NaN, outcome kFiltered, for non-finite data).
template <int N>
bool solveInto(const SmallQp<N>& qp, const std::array<int, kRows>& rowObstacle, CbfQpStep& s,
               Eigen::Matrix<double, N, 1>& u) {
  const SmallQpResult<N> r = qp.solve(fixed<N>(s.nominal));
  if (r.status == QpStatus::kInvalid) {
    s.u = Vec::Constant(N, std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  if (r.status != QpStatus::kOptimal) {
    s.outcome =
        r.status == QpStatus::kInfeasible ? CbfQpOutcome::kInfeasible : CbfQpOutcome::kSolverLimit;
    return false;
  }
  u = r.u;
  s.activeCount = r.activeCount;
  for (int j = 0; j < r.activeCount; ++j)
    s.active[static_cast<std::size_t>(j)] = rowObstacle[static_cast<std::size_t>(r.active[j])];
  return true;
}

// u_nom = -K (y - x_goal), with the fixed-size product the plane always used.
template <int N>
Eigen::Matrix<double, N, 1> nominalInput(const GainMatrix& gain, const Vec& goal,
                                         const Eigen::Matrix<double, N, 1>& y) {
  const Eigen::Matrix<double, N, N> k = gain;
  return -k * (y - fixed<N>(goal));
}

}  // namespace

template <int N>
CbfQpStep CbfQpController::stepIn(const Vec& yv) const {
  using VecN = Eigen::Matrix<double, N, 1>;
  const VecN y = fixed<N>(yv);
  CbfQpStep s;
  const VecN nominal = nominalInput<N>(gain_, goal_, y);
  s.nominal = nominal;
  SmallQp<N> qp;
  std::array<int, kRows> rowObstacle{};
  VecN u = nominal;
  s.u = nominal;
  const int n = obstacleCount();
  if (n == 0) {
    finish(s, yv);
    return s;
  }
  // The nearest obstacle first, through the broadphase with a cutoff: if every clearance is at
  // least |u_nom| / alpha no constraint can bind (n . u_nom >= -|u_nom| >= -alpha h) and u_nom
  // is the answer; otherwise the nearest one's row is exact and starts the QP.
  if (nearest_) {
    const double cutoff = nominal.norm() / alpha_;
    const Clearance q0 = nearest_->clearanceBelow(yv, cutoff);
    ++s.queried;
    if (q0.obstacle < 0 || !(q0.distance < cutoff)) {
      finish(s, yv);
      return s;
    }
    s.leastClearance = q0.distance;
    s.leastObstacle = q0.obstacle;
    const VecN g0 = fixed<N>(q0.gradient);
    rowObstacle[static_cast<std::size_t>(qp.addConstraint(g0, -alpha_ * q0.distance))] =
        q0.obstacle;
    if (g0.dot(u) < -alpha_ * q0.distance && !solveInto<N>(qp, rowObstacle, s, u)) {
      if (s.outcome != CbfQpOutcome::kFiltered) finish(s, yv);
      return s;
    }
  }
  // Then one obstacle per round, the one the bounds leave least sure, re-solving when the
  // current minimiser violates its row: after the nearest constraint most obstacles that u_nom
  // would violate are cleared by the quick test.
  for (;;) {
    int next = -1;
    double least = 0.0;
    const double un = u.norm();
    for (int i = 0; i < n; ++i) {
      bool included = false;
      for (int j = 0; j < qp.size() && !included; ++j) included = rowObstacle[j] == i;
      if (included) continue;
      const double margin = pruneMargin<N>(i, y, u, un);
      if (margin <= least) {
        least = margin;
        next = i;
      }
    }
    if (next < 0) break;
    if (qp.size() == kRows) {
      s.outcome = CbfQpOutcome::kOverCapacity;
      {
        finish(s, yv);
        return s;
      }
    }
    const Clearance q = pieces_[static_cast<std::size_t>(next)].field->clearance(yv);
    ++s.queried;
    if (q.distance < s.leastClearance) {
      s.leastClearance = q.distance;
      s.leastObstacle = next;
    }
    const VecN g = fixed<N>(q.gradient);
    rowObstacle[static_cast<std::size_t>(qp.addConstraint(g, -alpha_ * q.distance))] = next;
    // Still satisfied by the current minimiser: nothing to re-solve.
    if (g.dot(u) >= -alpha_ * q.distance) continue;
    if (!solveInto<N>(qp, rowObstacle, s, u)) {
      if (s.outcome != CbfQpOutcome::kFiltered) finish(s, yv);
      return s;
    }
  }
  s.u = u;
  finish(s, yv);
  return s;
}

template <int N>
CbfQpStep CbfQpController::unprunedIn(const Vec& yv) const {
  using VecN = Eigen::Matrix<double, N, 1>;
  CbfQpStep s;
  const VecN nominal = nominalInput<N>(gain_, goal_, fixed<N>(yv));
  s.nominal = nominal;
  s.u = nominal;
  SmallQp<N> qp;
  for (int i = 0; i < obstacleCount(); ++i) {
    const Clearance q = pieces_[static_cast<std::size_t>(i)].field->clearance(yv);
    ++s.queried;
    if (q.distance < s.leastClearance) {
      s.leastClearance = q.distance;
      s.leastObstacle = i;
    }
    qp.addConstraint(fixed<N>(q.gradient), -alpha_ * q.distance);
  }
  const SmallQpResult<N> r = qp.solve(nominal);
  if (r.status != QpStatus::kOptimal) {
    s.outcome =
        r.status == QpStatus::kInfeasible ? CbfQpOutcome::kInfeasible : CbfQpOutcome::kSolverLimit;
    finish(s, yv);
    return s;
  }
  s.u = r.u;
  s.activeCount = r.activeCount;
  for (int j = 0; j < r.activeCount; ++j) s.active[static_cast<std::size_t>(j)] = r.active[j];
  finish(s, yv);
  return s;
}

CbfQpStep CbfQpController::step(const Vec& y) const {
  return dimension() == 2 ? stepIn<2>(y) : stepIn<3>(y);
}

CbfQpStep CbfQpController::stepUnpruned(const Vec& y) const {
  return dimension() == 2 ? unprunedIn<2>(y) : unprunedIn<3>(y);
}

void CbfQpController::control(const Vec& y, int, Vec& u) const {
  if (y.size() != dimension() || !y.allFinite()) {
    u = Vec::Constant(dimension(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  u = step(y).u;
}

std::array<long, kCbfQpOutcomes> CbfQpController::outcomeCounts() const {
  std::array<long, kCbfQpOutcomes> out{};
  for (int i = 0; i < kCbfQpOutcomes; ++i)
    out[static_cast<std::size_t>(i)] =
        counts_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
  return out;
}

void CbfQpController::resetCounts() const {
  for (auto& c : counts_) c.store(0, std::memory_order_relaxed);
}

}  // namespace hb
