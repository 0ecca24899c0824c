#include "environments/map_reader.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "environments/map_limits.hpp"

namespace hb {
namespace {

namespace lim = map_limits;

}  // namespace

Vec MapReader::position(const Field& f) const {
  Vec p(n_);
  if (n_ == 2) {
    const Point2 xy = point(f);  // both numbers first: the planar maps' order of messages
    p << xy.x(), xy.y();
  } else {
    if (f.node.IsSequence() && f.node.size() == 2)
      fail(f, "must be a point [x, y, z] (got a 2-D point [x, y]: this map has dimension 3)");
    if (!f.node.IsSequence() || f.node.size() != 3)
      fail(f, "must be a point [x, y, z] (got " + describe(f.node) + ")");
  }
  const std::vector<Field> items = list(f);
  for (int k = 0; k < n_; ++k) {
    const Field& item = items[static_cast<std::size_t>(k)];
    if (n_ != 2) p[k] = number(item);
    if (std::abs(p[k]) <= lim::kMaxCoordinate) continue;
    fail(item, "coordinates must lie in [-" + formatValue(lim::kMaxCoordinate) + ", " +
                   formatValue(lim::kMaxCoordinate) + "] m (got " + formatValue(p[k]) + ")");
  }
  return p;
}

double MapReader::inRange(const Field& f, double lo, double hi, const std::string& what) const {
  const double v = number(f);
  if (v < lo || v > hi) {
    fail(f, "must be in [" + formatValue(lo) + ", " + formatValue(hi) + "]" + what + " (got " +
                formatValue(v) + ")");
  }
  return v;
}

double MapReader::size(const Field& f) const {
  positive(f);  // the plain "must be > 0" first: the common mistake gets the plain message
  return inRange(f, lim::kMinSize, lim::kMaxSize, " m");
}

std::vector<Field> MapReader::boundedList(const Field& f, std::size_t max,
                                          const std::string& what) const {
  if (f.node.IsSequence() && f.node.size() > max) {
    fail(f, "at most " + std::to_string(max) + " " + what + " (got " +
                std::to_string(f.node.size()) + ")");
  }
  return list(f);
}

void MapReader::bounds(const Field& f, Vec& lo, Vec& hi) const {
  const MapView view = map(f);
  checkKeys(view, {"lo", "hi"}, "");
  lo = position(required(view, "lo"));
  hi = position(required(view, "hi"));
  for (int k = 0; k < n_; ++k) {
    const std::string i = "[" + std::to_string(k) + "]";
    if (!(lo[k] < hi[k]))
      fail(f, "lo" + i + " = " + formatValue(lo[k]) + " must be < hi" + i + " = " +
                  formatValue(hi[k]));
    if (hi[k] - lo[k] < lim::kMinExtent)
      fail(f, "hi" + i + " - lo" + i + " = " + formatValue(hi[k] - lo[k]) +
                  " must be >= " + formatValue(lim::kMinExtent) + " m");
  }
}

// The paper's constraints: mu > 1, lambda > 0, gamma > 0 (Assumption 4.2), mu - lambda > 1 (the
// hybrid controller's, checked here when the map gives both), with the upper ends of
// map_limits.hpp.
void MapReader::controller(const Field* c, const Field& root, double diagonal,
                           const std::vector<std::string>& allowed,
                           MapControllerParameters& out) const {
  if (!c || c->node.IsNull()) {
    const Field& blame = c ? *c : root;
    barrierWidth(MapView{blame, {}, {}}, blame, diagonal, out);  // the default must suit the map
    return;
  }
  const MapView view = map(*c);
  checkKeys(view, allowed, "");
  barrierWidth(view, *c, diagonal, out);
  if (const Field* m = view.find("mu")) {
    out.mu = number(*m);
    if (*out.mu <= 1) fail(*m, "must be > 1 (got " + m->node.Scalar() + ")");
    inRange(*m, 1, lim::kMaxMu, "");
  }
  if (const Field* l = view.find("lambda")) {
    out.lambda = positive(*l);
    inRange(*l, 0, lim::kMaxMu, "");
    if (out.mu && *out.mu - *out.lambda <= 1) {
      fail(*l, "mu - lambda must be > 1 (mu " + formatValue(*out.mu) + ", lambda " +
                   formatValue(*out.lambda) + ")");
    }
  }
  if (const Field* g = view.find("gamma")) {
    out.gamma = positive(*g);
    inRange(*g, 0, lim::kMaxGamma, "");
  }
  if (const Field* a = view.find("wedge_half_angle_deg")) {
    const double deg = number(*a);
    if (deg <= 0 || deg > 45) fail(*a, "must be in (0, 45] degrees (got " + a->node.Scalar() + ")");
    out.wedgeHalfAngle = deg * std::numbers::pi / 180;
  }
}

// The barrier width, given or defaulted, must suit the workspace (see map_limits.hpp).
void MapReader::barrierWidth(const MapView& view, const Field& blame, double diagonal,
                             MapControllerParameters& out) const {
  const double lo = lim::kMinBarrierFraction * diagonal, hi = lim::kMaxBarrierFraction * diagonal;
  // Short: the whole line, file path included, must stay under 200 characters.
  const auto g4 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  const std::string range = "[" + g4(lo) + ", " + g4(hi) + "] m (" +
                            formatValue(lim::kMinBarrierFraction) + "-" +
                            formatValue(lim::kMaxBarrierFraction) + " workspace diagonals)";
  if (const Field* w = view.find("barrier_width")) {
    out.barrierWidth = positive(*w);
    if (*out.barrierWidth < lo || *out.barrierWidth > hi)
      fail(*w, "must be in " + range + " (got " + formatValue(*out.barrierWidth) + ")");
    return;
  }
  if (lim::kDefaultBarrierWidth >= lo && lim::kDefaultBarrierWidth <= hi) return;
  fail(Field{blame.node, "controller.barrier_width", blame.line},
       "missing, and the default " + formatValue(lim::kDefaultBarrierWidth) + " is outside " +
           range + ": give one");
}

void MapReader::requireInBounds(const Field& f, const Vec& p, const EnvironmentSpec& spec) const {
  const bool inside =
      (p.array() >= spec.boundsLo.array()).all() && (p.array() <= spec.boundsHi.array()).all();
  if (!inside)
    fail(f, formatPoint(p) + " lies outside bounds " + formatPoint(spec.boundsLo) + " - " +
                formatPoint(spec.boundsHi));
}

NamedStart MapReader::start(const Field& f, const EnvironmentSpec& spec) const {
  static const std::vector<std::string> kStartKeys = {"name", "position"};
  const MapView view = map(f);
  checkKeys(view, kStartKeys, "");
  NamedStart s;
  s.line = f.line;
  s.name = name(required(view, "name"));
  const Field pos = required(view, "position");
  s.position = position(pos);
  requireInBounds(pos, s.position, spec);
  return s;
}

}  // namespace hb
