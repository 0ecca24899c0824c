#include "controllers/wedge_hybrid_controller.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct ModeFilter {
  int obstacles;
  int mode;
};

// Obstacles always count; wedge (k, side) counts when bit k of the mode selects that side.
bool includeInMode(int index, const void* context) {
  const auto& f = *static_cast<const ModeFilter*>(context);
  if (index < f.obstacles) return true;
  const int k = (index - f.obstacles) / 2, side = (index - f.obstacles) % 2;
  return ((f.mode >> k) & 1) == side;
}

std::vector<ObstacleSpec> allParts(const std::vector<ObstacleSpec>& obstacles,
                                   const std::vector<std::array<ObstacleSpec, 2>>& pairs) {
  std::vector<ObstacleSpec> all = obstacles;
  for (const auto& p : pairs) all.insert(all.end(), p.begin(), p.end());
  return all;
}

Point2 point(const Vec& y) { return Point2(y[0], y[1]); }

}  // namespace

WedgeHybridController::WedgeHybridController(
    const std::vector<ObstacleSpec>& obstacles,
    const std::vector<std::array<ObstacleSpec, 2>>& wedgePairs, double vehicleRadius,
    const Point2& target, Barrier barrier, HysteresisParameters parameters)
    : field_(allParts(obstacles, wedgePairs), vehicleRadius),
      obstacles_(static_cast<int>(obstacles.size())),
      pairs_(static_cast<int>(wedgePairs.size())),
      target_(target),
      barrier_(barrier),
      p_(parameters) {
  validate(p_);
  if (pairs_ > 30) throw std::invalid_argument("hybrid: more than 30 wedge pairs (saddles)");
}

Clearance WedgeHybridController::regionClearance(const Point2& y, int q) const {
  const ModeFilter f{obstacles_, q};
  const ClearanceQuery c = field_.query(y, ObstacleFilter{includeInMode, &f});
  return Clearance{c.distance, c.nearest, c.gradient, c.obstacle};
}

double WedgeHybridController::valueFrom(const Point2& y, double clearance) const {
  return 0.5 * (y - target_).squaredNorm() + barrier_.value(clearance);
}

double WedgeHybridController::lyapunov(const Vec& y, int q) const {
  const Point2 p = point(y);
  return valueFrom(p, regionClearance(p, q).distance);
}

WedgeHybridController::Evaluation WedgeHybridController::evaluate(const Vec& y, int q) const {
  const Point2 p = point(y);
  Evaluation e{0.0, kInf, -1, regionClearance(p, q)};
  e.v = valueFrom(p, e.c.distance);
  if (e.c.obstacle >= obstacles_ && e.c.distance < barrier_.width()) {
    e.kStar = (e.c.obstacle - obstacles_) / 2;
    e.vFlip = valueFrom(p, regionClearance(p, q ^ (1 << e.kStar)).distance);
  }
  return e;
}

void WedgeHybridController::control(const Vec& y, int q, Vec& u) const {
  const Point2 p = point(y);
  const Clearance c = regionClearance(p, q);
  u.resize(2);
  if (!(c.distance > 0)) {  // outside O_q: only reachable through noise; leave along the gradient
    u << c.gradient.x(), c.gradient.y();
    return;
  }
  const Point2 g = (p - target_) + barrier_.derivative(c.distance) * c.gradient;
  u << -g.x(), -g.y();
}

double WedgeHybridController::flowSetValue(const Vec& y, int q) const {
  const Evaluation e = evaluate(y, q);
  if (e.v == kInf) return kInf;
  return std::min(e.v - p_.mu * std::min(e.v, e.vFlip), e.v - p_.gamma);
}

double WedgeHybridController::jumpSetValue(const Vec& y, int q) const {
  const Evaluation e = evaluate(y, q);
  if (e.kStar < 0) {
    if (e.v == kInf) return pairs_ > 0 ? -kInf : kInf;  // inside a wedge: leave the mode
    return std::max((p_.mu - p_.lambda - 1.0) * e.v, std::numeric_limits<double>::min());
  }
  if (e.v == kInf) return e.vFlip < kInf ? -kInf : kInf;
  return (p_.mu - p_.lambda) * e.vFlip - e.v;
}

void WedgeHybridController::jumpModes(const Vec& y, int q, ModeCandidates& out) const {
  out.clear();
  const Evaluation e = evaluate(y, q);
  if (e.kStar >= 0 && e.vFlip < kInf && e.v >= (p_.mu - p_.lambda) * e.vFlip)
    out.add(Vec::Zero(2), q ^ (1 << e.kStar), e.vFlip);
}

int WedgeHybridController::initialMode(const Vec& y0) const {
  const Point2 p = point(y0);
  int q = 0;
  for (int k = 0; k < pairs_; ++k) {
    // Distance to each wedge of pair k alone: a filter that admits just that wedge.
    double d[2];
    for (int side = 0; side < 2; ++side) {
      struct Only {
        int index;
      } only{obstacles_ + 2 * k + side};
      auto include = [](int index, const void* ctx) {
        return index == static_cast<const Only*>(ctx)->index;
      };
      d[side] = field_.query(p, ObstacleFilter{include, &only}).distance;
    }
    if (d[1] > d[0]) q |= 1 << k;  // exclude the farther wedge, W_k2, keeping the nearer open
  }
  return q;
}

}  // namespace hb
