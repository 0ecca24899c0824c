#include "controllers/cbf_qp_controller3d.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace hb {
namespace {

constexpr int kRows = SmallQp<3>::kMaxConstraints;

[[noreturn]] void bad(const std::string& field, const std::string& reason, double got,
                      const std::string& range) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", got);
  throw std::invalid_argument(field + ": " + reason + " (got " + buf + "; allowed range " + range +
                              ")");
}

void checkRate(const char* field, double v) {
  if (!std::isfinite(v) || !(v > 0) || v > 1e3)
    bad(field, "must be a finite number in (0, 1000]", v, "(0, 1000] 1/s");
}

}  // namespace

void validate(const CbfQp3dParameters& p) {
  checkRate("alpha", p.alpha);
  checkRate("k", p.k);
  if (!std::isfinite(p.escapeSpeed) || p.escapeSpeed < 0 || p.escapeSpeed > 1e3)
    bad("escape_speed", "must be a finite number in [0, 1000]", p.escapeSpeed,
        "[0, 1000] m/s, 0 = 1 m/s");
}

CbfQpController3d::CbfQpController3d(const Eigen::Vector3d& goal,
                                     std::vector<ObstaclePiece3d> pieces,
                                     const CbfQp3dParameters& p)
    : goal_(goal), pieces_(std::move(pieces)) {
  validate(p);
  alpha_ = p.alpha;
  k_ = p.k;
  escapeSpeed_ = p.escapeSpeed > 0 ? p.escapeSpeed : 1.0;
  for (const ObstaclePiece3d& piece : pieces_)
    if (!piece.field) throw std::invalid_argument("CbfQpController3d: an obstacle has no field");
}

CbfQp3dStep CbfQpController3d::finish(CbfQp3dStep s, const Eigen::Vector3d& y) const {
  if (s.outcome != CbfQpOutcome::kFiltered) {
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    if (s.leastObstacle >= 0)
      dir = pieces_[static_cast<std::size_t>(s.leastObstacle)].field->clearance(y).gradient;
    if (!(dir.norm() > 0)) dir = Eigen::Vector3d::UnitX();
    s.u = escapeSpeed_ * dir.normalized();
    s.activeCount = 0;
  }
  counts_[static_cast<std::size_t>(s.outcome)].fetch_add(1, std::memory_order_relaxed);
  return s;
}

namespace {

// Solves qp into s (u, active set); false when not optimal (s.outcome names why; a NaN u with
// outcome kFiltered for non-finite data).
bool solveInto(const SmallQp<3>& qp, const std::array<int, kRows>& rowObstacle, CbfQp3dStep& s) {
  const SmallQpResult<3> r = qp.solve(s.nominal);
  if (r.status == QpStatus::kInvalid) {
    s.u.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  if (r.status != QpStatus::kOptimal) {
    s.outcome =
        r.status == QpStatus::kInfeasible ? CbfQpOutcome::kInfeasible : CbfQpOutcome::kSolverLimit;
    return false;
  }
  s.u = r.u;
  s.activeCount = r.activeCount;
  for (int j = 0; j < r.activeCount; ++j)
    s.active[static_cast<std::size_t>(j)] = rowObstacle[static_cast<std::size_t>(r.active[j])];
  return true;
}

}  // namespace

CbfQp3dStep CbfQpController3d::step(const Eigen::Vector3d& y) const {
  CbfQp3dStep s;
  s.nominal = -k_ * (y - goal_);
  s.u = s.nominal;
  SmallQp<3> qp;
  std::array<int, kRows> rowObstacle{};
  const int n = obstacleCount();
  for (;;) {
    const double un = s.u.norm();
    int next = -1;
    double least = INFINITY;
    for (int i = 0; i < n; ++i) {
      bool included = false;
      for (int j = 0; j < qp.size() && !included; ++j)
        included = rowObstacle[static_cast<std::size_t>(j)] == i;
      if (included) continue;
      const ObstaclePiece3d& p = pieces_[static_cast<std::size_t>(i)];
      const double lower = (y - p.centre).norm() - p.radius;  // <= h_i(y)
      const double margin = alpha_ * lower - un * (1.0 + 1e-12) - 1e-12;
      if (margin < 0 && margin < least) {
        least = margin;
        next = i;
      }
    }
    if (next < 0) break;
    if (qp.size() == kRows) {
      s.outcome = CbfQpOutcome::kOverCapacity;
      return finish(s, y);
    }
    const Clearance c = pieces_[static_cast<std::size_t>(next)].field->clearance(y);
    ++s.queried;
    if (c.distance < s.leastClearance) {
      s.leastClearance = c.distance;
      s.leastObstacle = next;
    }
    rowObstacle[static_cast<std::size_t>(qp.addConstraint(c.gradient, -alpha_ * c.distance))] =
        next;
    if (c.gradient.dot(s.u) >= -alpha_ * c.distance) continue;  // still satisfied
    if (!solveInto(qp, rowObstacle, s))
      return s.outcome == CbfQpOutcome::kFiltered ? s : finish(s, y);
  }
  return finish(s, y);
}

CbfQp3dStep CbfQpController3d::stepUnpruned(const Eigen::Vector3d& y) const {
  CbfQp3dStep s;
  s.nominal = -k_ * (y - goal_);
  s.u = s.nominal;
  SmallQp<3> qp;
  std::array<int, kRows> rowObstacle{};
  for (int i = 0; i < obstacleCount(); ++i) {
    const Clearance c = pieces_[static_cast<std::size_t>(i)].field->clearance(y);
    ++s.queried;
    if (c.distance < s.leastClearance) {
      s.leastClearance = c.distance;
      s.leastObstacle = i;
    }
    rowObstacle[static_cast<std::size_t>(qp.addConstraint(c.gradient, -alpha_ * c.distance))] = i;
  }
  if (qp.size() > 0 && !solveInto(qp, rowObstacle, s))
    return s.outcome == CbfQpOutcome::kFiltered ? s : finish(s, y);
  return finish(s, y);
}

void CbfQpController3d::control(const Vec& y, int, Vec& u) const {
  u.resize(3);
  if (y.size() != 3 || !y.allFinite()) {
    u.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const CbfQp3dStep s = step(Eigen::Vector3d(y[0], y[1], y[2]));
  u << s.u.x(), s.u.y(), s.u.z();
}

std::array<long, kCbfQpOutcomes> CbfQpController3d::outcomeCounts() const {
  std::array<long, kCbfQpOutcomes> out{};
  for (int i = 0; i < kCbfQpOutcomes; ++i)
    out[static_cast<std::size_t>(i)] =
        counts_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
  return out;
}

}  // namespace hb
