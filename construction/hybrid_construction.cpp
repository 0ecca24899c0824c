#include "construction/hybrid_construction.hpp"

#include <cmath>
#include <cstdio>

#include "construction/trap_search.hpp"
#include "controllers/blade_hybrid_controller.hpp"
#include "core/errors.hpp"
#include "environments/barrier_widths.hpp"
#include "environments/map_limits.hpp"
#include "environments/support_pairs.hpp"

namespace hb {

namespace {

std::string pointText(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f)", p.x(), p.y());
  return buf;
}

std::string lengthText(double v) {  // four significant digits
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::vector<std::string> meetingSupports(const EnvironmentSpec& env, double width) {
  // A pile of overlapping obstacles has ~n^2/2 meeting pairs: list the first few.
  constexpr std::size_t kMaxListed = 20;
  const double narrowest =
      2 * map_limits::kMinBarrierFraction * (env.boundsHi - env.boundsLo).norm();
  const BarrierWidthPlan plan = barrierWidths(env, width);
  std::vector<std::string> reasons;
  for (const SupportMeeting& m : plan.meetings) {
    if (m.refinedGap >= narrowest) continue;  // per-obstacle widths separate the supports
    if (reasons.size() == kMaxListed) {
      reasons.push_back("more obstacles are too close (the list stops after " +
                        std::to_string(kMaxListed) + " pairs)");
      return reasons;
    }
    const std::string& a = env.obstacles[static_cast<std::size_t>(m.first)].name;
    const std::string& b = env.obstacles[static_cast<std::size_t>(m.second)].name;
    const std::string gap = formatNumber(std::round(m.refinedGap * 1e4) / 1e4);
    reasons.push_back(
        "the barrier supports of '" + a + "' and '" + b + "' meet (gap " + gap +
        (m.refinedGap > 0 ? " < 2 x the smallest barrier width " + lengthText(narrowest / 2)
                          : ": they touch or overlap") +
        "): no per-obstacle width separates them, B(min d) has a kink there whose valley can "
        "hold the vehicle");
  }
  if (plan.truncated)
    reasons.push_back("more than " + std::to_string(kMaxWidthPairs) +
                      " obstacle pairs lie within 2.1 barrier widths: too many to give "
                      "per-obstacle widths");
  return reasons;
}

namespace {

// The trap search of trap_search.hpp: its critical points and traps become reasons, a trap first.
void searchAllModes(const EnvironmentSpec& env, const MapFields& fields, HybridValidity& v) {
  std::shared_ptr<TrapSearchReport> traps;
  try {
    TrapSearchOptions o;
    if (criticalSearchSeeds()) {  // the fuzz harnesses' coarse search: the same code, a few runs
      o.gridPerAxis = 2;
      o.kinkGridPerAxis = 8;
      o.horizon = 0.5;
      o.maxSimulations = 4;
    }
    traps = std::make_shared<TrapSearchReport>(searchTraps(env, fields, o));
  } catch (const std::invalid_argument&) {
    return;  // no controller on this map (e.g. more than 30 saddles): makeMapProblem says why
  }
  for (const auto& [q, c] : traps->critical) {
    v.valid = false;
    v.reasons.push_back(std::string("V_q has a ") + toString(c.kind) + " at " +
                        pointText(c.position) + " in mode " + std::to_string(q) +
                        ", besides the target: a solution can stop there");
  }
  if (const TrapRun* t = traps->firstTrap()) {
    v.valid = false;
    v.trap = "hybrid: trap at " + pointText(t->final) + " in mode " + std::to_string(t->finalMode) +
             ": without noise the solution from " + pointText(t->start) + " in mode " +
             std::to_string(t->mode) + " ends as " + std::string(toString(t->outcome)) + " after " +
             formatNumber(std::round(t->t * 1e3) / 1e3) + " s short of the target";
    v.reasons.insert(v.reasons.begin(), v.trap);
  }
  v.traps = std::move(traps);
}

}  // namespace

HybridValidity checkHybridConstruction(const EnvironmentSpec& env, const MapFields& fields) {
  HybridValidity v;
  for (int q = 0; q < 2; ++q) {
    auto& points = v.critical[static_cast<std::size_t>(q)];
    points = criticalPoints(env, fields, q);
    for (const CriticalPoint& c : points) {
      const bool target =
          c.kind == CriticalKind::kMinimum && (c.position - env.target).norm() < 1e-6;
      if (target) continue;
      v.valid = false;
      v.reasons.push_back("V_" + std::to_string(q + 1) + " has a " + toString(c.kind) + " at " +
                          pointText(c.position) + " in O_" + std::to_string(q + 1) +
                          ", besides the target: a solution can stop there in mode " +
                          std::to_string(q + 1));
    }
  }
  for (const std::string& r : meetingSupports(env, fields.barrier.width())) {
    v.valid = false;
    v.reasons.push_back(r);
  }
  // Only where the cheap checks pass: a refused map needs no simulation (and a 1000-disk one
  // would take minutes).
  if (v.valid) searchAllModes(env, fields, v);
  return v;
}

std::shared_ptr<const Controller> makeBladeHybrid(const EnvironmentSpec& env,
                                                  const MapFields& fields,
                                                  const HysteresisParameters& hysteresis) {
  std::vector<std::array<ObstacleSpec, 2>> pairs;
  for (std::size_t k = 0; k < fields.wedges[0].size(); ++k)
    pairs.push_back({fields.wedges[0][k], fields.wedges[1][k]});
  return std::make_shared<BladeHybridController>(env.obstacles, pairs, env.vehicleRadius,
                                                 env.target, fields.barrier, hysteresis,
                                                 fields.widths);
}

}  // namespace hb
