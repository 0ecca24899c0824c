// Meeting barrier supports (see support_pairs.hpp): bounding-box pre-selection of pairs, then
// the sampled gap of each remaining pair from one single-obstacle ObstacleField per obstacle.
#include "environments/support_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "environments/obstacle_field.hpp"
#include "environments/obstacle_outline.hpp"

namespace hb {
namespace {

struct Box2 {
  Point2 lo, hi;
};

Box2 boundsOf(const ObstacleSpec& o) {
  if (o.kind == ObstacleKind::kCircle) {
    const Point2 r(o.radius, o.radius);
    return {o.center - r, o.center + r};
  }
  const std::vector<Point2> c = obstacleOutline(o);
  Box2 b{c.front(), c.front()};
  for (const Point2& p : c) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// Sample counts are computed in double and capped before any conversion to an integer.
int capped(double n) {
  return static_cast<int>(std::min(n, static_cast<double>(kMaxBoundarySamples)));
}

// Points on the boundary of an obstacle, about `step` apart (at most kMaxBoundarySamples; a
// longer boundary is sampled more coarsely).
std::vector<Point2> boundarySamples(const ObstacleSpec& o, double step) {
  std::vector<Point2> ring;
  if (o.kind == ObstacleKind::kCircle) {
    const int n = std::max(64, capped(2 * std::numbers::pi * o.radius / step));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      ring.push_back(o.center + o.radius * Point2(std::cos(a), std::sin(a)));
    }
    return ring;
  }
  const std::vector<Point2> c = obstacleOutline(o);
  double perimeter = 0;
  for (std::size_t i = 0; i < c.size(); ++i) perimeter += (c[(i + 1) % c.size()] - c[i]).norm();
  if (perimeter / step > static_cast<double>(kMaxBoundarySamples) - static_cast<double>(c.size()))
    step = perimeter / (static_cast<double>(kMaxBoundarySamples) - static_cast<double>(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point2 a = c[i], b = c[(i + 1) % c.size()];
    const int n = std::max(1, capped((b - a).norm() / step));
    for (int k = 0; k < n; ++k) ring.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return ring;
}

// The least of f over [lo, hi] for f unimodal there (golden-section search, to rounding).
template <class F>
double goldenMinimum(F f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 80 && c < d; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = f(d);
    }
  }
  return std::min({fc, fd, f(lo), f(hi)});
}

// The gap of i to j refined around ring sample k (the best one): between the neighbouring
// samples the boundary of i is a circular arc (circles) or at most two straight pieces (boxes and
// polygons: consecutive samples lie on one edge or meet at a corner), along which the clearance
// from a convex j is unimodal; so the search finds the boundary's least clearance where sampling
// only bounds it from above. Not above the sampled value.
double refinedClearance(const ObstacleSpec& o, const std::vector<Point2>& ring, std::size_t k,
                        const ObstacleField& other, double sampled) {
  const auto at = [&](const Point2& p) { return other.planarQuery(p).distance; };
  const std::size_t n = ring.size();
  double best = sampled;
  if (o.kind == ObstacleKind::kCircle) {
    const double step = 2 * std::numbers::pi / static_cast<double>(n);
    const double a0 = step * static_cast<double>(k);
    const auto arc = [&](double a) {
      return at(o.center + o.radius * Point2(std::cos(a), std::sin(a)));
    };
    return std::min(best, goldenMinimum(arc, a0 - step, a0 + step));
  }
  for (const std::size_t m : {(k + n - 1) % n, (k + 1) % n}) {
    const Point2 a = ring[k], b = ring[m];
    best = std::min(best, goldenMinimum([&](double t) { return at(a + t * (b - a)); }, 0.0, 1.0));
  }
  return best;
}

bool near(const Point2& p, const Box2& b, double margin) {
  return (p.array() >= b.lo.array() - margin).all() && (p.array() <= b.hi.array() + margin).all();
}

// Whether the boxes are closer than `margin` on both axes.
bool boxesNear(const Box2& a, const Box2& b, double margin) {
  return (a.lo.array() - margin < b.hi.array()).all() &&
         (b.lo.array() - margin < a.hi.array()).all();
}

}  // namespace

std::vector<SupportMeeting> meetingSupportPairs(const EnvironmentSpec& env, double width,
                                                std::size_t maxPairs, bool* truncated) {
  if (truncated) *truncated = false;
  const std::vector<ObstacleSpec>& obs = env.obstacles;
  const int n = static_cast<int>(obs.size());
  const double r = env.vehicleRadius;
  std::vector<Box2> boxes;
  double scale = 1, widest = 0;
  for (const ObstacleSpec& o : obs) {
    boxes.push_back(boundsOf(o));
    scale = std::max(
        {scale, boxes.back().lo.cwiseAbs().maxCoeff(), boxes.back().hi.cwiseAbs().maxCoeff()});
    widest = std::max(widest, boxes.back().hi.x() - boxes.back().lo.x());
  }
  // A pair meets when some sample p of i has clearance sd_j(p) - r - r < 2 width; sd_j(p) is at
  // least p's distance from j's box, so samples (and pairs) farther than this cannot. The slack
  // covers rounding in the samples, the boxes and FCL's distances.
  const double margin = (2 * width + 2 * r) * (1 + 1e-9) + 1e-9 * scale;
  // Obstacles by the lower x of their boxes: j can be near i only if lo_j.x lies in
  // [lo_i.x - margin - widest, hi_i.x + margin].
  std::vector<int> byX(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) byX[static_cast<std::size_t>(i)] = i;
  std::sort(byX.begin(), byX.end(), [&](int a, int b) {
    return boxes[static_cast<std::size_t>(a)].lo.x() < boxes[static_cast<std::size_t>(b)].lo.x();
  });
  const auto loX = [&](int k) { return boxes[static_cast<std::size_t>(k)].lo.x(); };
  std::vector<std::unique_ptr<ObstacleField>> alone(static_cast<std::size_t>(n));
  std::vector<SupportMeeting> out;
  for (int i = 0; i < n; ++i) {
    const Box2& bi = boxes[static_cast<std::size_t>(i)];
    auto first = std::lower_bound(byX.begin(), byX.end(), bi.lo.x() - margin - widest,
                                  [&](int k, double x) { return loX(k) < x; });
    std::vector<int> candidates;
    for (auto it = first; it != byX.end() && loX(*it) <= bi.hi.x() + margin; ++it)
      if (*it > i && boxesNear(bi, boxes[static_cast<std::size_t>(*it)], margin))
        candidates.push_back(*it);
    if (candidates.empty()) continue;
    std::sort(candidates.begin(), candidates.end());
    const std::vector<Point2> ring = boundarySamples(obs[static_cast<std::size_t>(i)], width / 50);
    for (const int j : candidates) {
      auto& field = alone[static_cast<std::size_t>(j)];
      if (!field)
        field = std::make_unique<ObstacleField>(std::vector{obs[static_cast<std::size_t>(j)]}, r);
      double gap = std::numeric_limits<double>::infinity();
      std::size_t best = 0;
      for (std::size_t k = 0; k < ring.size(); ++k)
        if (near(ring[k], boxes[static_cast<std::size_t>(j)], margin))
          if (const double d = field->query(ring[k]).distance; d < gap) gap = d, best = k;
      if (!(gap - r < 2 * width)) continue;
      if (out.size() == maxPairs) {
        if (truncated) *truncated = true;
        return out;
      }
      const double refined =
          refinedClearance(obs[static_cast<std::size_t>(i)], ring, best, *field, gap);
      out.push_back({i, j, gap - r, refined - r});  // the vehicle must fit: both are inflated
    }
  }
  return out;
}

}  // namespace hb
