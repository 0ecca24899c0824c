// The JSON report of an environment map (see env_report.hpp).
#include "experiment/env_report.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <Eigen/Geometry>

#include "construction/trap_search.hpp"
#include "experiment/map_json.hpp"

namespace hb {

nlohmann::json criticalJson(const CriticalPoint& c) {
  return {{"kind", toString(c.kind)},
          {"position", {c.position.x(), c.position.y()}},
          {"value", c.value},
          {"eigenvalues", {c.eigenvalues.x(), c.eigenvalues.y()}},
          {"stable_direction", {c.stableDirection.x(), c.stableDirection.y()}},
          {"unstable_direction", {c.unstableDirection.x(), c.unstableDirection.y()}},
          {"gradient_norm", c.gradientNorm}};
}

std::vector<SiteMargins> mapMargins(const EnvironmentSpec& env, const MapFields& f,
                                    const MapMarginOptions& options) {
  if (f.wedges[0].empty()) return {};
  std::vector<SaddleAnchor> anchors;
  for (const CriticalPoint& c : f.singleBarrierCritical)
    if (c.kind == CriticalKind::kSaddle)
      anchors.push_back({c.position, f.obstacles->clearance(c.position).nearest});
  std::vector<std::array<ObstacleSpec, 2>> pairs;
  for (std::size_t k = 0; k < f.wedges[0].size(); ++k)
    pairs.push_back({f.wedges[0][k], f.wedges[1][k]});
  Box bounds{Vec(2), Vec(2)};
  bounds.lo << env.boundsLo.x(), env.boundsLo.y();
  bounds.hi << env.boundsHi.x(), env.boundsHi.y();
  try {
    const BladeHybridController c = mapHybridController(env, f);
    MapMarginOptions o = options;
    if (!o.clearance)
      o.clearance = [&f](const Point2& x) { return f.obstacles->clearance(x).distance; };
    const auto sites = marginSites(anchors, pairs, f.barrier.width(), env.vehicleRadius, bounds,
                                   options.maxContext);
    return computeMapMargins(c, sites, o);
  } catch (const std::invalid_argument&) {
    return {};  // no controller on this map (e.g. more than 30 saddles): nothing to measure
  }
}

namespace {

nlohmann::json distanceJson(const BoundaryDistance& d) {
  nlohmann::json j = {{"modes", {d.modeA, d.modeB}}};
  if (std::isfinite(d.distance)) {
    j["distance"] = d.distance;
    j["a"] = {d.a[0], d.a[1]};
    j["b"] = {d.b[0], d.b[1]};
  } else {
    j["distance"] = nullptr;  // a boundary does not meet the site
  }
  return j;
}

nlohmann::json runJson(const TrapRun& t) {
  return {{"start", vecJson(t.start)},
          {"mode", t.mode},
          {"outcome", toString(t.outcome)},
          {"final", vecJson(t.final)},
          {"final_mode", t.finalMode},
          {"t", t.t},
          {"from_kink", t.fromKink},
          {"held", t.held},
          {"trap", t.trap()}};
}

std::string distanceText(const BoundaryDistance& d) {
  if (!std::isfinite(d.distance)) return "none";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.6f (modes %d, %d)", d.distance, d.modeA, d.modeB);
  return buf;
}

}  // namespace

nlohmann::json marginsJson(const std::vector<SiteMargins>& margins) {
  nlohmann::json out = nlohmann::json::array();
  for (const SiteMargins& m : margins) {
    nlohmann::json existence = nlohmann::json::array(), jump = nlohmann::json::array();
    for (const BoundaryDistance& d : m.margins.existencePerMode)
      existence.push_back(distanceJson(d));
    for (const BoundaryDistance& d : m.margins.jumpPerPair) jump.push_back(distanceJson(d));
    out.push_back({{"pair", m.site.pair},
                   {"saddle", vecJson(m.site.saddle)},
                   {"region",
                    {{"lo", {m.site.region.lo[0], m.site.region.lo[1]}},
                     {"hi", {m.site.region.hi[0], m.site.region.hi[1]}}}},
                   {"context_pairs", m.site.context},
                   {"context_truncated", m.site.contextTruncated},
                   {"modes", m.modes},
                   {"existence", distanceJson(m.existence)},
                   {"jump", distanceJson(m.jump)},
                   {"jump_any", distanceJson(m.jumpAny)},
                   {"band", m.band},
                   {"existence_away", distanceJson(m.existenceAway)},
                   {"jump_away", distanceJson(m.jumpAway)},
                   {"existence_per_mode", existence},
                   {"jump_per_pair", jump}});
  }
  return out;
}

nlohmann::json trapSearchJson(const TrapSearchReport& t) {
  nlohmann::json critical = nlohmann::json::array(), failures = nlohmann::json::array();
  for (const auto& [q, c] : t.critical) {
    nlohmann::json j = criticalJson(c);
    j["mode"] = q;
    critical.push_back(j);
  }
  for (const TrapRun& r : t.failures) failures.push_back(runJson(r));
  return {{"modes", t.modes},
          {"modes_truncated", t.modesTruncated},
          {"critical_points", critical},
          {"kink_points", t.kinkPoints},
          {"kink_valleys", t.kinkValleys},
          {"kink_candidates", t.kinkCandidates},
          {"simulations", t.simulations},
          {"reached", t.reached},
          {"failures", failures}};
}

void printTrapsAndMargins(const HybridValidity& h, const std::vector<SiteMargins>& margins) {
  if (h.traps) {
    const TrapSearchReport& t = *h.traps;
    std::printf(
        "  trap search: %zu mode(s)%s, %zu critical point(s) besides the target, "
        "%d kink point(s) (%d valleys, %d simulated), %d zero-noise run(s): %d reached, "
        "%zu failed\n",
        t.modes.size(), t.modesTruncated ? " (truncated)" : "", t.critical.size(), t.kinkPoints,
        t.kinkValleys, t.kinkCandidates, t.simulations, t.reached, t.failures.size());
    constexpr std::size_t kListed = 8;  // the JSON report lists them all
    for (std::size_t i = 0; i < std::min(kListed, t.failures.size()); ++i) {
      const TrapRun& r = t.failures[i];
      std::printf("    %s: from (%.4f, %.4f) mode %d -> %s at (%.4f, %.4f) mode %d, t %.3f s\n",
                  r.trap() ? "TRAP" : "fail", r.start.x(), r.start.y(), r.mode,
                  std::string(toString(r.outcome)).c_str(), r.final.x(), r.final.y(), r.finalMode,
                  r.t);
    }
    if (t.failures.size() > kListed)
      std::printf("    ... %zu more (check-env --json lists them)\n", t.failures.size() - kListed);
  } else {
    std::printf("  trap search: not run (refused before it)\n");
  }
  for (const SiteMargins& m : margins)
    std::printf(
        "  margins at saddle (%.4f, %.4f), pair %d, %zu mode(s)%s, outside the band "
        "d < %.4f: existence %s, jump %s\n",
        m.site.saddle.x(), m.site.saddle.y(), m.site.pair, m.modes.size(),
        m.site.contextTruncated ? " (context truncated)" : "", m.band,
        distanceText(m.existenceAway).c_str(), distanceText(m.jumpAway).c_str());
}

nlohmann::json envJson(const EnvironmentSpec& env, const MapFields& f, const HybridValidity& h) {
  nlohmann::json j = mapJson(env, f);
  // Close obstacles' own barrier widths (environments/barrier_widths.hpp); absent when all are w.
  for (std::size_t i = 0; i < f.widths.obstacles.size(); ++i)
    j["obstacles"][i]["barrier_width"] = f.widths.obstacles[i];
  for (int q = 0; q < 2; ++q) {
    nlohmann::json w = nlohmann::json::array();
    for (const ObstacleSpec& o : f.wedges[static_cast<std::size_t>(q)])
      w.push_back(obstacleJson(o));
    j["wedges"][std::to_string(q + 1)] = w;
  }
  nlohmann::json single = nlohmann::json::array();
  for (const CriticalPoint& c : f.singleBarrierCritical) single.push_back(criticalJson(c));
  j["critical_points"]["single_barrier"] = single;
  for (int q = 0; q < 2; ++q) {
    nlohmann::json m = nlohmann::json::array();
    for (const CriticalPoint& c : h.critical[static_cast<std::size_t>(q)])
      m.push_back(criticalJson(c));
    j["critical_points"]["V_" + std::to_string(q + 1)] = m;
  }
  j["hybrid"] = {{"valid", h.valid}, {"reasons", h.reasons}};
  if (h.traps) j["hybrid"]["trap_search"] = trapSearchJson(*h.traps);
  // Margins of a construction refused before the trap search (a critical point of V_q,
  // touching obstacles) would measure a controller nobody runs, and cost minutes on maps with
  // many polygon saddles: they are left out (empty).
  const bool measured = h.valid || h.traps;
  j["hybrid"]["margins"] = marginsJson(measured ? mapMargins(env, f) : std::vector<SiteMargins>{});
  return j;
}

}  // namespace hb
