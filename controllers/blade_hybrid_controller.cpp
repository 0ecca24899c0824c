#include "controllers/blade_hybrid_controller.hpp"

#include "environments/barrier_clearance_field.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct ModeFilter {
  const std::vector<int>* group;  // per part: -1 (obstacle) or 2 k + side
  int mode;
};

// Obstacles always count; a part of blade (k, side) counts when bit k of the mode selects side.
bool includeInMode(int index, const void* context) {
  const auto& f = *static_cast<const ModeFilter*>(context);
  const int g = (*f.group)[static_cast<std::size_t>(index)];
  return g < 0 || ((f.mode >> (g / 2)) & 1) == g % 2;
}

// A long box cut along its length into pieces no longer than `piece`: the union is the same
// set, but each piece has a small bounding box, so the broadphase can prune far pieces.
std::vector<ObstacleSpec> cutAlongLength(const ObstacleSpec& box, double piece) {
  const Eigen::Rotation2Dd r(box.angle);
  const Point2 axis = r * Point2(1, 0);
  const double length = 2 * box.halfExtents.x();
  const int n = std::max(1, static_cast<int>(std::ceil(length / piece)));
  std::vector<ObstacleSpec> parts;
  for (int i = 0; i < n; ++i) {
    ObstacleSpec s = box;
    s.name = box.name + "#" + std::to_string(i);
    s.halfExtents.x() = 0.5 * length / n;
    s.center = box.center + axis * (-0.5 * length + (i + 0.5) * length / n);
    parts.push_back(s);
  }
  return parts;
}

// The mode is a bit per pair in an int. Checked before the blades are cut into pieces, since a
// map with many saddles would otherwise build millions of pieces before being refused.
// Serial numbers for the evaluation cache's key: an address could be reused by a later
// controller on another map.
std::uint64_t nextSerial() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

const std::vector<std::array<ObstacleSpec, 2>>& checkedPairs(
    const std::vector<std::array<ObstacleSpec, 2>>& pairs) {
  if (pairs.size() > 30) throw std::invalid_argument("hybrid: more than 30 wedge pairs (saddles)");
  return pairs;
}

}  // namespace

BladeHybridController::Parts BladeHybridController::layout(
    const std::vector<ObstacleSpec>& obstacles,
    const std::vector<std::array<ObstacleSpec, 2>>& pairs, double piece) {
  Parts p{obstacles, std::vector<int>(obstacles.size(), -1)};
  for (std::size_t k = 0; k < pairs.size(); ++k)
    for (int side = 0; side < 2; ++side) {
      const ObstacleSpec& blade = pairs[k][static_cast<std::size_t>(side)];
      for (ObstacleSpec& s : blade.kind == ObstacleKind::kBox ? cutAlongLength(blade, piece)
                                                              : std::vector<ObstacleSpec>{blade}) {
        p.specs.push_back(std::move(s));
        p.group.push_back(2 * static_cast<int>(k) + side);
      }
    }
  return p;
}

std::vector<double> BladeHybridController::partWidths(const Parts& parts,
                                                      const BarrierWidths& widths,
                                                      std::size_t obstacles, std::size_t pairs) {
  if (widths.uniform()) return {};
  if (widths.obstacles.size() != obstacles || widths.pairs.size() != pairs)
    throw std::invalid_argument("hybrid: one barrier width per obstacle and per blade pair needed");
  std::vector<double> w;
  for (const int g : parts.group)
    w.push_back(g < 0 ? widths.obstacles[w.size()] : widths.pairs[static_cast<std::size_t>(g / 2)]);
  return w;
}

namespace {

Point2 point(const Vec& y) {
  return Point2(y[0], y[1]);
}

}  // namespace

BladeHybridController::BladeHybridController(
    const std::vector<ObstacleSpec>& obstacles,
    const std::vector<std::array<ObstacleSpec, 2>>& wedgePairs, double vehicleRadius,
    const Point2& target, Barrier barrier, HysteresisParameters parameters,
    const BarrierWidths& widths)
    : serial_(nextSerial()),
      parts_(layout(obstacles, checkedPairs(wedgePairs), barrier.width())),
      field_(parts_.specs, vehicleRadius),
      obstacles_(static_cast<int>(obstacles.size())),
      pairs_(static_cast<int>(wedgePairs.size())),
      target_(target),
      barrier_(barrier),
      p_(parameters) {
  validate(p_);
  if (std::vector<double> w = partWidths(parts_, widths, obstacles.size(), wedgePairs.size());
      !w.empty())
    widths_.emplace(std::move(w));
}

namespace {

Clearance toClearance(const ClearanceQuery& c) {
  return Clearance{c.distance, c.nearest, c.gradient, c.obstacle};
}

}  // namespace

ClearanceQuery BladeHybridController::planarRegion(const Point2& y, int q) const {
  const ModeFilter f{&parts_.group, q};
  const ObstacleFilter filter{includeInMode, &f};
  if (widths_)  // d̄_q scaled to the barrier's width: B(d̄_q) = B_{w_k}(d_k) for the part k
    return toReferenceWidth(field_.planarQueryNormalised(y, *widths_, filter), *widths_,
                            barrier_.width());
  return field_.planarQuery(y, filter);
}

Clearance BladeHybridController::regionClearance(const Point2& y, int q) const {
  return toClearance(planarRegion(y, q));
}

ClearanceQuery BladeHybridController::nearClearance(const Point2& y, int q) const {
  if (widths_) return planarRegion(y, q);  // normalised queries take no cutoff
  const ModeFilter f{&parts_.group, q};
  return field_.planarQuery(y, ObstacleFilter{includeInMode, &f}, barrier_.width());
}

double BladeHybridController::valueFrom(const Point2& y, double clearance) const {
  return 0.5 * (y - target_).squaredNorm() + barrier_.value(clearance);
}

double BladeHybridController::lyapunov(const Vec& y, int q) const {
  const Point2 p = point(y);
  return valueFrom(p, planarRegion(p, q).distance);
}

int BladeHybridController::pairOfPart(int part) const {
  if (part < obstacles_ || part >= static_cast<int>(parts_.group.size())) return -1;
  return parts_.group[static_cast<std::size_t>(part)] / 2;
}

namespace {

// This thread's last evaluation: the key (controller serial, bits of y, q) and the value.
template <class E>
struct EvaluationSlot {
  std::uint64_t serial = 0;  // 0: empty
  std::uint64_t y0 = 0, y1 = 0;
  int q = -1;
  E e{};
};

}  // namespace

// Only the value of d̄ up to the width matters to V and u (B and B' are 0 beyond it), so both
// queries are cut off there: where d̄ < width they are exact, and beyond it valueFrom gives the
// same 0.5 |y - x_t|^2 + 0.0 whatever the distance. The flip's nearest part does not matter
// (only its distance), so its tie-breaking does not either.
const BladeHybridController::Evaluation& BladeHybridController::evaluate(const Vec& y, int q,
                                                                         bool withFlip) const {
  static thread_local EvaluationSlot<Evaluation> slot;
  const std::uint64_t y0 = std::bit_cast<std::uint64_t>(y[0]);
  const std::uint64_t y1 = std::bit_cast<std::uint64_t>(y[1]);
  const Point2 p = point(y);
  const double w = barrier_.width();
  if (slot.serial != serial_ || slot.y0 != y0 || slot.y1 != y1 || slot.q != q) {
    slot.serial = 0;  // a throwing query leaves the slot empty, not half-written
    Evaluation& e = slot.e;
    e.c = nearClearance(p, q);
    const ClearanceQuery& c = e.c;
    e.near = c.distance < w;
    e.v = valueFrom(p, c.distance);
    e.kStar = e.near && c.obstacle >= obstacles_ ? pairOfPart(c.obstacle) : -1;
    e.flipDone = e.kStar < 0;
    e.vFlip = kInf;
    slot.y0 = y0;
    slot.y1 = y1;
    slot.q = q;
    slot.serial = serial_;
  }
  Evaluation& e = slot.e;
  if (withFlip && !e.flipDone) {
    e.vFlip = valueFrom(p, nearClearance(p, q ^ (1 << e.kStar)).distance);
    e.flipDone = true;
  }
  return e;
}

void BladeHybridController::control(const Vec& y, int q, Vec& u) const {
  const Point2 p = point(y);
  const Evaluation& e = evaluate(y, q, false);
  // Beyond the width B' = 0 and the formula below adds 0 * gradient: +-0, which changes nothing
  // unless a coordinate of y - x_t is itself zero, where the zero's sign comes from the
  // gradient; only there is the exact clearance needed.
  ClearanceQuery exact;
  const bool needExact = !e.near && ((p - target_).array() == 0.0).any();
  if (needExact) exact = planarRegion(p, q);
  const ClearanceQuery& c = needExact ? exact : e.c;
  u.resize(2);
  if (!(c.distance > 0)) {  // outside O_q: only reachable through noise; leave along the gradient
    const ClearanceQuery o = planarObstacles(p);  // in an obstacle: straight out of it
    const Point2 out = (o.distance <= 0 ? o.gradient : c.gradient).normalized();
    u << out.x(), out.y();
    return;
  }
  const Point2 g = (p - target_) + barrier_.derivative(c.distance) * c.gradient;
  u << -g.x(), -g.y();
}

double BladeHybridController::domainClearance(const Vec& y, int q) const {
  // The cached, cut-off d̄_q: exact below the width, and the width is a lower bound beyond it.
  return std::min(evaluate(y, q, false).c.distance, barrier_.width());
}

namespace {

bool includeObstacles(int index, const void* context) {
  return (*static_cast<const std::vector<int>*>(context))[static_cast<std::size_t>(index)] < 0;
}

}  // namespace

ClearanceQuery BladeHybridController::planarObstacles(const Point2& y) const {
  return field_.planarQuery(y, ObstacleFilter{includeObstacles, &parts_.group});
}

Clearance BladeHybridController::obstacleClearance(const Point2& y) const {
  return toClearance(planarObstacles(y));
}

double BladeHybridController::flowSetValue(const Vec& y, int q) const {
  const Evaluation& e = evaluate(y, q, true);
  // A measurement inside an obstacle (noise larger than the clearance) lies in no region O_q:
  // C_c holds it, and u drives straight out (control()), as the single barrier does.
  if (e.v == kInf) return planarObstacles(point(y)).distance <= 0 ? -1.0 : kInf;
  return std::min(e.v - p_.mu * std::min(e.v, e.vFlip), e.v - p_.gamma);
}

double BladeHybridController::jumpSetValue(const Vec& y, int q) const {
  const Evaluation& e = evaluate(y, q, true);
  if (e.v == kInf && planarObstacles(point(y)).distance <= 0) return kInf;  // flow out
  if (e.kStar < 0) {
    if (e.v == kInf) return pairs_ > 0 ? -kInf : kInf;  // inside a wedge: leave the mode
    return std::max((p_.mu - p_.lambda - 1.0) * e.v, std::numeric_limits<double>::min());
  }
  if (e.v == kInf) return e.vFlip < kInf ? -kInf : kInf;
  return (p_.mu - p_.lambda) * e.vFlip - e.v;
}

void BladeHybridController::jumpModes(const Vec& y, int q, ModeCandidates& out) const {
  out.clear();
  const Evaluation& e = evaluate(y, q, true);
  if (e.kStar >= 0 && e.vFlip < kInf && e.v >= (p_.mu - p_.lambda) * e.vFlip)
    out.add(Vec::Zero(2), q ^ (1 << e.kStar), e.vFlip);
}

int BladeHybridController::initialMode(const Vec& y0) const {
  const Point2 p = point(y0);
  int q = 0;
  for (int k = 0; k < pairs_; ++k) {
    // Distance to each wedge of pair k alone: a filter that admits just that wedge.
    double d[2];
    for (int side = 0; side < 2; ++side) {
      struct Only {
        const std::vector<int>* group;
        int id;
      } only{&parts_.group, 2 * k + side};
      auto include = [](int index, const void* ctx) {
        const auto& o = *static_cast<const Only*>(ctx);
        return (*o.group)[static_cast<std::size_t>(index)] == o.id;
      };
      d[side] = field_.query(p, ObstacleFilter{include, &only}).distance;
    }
    if (d[1] > d[0]) q |= 1 << k;  // exclude the farther wedge, W_k2, keeping the nearer open
  }
  return q;
}

}  // namespace hb
