#include "controllers/robustness_margins.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>

namespace hb {
namespace {

using P2 = Eigen::Vector2d;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Objective value of a parameter whose point could not be put on a zero set inside the box.
// Finite so that Brent's parabolic steps stay finite; far above any distance in the box.
constexpr double kPenalty = 1e30;
// Guards against an accidental resolution that would take hours (or overflow the indices).
constexpr double kMaxGridNodes = 1e9;
// Candidate closest pairs polished per distance (the best and its rivals elsewhere).
constexpr std::size_t kMaxPolished = 6;

// ---------------------------------------------------------------------------------------------
// Fields and options.

// Calls a ScalarField at a plane point through one reused Vec (inline storage: no heap).
class PlaneField {
 public:
  explicit PlaneField(const ScalarField& f) : f_(f), x_(2) {}
  double operator()(const P2& p) {
    x_(0) = p.x();
    x_(1) = p.y();
    return f_(x_);
  }

 private:
  const ScalarField& f_;
  Vec x_;
};

// The numeric knobs derived once from MarginOptions.
struct Setup {
  P2 lo, hi;
  double resolution;
  double pointTol;  // how close to a zero set a "point on it" must be (state units)
  double paramTol;  // absolute tolerance of the 1-D minimisations of the polish
  double fdStep;    // central-difference step of the gradients
  double inBoxSlack;
};

void validateOptions(const MarginOptions& o) {
  if (o.region.lo.size() != 2 || o.region.hi.size() != 2)
    throw std::invalid_argument("robustness margins: the region must be a 2-D box (got " +
                                std::to_string(o.region.lo.size()) + "-D)");
  if (!o.region.lo.allFinite() || !o.region.hi.allFinite() ||
      !(o.region.lo.array() < o.region.hi.array()).all())
    throw std::invalid_argument("robustness margins: the region must have finite lo < hi");
  if (!std::isfinite(o.resolution) || o.resolution <= 0)
    throw std::invalid_argument("robustness margins: resolution must be a positive number");
  if (!std::isfinite(o.tolerance) || o.tolerance <= 0)
    throw std::invalid_argument("robustness margins: tolerance must be a positive number");
  const Vec cells = ((o.region.hi - o.region.lo) / o.resolution).array().ceil() + 1.0;
  if (cells(0) * cells(1) > kMaxGridNodes)
    throw std::invalid_argument("robustness margins: resolution too fine for the region");
}

Setup makeSetup(const MarginOptions& o) {
  validateOptions(o);
  Setup s;
  s.lo = P2(o.region.lo(0), o.region.lo(1));
  s.hi = P2(o.region.hi(0), o.region.hi(1));
  s.resolution = o.resolution;
  // Coordinates carry a rounding error of about eps * scale; asking for less cannot succeed.
  const double scale = std::max({1.0, s.lo.cwiseAbs().maxCoeff(), s.hi.cwiseAbs().maxCoeff()});
  s.pointTol = std::max(1e-6 * o.tolerance, 64 * kEps * scale);
  s.paramTol = std::max(1e-2 * o.tolerance, 64 * kEps * scale);
  // Small against the grid (the gradient must see the local branch of a kinked field) but far
  // above rounding (error ~ eps |f| / step).
  s.fdStep = std::max(1e3 * kEps * scale, std::min(1e-3 * o.resolution, 1e-6 * scale));
  s.inBoxSlack = 16 * kEps * scale;
  return s;
}

bool inBox(const Setup& s, const P2& p) {
  return (p.array() >= s.lo.array() - s.inBoxSlack).all() &&
         (p.array() <= s.hi.array() + s.inBoxSlack).all();
}

bool isInside(double v) {
  return v <= 0.0;
}

// A sign change between two finite values; +-inf and NaN never count (a jump to +-inf marks
// the edge of a function's domain, not a zero).
bool crosses(double v0, double v1) {
  return std::isfinite(v0) && std::isfinite(v1) && isInside(v0) != isInside(v1);
}

// ---------------------------------------------------------------------------------------------
// Tracing: marching squares with every crossing bisected onto the zero set.

struct Segment {
  P2 p, q;  // p == q for an isolated crossing (a cell cut short by non-finite corners)
};

struct ZeroSet {
  std::vector<Segment> segments;
  double length = 0.0;
};

// Bisection between a point with f <= 0 and one with f > 0 (continuous f: a zero lies between).
// It is the primary refinement because it cannot leave the edge nor be misled by a kink.
P2 bisect(PlaneField& f, P2 in, P2 out, double tol) {
  for (int it = 0; it < 200 && (out - in).norm() > tol; ++it) {
    const P2 mid = 0.5 * (in + out);
    const double v = f(mid);
    if (std::isnan(v)) break;
    (isInside(v) ? in : out) = mid;
  }
  return 0.5 * (in + out);
}

const P2 kNoCrossing(std::numeric_limits<double>::quiet_NaN(), 0.0);
bool present(const P2& p) {
  return !std::isnan(p.x());
}

P2 edgeCrossing(PlaneField& f, const P2& p0, double v0, const P2& p1, double v1, double tol) {
  if (!crosses(v0, v1)) return kNoCrossing;
  return isInside(v0) ? bisect(f, p0, p1, tol) : bisect(f, p1, p0, tol);
}

class Tracer {
 public:
  Tracer(PlaneField& f, const Setup& s) : f_(f), s_(s) {
    nx_ = std::max<std::int64_t>(1, std::llround(std::ceil((s.hi.x() - s.lo.x()) / s.resolution)));
    ny_ = std::max<std::int64_t>(1, std::llround(std::ceil((s.hi.y() - s.lo.y()) / s.resolution)));
    hx_ = (s.hi.x() - s.lo.x()) / static_cast<double>(nx_);
    hy_ = (s.hi.y() - s.lo.y()) / static_cast<double>(ny_);
  }

  // Walks the grid row by row, keeping two rows of values and of edge crossings: memory is
  // O(columns) whatever the resolution.
  ZeroSet trace() {
    std::vector<double> below(nx_ + 1), above(nx_ + 1);
    std::vector<P2> bottom(nx_), top(nx_), side(nx_ + 1);
    evalRow(0, below);
    rowCrossings(0, below, bottom);
    for (std::int64_t j = 0; j < ny_; ++j) {
      evalRow(j + 1, above);
      rowCrossings(j + 1, above, top);
      for (std::int64_t i = 0; i <= nx_; ++i)
        side[i] = edgeCrossing(f_, node(i, j), below[i], node(i, j + 1), above[i], s_.pointTol);
      for (std::int64_t i = 0; i < nx_; ++i) {
        const double corners[4] = {below[i], below[i + 1], above[i + 1], above[i]};
        emitCell(i, j, corners, {bottom[i], side[i + 1], top[i], side[i]});
      }
      std::swap(below, above);
      std::swap(bottom, top);
    }
    return std::move(out_);
  }

 private:
  P2 node(std::int64_t i, std::int64_t j) const {
    // The last node is the box corner itself, not lo + n h with its rounding.
    return P2(i == nx_ ? s_.hi.x() : s_.lo.x() + static_cast<double>(i) * hx_,
              j == ny_ ? s_.hi.y() : s_.lo.y() + static_cast<double>(j) * hy_);
  }

  void evalRow(std::int64_t j, std::vector<double>& v) {
    for (std::int64_t i = 0; i <= nx_; ++i) v[i] = f_(node(i, j));
  }

  void rowCrossings(std::int64_t j, const std::vector<double>& v, std::vector<P2>& out) {
    for (std::int64_t i = 0; i < nx_; ++i)
      out[i] = edgeCrossing(f_, node(i, j), v[i], node(i + 1, j), v[i + 1], s_.pointTol);
  }

  void add(const P2& p, const P2& q) {
    out_.segments.push_back({p, q});
    out_.length += (q - p).norm();
  }

  // corners: (i,j), (i+1,j), (i+1,j+1), (i,j+1); edges: bottom, right, top, left.
  void emitCell(std::int64_t i, std::int64_t j, const double (&corners)[4],
                const std::array<P2, 4>& edges) {
    int n = 0;
    for (const P2& e : edges) n += present(e);
    if (n == 0) return;
    if (n == 4) {
      emitSaddle(i, j, corners, edges);
      return;
    }
    // Finite corners give an even count; an odd one means non-finite corners cut the cell, and
    // a lone crossing is kept as a point so that no traced point is lost.
    P2 pts[4];
    int k = 0;
    for (const P2& e : edges)
      if (present(e)) pts[k++] = e;
    if (k >= 2) add(pts[0], pts[1]);
    if (k == 1 || k == 3) add(pts[k - 1], pts[k - 1]);
  }

  // All four edges cross: the corners alternate in sign. The value at the cell centre decides
  // whether the inside corners (i,j) and (i+1,j+1) are joined across the cell.
  void emitSaddle(std::int64_t i, std::int64_t j, const double (&corners)[4],
                  const std::array<P2, 4>& e) {
    double centre = f_(0.5 * (node(i, j) + node(i + 1, j + 1)));
    if (!std::isfinite(centre)) centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
    if (isInside(centre) == isInside(corners[0])) {
      add(e[0], e[1]);  // around corner (i+1, j)
      add(e[2], e[3]);  // around corner (i, j+1)
    } else {
      add(e[3], e[0]);  // around corner (i, j)
      add(e[1], e[2]);  // around corner (i+1, j+1)
    }
  }

  PlaneField& f_;
  const Setup& s_;
  std::int64_t nx_, ny_;
  double hx_, hy_;
  ZeroSet out_;
};

// ---------------------------------------------------------------------------------------------
// Coarse search: least distance between the two segment sets.

struct SegmentPair {
  double d = kInf;
  P2 a = P2::Zero(), b = P2::Zero();  // closest points of the chords
  int ia = -1, ib = -1;
};

P2 closestOnSegment(const Segment& s, const P2& x) {
  const P2 d = s.q - s.p;
  const double l2 = d.squaredNorm();
  if (l2 == 0.0) return s.p;
  return s.p + std::clamp((x - s.p).dot(d) / l2, 0.0, 1.0) * d;
}

double cross(const P2& u, const P2& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Proper or touching intersection of two non-degenerate segments, with the crossing point.
bool intersect(const Segment& s, const Segment& t, P2& at) {
  const P2 r = s.q - s.p, u = t.q - t.p;
  const double den = cross(r, u);
  if (den == 0.0) return false;  // parallel: the endpoint distances below are exact
  const double a = cross(t.p - s.p, u) / den, b = cross(t.p - s.p, r) / den;
  if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) return false;
  at = s.p + a * r;
  return true;
}

void segmentDistance(const Segment& s, const Segment& t, SegmentPair& best, int is, int it) {
  P2 x = P2::Zero();
  if (intersect(s, t, x)) {
    best = {0.0, x, x, is, it};
    return;
  }
  auto consider = [&](const P2& a, const P2& b) {
    const double d = (a - b).norm();
    if (d < best.d) best = {d, a, b, is, it};
  };
  consider(s.p, closestOnSegment(t, s.p));
  consider(s.q, closestOnSegment(t, s.q));
  consider(closestOnSegment(s, t.p), t.p);
  consider(closestOnSegment(s, t.q), t.q);
}

// Segments grouped by the bucket of their midpoint, each group with its tight bounding box.
struct Bucket {
  int begin, end;  // range in Buckets::order
  P2 lo, hi;
};

struct Buckets {
  std::vector<int> order;
  std::vector<Bucket> groups;
};

Buckets bucketize(const ZeroSet& z, const Setup& s, double size) {
  const auto cols = static_cast<std::int64_t>(std::ceil((s.hi.x() - s.lo.x()) / size)) + 1;
  std::vector<std::pair<std::int64_t, int>> keyed;
  keyed.reserve(z.segments.size());
  for (int k = 0; k < static_cast<int>(z.segments.size()); ++k) {
    const P2 c = 0.5 * (z.segments[k].p + z.segments[k].q) - s.lo;
    const auto cx = static_cast<std::int64_t>(std::max(0.0, std::floor(c.x() / size)));
    const auto cy = static_cast<std::int64_t>(std::max(0.0, std::floor(c.y() / size)));
    keyed.emplace_back(cy * cols + cx, k);
  }
  std::sort(keyed.begin(), keyed.end());
  Buckets b;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    const Segment& seg = z.segments[keyed[k].second];
    if (k == 0 || keyed[k].first != keyed[k - 1].first)
      b.groups.push_back({static_cast<int>(k), static_cast<int>(k), seg.p, seg.p});
    Bucket& g = b.groups.back();
    g.end = static_cast<int>(k) + 1;
    g.lo = g.lo.cwiseMin(seg.p).cwiseMin(seg.q);
    g.hi = g.hi.cwiseMax(seg.p).cwiseMax(seg.q);
    b.order.push_back(keyed[k].second);
  }
  return b;
}

double boxDistance(const Bucket& a, const Bucket& b) {
  const P2 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

// For every segment of the first set that comes within `slack` of the least distance, its
// best partner, best first: the global minimum and its near rivals (other basins) for the polish.
std::vector<SegmentPair> nearPairs(const ZeroSet& za, const ZeroSet& zb, const Setup& s,
                                   double slack) {
  // Buckets of at least 32 cells, and at most ~512 per set so the bucket pairs stay few.
  const double size = std::max(32 * s.resolution, std::max(za.length, zb.length) / 512);
  const Buckets ba = bucketize(za, s, size), bb = bucketize(zb, s, size);
  struct Lower {
    double d;
    int ga, gb;
  };
  std::vector<Lower> lower;
  lower.reserve(ba.groups.size() * bb.groups.size());
  for (int ga = 0; ga < static_cast<int>(ba.groups.size()); ++ga)
    for (int gb = 0; gb < static_cast<int>(bb.groups.size()); ++gb)
      lower.push_back({boxDistance(ba.groups[ga], bb.groups[gb]), ga, gb});
  std::sort(lower.begin(), lower.end(), [](const Lower& x, const Lower& y) { return x.d < y.d; });

  std::vector<SegmentPair> partner(za.segments.size());
  double best = kInf;
  for (const Lower& l : lower) {
    if (l.d > best + slack) break;  // sorted: no later bucket pair can do better
    const Bucket &ga = ba.groups[l.ga], &gb = bb.groups[l.gb];
    for (int x = ga.begin; x < ga.end; ++x) {
      const int ia = ba.order[x];
      for (int y = gb.begin; y < gb.end; ++y) {
        const int ib = bb.order[y];
        segmentDistance(za.segments[ia], zb.segments[ib], partner[ia], ia, ib);
      }
      best = std::min(best, partner[ia].d);
    }
  }
  std::vector<SegmentPair> near;
  for (const SegmentPair& p : partner)
    if (p.d <= best + slack) near.push_back(p);
  std::sort(near.begin(), near.end(),
            [](const SegmentPair& x, const SegmentPair& y) { return x.d < y.d; });
  return near;
}

// ---------------------------------------------------------------------------------------------
// Polish: a local minimisation of |a - b| over a on one zero set and b on the other.

// Brent's minimisation without derivatives (Brent 1973, "localmin") of phi on [a, b] from x0;
// golden-section steps make it safe on the non-smooth minima of kinked zero sets.
template <class Phi>
double brentMinimize(Phi&& phi, double a, double b, double x0, double tol) {
  constexpr double kGolden = 0.3819660112501051;
  double x = x0, w = x0, v = x0;
  double fx = phi(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    const double t = tol + kEps * std::abs(x), t2 = 2 * t;
    if (std::abs(x - m) <= t2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > t) {  // try a parabola through x, w, v
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      r = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < t2 || b - u < t2) d = x < m ? t : -t;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m ? b : a) - x;
      d = kGolden * e;
    }
    const double u = x + (std::abs(d) >= t ? d : (d > 0 ? t : -t));
    const double fu = phi(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

// Puts points onto the zero set of one field: Newton steps along the gradient, damped so |f|
// decreases, and bisection along the normal where Newton stalls (on a kink, say).
class Projector {
 public:
  Projector(PlaneField& f, const Setup& s) : f_(f), s_(s) {}

  bool gradient(const P2& x, P2& g) {
    const double h = s_.fdStep;
    const P2 ex(h, 0.0), ey(0.0, h);
    g = P2(f_(x + ex) - f_(x - ex), f_(x + ey) - f_(x - ey)) / (2 * h);
    return g.allFinite() && g.squaredNorm() > 0.0;
  }

  bool project(const P2& start, P2& out) {
    P2 x = start.cwiseMax(s_.lo).cwiseMin(s_.hi);
    double fx = f_(x);
    if (!std::isfinite(fx)) return false;
    if (newton(x, fx)) {
      out = x;
      return inBox(s_, x);
    }
    return bisectAlongNormal(start.cwiseMax(s_.lo).cwiseMin(s_.hi), out) && inBox(s_, out);
  }

 private:
  bool newton(P2& x, double& fx) {
    const double cap = 4 * s_.resolution;  // never jump to another branch of the zero set
    for (int it = 0; it < 40; ++it) {
      if (fx == 0.0) return true;
      P2 g = P2::Zero();
      if (!gradient(x, g)) return false;
      if (std::abs(fx) / g.norm() <= s_.pointTol) return true;
      P2 step = -fx / g.squaredNorm() * g;
      if (step.norm() > cap) step *= cap / step.norm();
      bool decreased = false;
      for (int k = 0; k < 40 && !decreased; ++k, step *= 0.5) {
        const double fy = f_(x + step);
        if (std::isfinite(fy) && std::abs(fy) < std::abs(fx)) {
          x += step;
          fx = fy;
          decreased = true;
        }
      }
      if (!decreased) return false;
    }
    return false;
  }

  bool bisectAlongNormal(const P2& x0, P2& out) {
    const double f0 = f_(x0);
    P2 g = P2::Zero();
    if (!std::isfinite(f0) || !gradient(x0, g)) return false;
    const P2 dir = (isInside(f0) ? 1.0 : -1.0) * g.normalized();  // towards the other sign
    for (double t = s_.fdStep; t <= 8 * s_.resolution; t *= 2) {
      const P2 y = x0 + t * dir;
      const double fy = f_(y);
      if (std::isfinite(fy) && isInside(fy) != isInside(f0)) {
        out = isInside(f0) ? bisect(f_, x0, y, s_.pointTol) : bisect(f_, y, x0, s_.pointTol);
        return true;
      }
    }
    return false;
  }

  PlaneField& f_;
  const Setup& s_;
};

struct Pair {
  double d = kInf;
  P2 a = P2::Zero(), b = P2::Zero();
};

// A curve near a point, walked by a parameter: point(t) = projection of origin + t * tangent.
struct Chart {
  P2 origin, tangent;
};

bool chartFor(Projector& proj, const Segment& seg, const P2& near, Chart& c) {
  P2 dir = seg.q - seg.p;  // the chord: defined even on a kink, where the gradient is not
  if (dir.squaredNorm() == 0.0) {
    P2 g = P2::Zero();
    if (!proj.gradient(near, g)) return false;
    dir = P2(-g.y(), g.x());
  }
  c = {near, dir.normalized()};
  return true;
}

class Polisher {
 public:
  Polisher(Projector& pa, Projector& pb, const Setup& s) : pa_(pa), pb_(pb), s_(s) {}

  // Least |a - b| near the chord pair; every evaluated pair has both points on the zero sets,
  // so the best one seen is kept and returned (an upper bound that only decreases).
  Pair polish(const Chart& ca, const Chart& cb, Pair best) {
    best_ = best;
    Chart c = ca;
    const double half = 4 * s_.resolution;
    for (int round = 0; round < 16; ++round) {  // re-centre while the minimum is at the edge
      const double t =
          brentMinimize([&](double u) { return outer(c, cb, u); }, -half, half, 0.0, s_.paramTol);
      if (std::abs(t) < 0.9 * half) break;
      P2 moved = P2::Zero();
      if (!pa_.project(c.origin + t * c.tangent, moved)) break;
      c.origin = moved;
    }
    return best_;
  }

 private:
  double outer(const Chart& ca, const Chart& cb, double u) {
    P2 a = P2::Zero();
    if (!pa_.project(ca.origin + u * ca.tangent, a)) return kPenalty;
    P2 b = P2::Zero();
    const double d = footDistance(a, cb, b);
    if (d < best_.d) best_ = {d, a, b};
    return d;
  }

  // Distance from p to the second zero set near the chart, with the foot point.
  double footDistance(const P2& p, Chart c, P2& foot) {
    const double half = 4 * s_.resolution;
    double best = kPenalty;
    for (int round = 0; round < 16; ++round) {
      auto phi = [&](double u) {
        P2 b = P2::Zero();
        if (!pb_.project(c.origin + u * c.tangent, b)) return kPenalty;
        const double d = (p - b).norm();
        if (d < best) best = d, foot = b;
        return d;
      };
      const double t = brentMinimize(phi, -half, half, 0.0, s_.paramTol);
      if (std::abs(t) < 0.9 * half) break;
      P2 moved = P2::Zero();
      if (!pb_.project(c.origin + t * c.tangent, moved)) break;
      c.origin = moved;
    }
    return best;
  }

  Projector &pa_, &pb_;
  const Setup& s_;
  Pair best_;
};

// Both chord endpoints are bisected zero-set points: the best of the four endpoint pairs is a
// valid answer before any polish.
Pair endpointPair(const Segment& s, const Segment& t) {
  Pair best;
  for (const P2& a : {s.p, s.q})
    for (const P2& b : {t.p, t.q})
      if ((a - b).norm() < best.d) best = {(a - b).norm(), a, b};
  return best;
}

// Polishes the best chord pair and its near rivals that lie elsewhere (other local minima the
// chords cannot rank reliably, e.g. two branches at almost the same distance); at most a few,
// so the cost stays bounded.
Pair closestPair(const ZeroSet& za, const ZeroSet& zb, PlaneField& fa, PlaneField& fb,
                 const Setup& s) {
  if (za.segments.empty() || zb.segments.empty()) return {};
  // A chord misses its arc by at most ~resolution / 8 where the radius of curvature is at least
  // the resolution: rivals farther behind than that cannot win.
  const std::vector<SegmentPair> near = nearPairs(za, zb, s, 0.25 * s.resolution);
  Projector pa(fa, s), pb(fb, s);
  Polisher polisher(pa, pb, s);
  std::vector<const SegmentPair*> polished;
  Pair best;
  for (const SegmentPair& c : near) {
    if (polished.size() == kMaxPolished) break;
    const bool elsewhere = std::all_of(polished.begin(), polished.end(), [&](auto* o) {
      return (o->a - c.a).norm() > s.resolution || (o->b - c.b).norm() > s.resolution;
    });
    if (!elsewhere) continue;
    polished.push_back(&c);
    const Segment &sa = za.segments[c.ia], &sb = zb.segments[c.ib];
    Pair start = endpointPair(sa, sb);
    Chart ca, cb;
    if (chartFor(pa, sa, c.a, ca) && chartFor(pb, sb, c.b, cb))
      start = polisher.polish(ca, cb, start);
    if (start.d < best.d) best = start;
  }
  return best;
}

Vec toVec(const P2& p) {
  Vec v(2);
  v << p.x(), p.y();
  return v;
}

BoundaryDistance toResult(const Pair& p, int modeA, int modeB) {
  BoundaryDistance r;
  r.distance = p.d;
  if (std::isfinite(p.d)) r.a = toVec(p.a), r.b = toVec(p.b);
  r.modeA = modeA;
  r.modeB = modeB;
  return r;
}

ZeroSet traceField(const ScalarField& f, const Setup& s) {
  PlaneField pf(f);
  return Tracer(pf, s).trace();
}

// The entry of least distance (the first on ties; the first if all are +inf).
BoundaryDistance least(const std::vector<BoundaryDistance>& all) {
  return *std::min_element(all.begin(), all.end(),
                           [](const auto& x, const auto& y) { return x.distance < y.distance; });
}

}  // namespace

BoundaryDistance distanceBetweenZeroSets(const ScalarField& f, const ScalarField& g,
                                         const MarginOptions& options) {
  const Setup s = makeSetup(options);
  const ZeroSet zf = traceField(f, s), zg = traceField(g, s);
  PlaneField pf(f), pg(g);
  return toResult(closestPair(zf, zg, pf, pg, s), 0, 0);
}

RobustnessMargins computeMargins(const Controller& controller, const MarginOptions& options) {
  const int m = controller.numModes();
  if (m < 2)
    throw std::invalid_argument(
        "robustness margins: the controller needs at least two modes (has " + std::to_string(m) +
        ")");
  std::vector<int> modes;
  std::vector<std::pair<int, int>> pairs;
  for (int q = 0; q < m; ++q) {
    modes.push_back(q);
    for (int p = q + 1; p < m; ++p) pairs.emplace_back(q, p);
  }
  return computeMargins(controller, options, modes, pairs);
}

RobustnessMargins computeMargins(const Controller& controller, const MarginOptions& options,
                                 const std::vector<int>& modes,
                                 const std::vector<std::pair<int, int>>& pairs) {
  const Setup s = makeSetup(options);
  const int m = controller.numModes();
  if (m < 2)
    throw std::invalid_argument(
        "robustness margins: the controller needs at least two modes (has " + std::to_string(m) +
        ")");
  if (modes.empty()) throw std::invalid_argument("robustness margins: no modes given");
  for (int q : modes)
    if (q < 0 || q >= m)
      throw std::invalid_argument("robustness margins: mode " + std::to_string(q) +
                                  " out of range");
  auto slot = [&](int q) {
    const auto it = std::find(modes.begin(), modes.end(), q);
    if (it == modes.end())
      throw std::invalid_argument("robustness margins: pair names unlisted mode " +
                                  std::to_string(q));
    return static_cast<std::size_t>(it - modes.begin());
  };
  // Each zero set is traced once: the boundary of D_c^q serves both margins.
  std::vector<ScalarField> flow, jump;
  std::vector<ZeroSet> flowSet, jumpSet;
  const auto& out = options.excluded;
  for (int q : modes) {
    flow.emplace_back([&controller, &out, q](const Vec& y) {
      return out && out(y) ? kInf : controller.flowSetValue(y, q);
    });
    jump.emplace_back([&controller, &out, q](const Vec& y) {
      return out && out(y) ? kInf : controller.jumpSetValue(y, q);
    });
    flowSet.push_back(traceField(flow.back(), s));
    jumpSet.push_back(traceField(jump.back(), s));
  }
  RobustnessMargins r;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    PlaneField fc(flow[i]), fd(jump[i]);
    r.existencePerMode.push_back(
        toResult(closestPair(flowSet[i], jumpSet[i], fc, fd, s), modes[i], modes[i]));
  }
  for (const auto& [q, p] : pairs) {
    const std::size_t a = slot(q), b = slot(p);
    PlaneField fq(jump[a]), fp(jump[b]);
    r.jumpPerPair.push_back(toResult(closestPair(jumpSet[a], jumpSet[b], fq, fp, s), q, p));
  }
  r.existence = least(r.existencePerMode);
  if (!r.jumpPerPair.empty()) r.jump = least(r.jumpPerPair);
  r.jump.distance = r.jumpPerPair.empty() ? kInf : r.jump.distance;
  return r;
}

}  // namespace hb
