#include "analysis/map_margins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "environments/obstacle_field.hpp"

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

BoundaryDistance least(const std::vector<BoundaryDistance>& all) {
  BoundaryDistance best;
  best.distance = kInf;
  for (const BoundaryDistance& d : all)
    if (d.distance < best.distance) best = d;
  return best;
}

// The least jump margin over the pairs that flip bit k.
BoundaryDistance leastOwn(const RobustnessMargins& m, int k) {
  std::vector<BoundaryDistance> own;
  for (const BoundaryDistance& d : m.jumpPerPair)
    if ((d.modeA ^ d.modeB) == (1 << k)) own.push_back(d);
  return least(own);
}

// The other pairs whose blades may come within the barrier width of the site, nearest first.
std::vector<std::pair<double, int>> contextCandidates(
    const std::vector<std::array<ObstacleSpec, 2>>& pairs, int k, const Point2& centre,
    double reach, double vehicleRadius) {
  std::vector<std::pair<double, int>> near;
  for (int j = 0; j < static_cast<int>(pairs.size()); ++j) {
    if (j == k) continue;
    const auto& blades = pairs[static_cast<std::size_t>(j)];
    const ObstacleField f({blades[0], blades[1]}, vehicleRadius);
    const double d = f.planarQuery(centre).distance;
    if (d <= reach) near.emplace_back(d, j);
  }
  std::sort(near.begin(), near.end());
  return near;
}

}  // namespace

std::vector<MarginSite> marginSites(const std::vector<SaddleAnchor>& anchors,
                                    const std::vector<std::array<ObstacleSpec, 2>>& pairs,
                                    double barrierWidth, double vehicleRadius, const Box& bounds,
                                    int maxContext) {
  if (anchors.size() != pairs.size())
    throw std::invalid_argument("map margins: one anchor per blade pair is needed");
  if (bounds.lo.size() != 2 || bounds.hi.size() != 2)
    throw std::invalid_argument("map margins: the bounds must be a 2-D box");
  std::vector<MarginSite> sites;
  for (int k = 0; k < static_cast<int>(anchors.size()); ++k) {
    const SaddleAnchor& a = anchors[static_cast<std::size_t>(k)];
    const double h = (a.saddle - a.apex).norm() + barrierWidth;
    MarginSite s;
    s.pair = k;
    s.saddle = a.saddle;
    s.region.lo = Vec(2);
    s.region.hi = Vec(2);
    for (int i = 0; i < 2; ++i) {
      s.region.lo(i) = std::max(bounds.lo(i), a.saddle(i) - h);
      s.region.hi(i) = std::min(bounds.hi(i), a.saddle(i) + h);
    }
    const Point2 centre(0.5 * (s.region.lo(0) + s.region.hi(0)),
                        0.5 * (s.region.lo(1) + s.region.hi(1)));
    const double halfDiag = 0.5 * (s.region.hi - s.region.lo).norm();
    const auto near = contextCandidates(pairs, k, centre, halfDiag + barrierWidth, vehicleRadius);
    for (const auto& [d, j] : near)
      if (static_cast<int>(s.context.size()) < maxContext) s.context.push_back(j);
    s.contextTruncated = static_cast<int>(near.size()) > maxContext;
    sites.push_back(std::move(s));
  }
  return sites;
}

std::vector<SiteMargins> computeMapMargins(const Controller& controller,
                                           const std::vector<MarginSite>& sites,
                                           const MapMarginOptions& options) {
  std::vector<SiteMargins> out;
  for (const MarginSite& site : sites) {
    std::vector<int> bits{site.pair};
    bits.insert(bits.end(), site.context.begin(), site.context.end());
    SiteMargins r;
    r.site = site;
    for (int c = 0; c < (1 << bits.size()); ++c) {
      int q = 0;
      for (std::size_t b = 0; b < bits.size(); ++b)
        if ((c >> b) & 1) q |= 1 << bits[b];
      r.modes.push_back(q);
    }
    std::vector<std::pair<int, int>> pairs;
    for (int q : r.modes)  // the saddle's own switch: bit k (context flips are other sites')
      if (((q >> site.pair) & 1) == 0) pairs.emplace_back(q, q | (1 << site.pair));
    MarginOptions o;
    o.region = site.region;
    o.resolution = (site.region.hi - site.region.lo).maxCoeff() / options.cellsPerSide;
    o.tolerance = options.tolerance;
    r.existence.distance = r.jump.distance = r.jumpAny.distance = kInf;
    if (options.whole || !options.clearance) {
      r.margins = computeMargins(controller, o, r.modes, pairs);
      r.existence = least(r.margins.existencePerMode);
      r.jump = leastOwn(r.margins, site.pair);
      r.jumpAny = least(r.margins.jumpPerPair);
    }
    if (options.clearance) {
      r.band = options.bandFraction * options.clearance(site.saddle);
      const auto& clearance = options.clearance;
      const double band = r.band;
      o.excluded = [&clearance, band](const Vec& y) {
        return clearance(Point2(y[0], y[1])) < band;
      };
      const RobustnessMargins away = computeMargins(controller, o, r.modes, pairs);
      if (!options.whole) r.margins = away;
      r.existenceAway = least(away.existencePerMode);
      r.jumpAway = leastOwn(away, site.pair);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace hb
