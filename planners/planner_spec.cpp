#include "planners/planner_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hb {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void require(bool ok, const char* option, const std::string& reason) {
  if (ok) return;
  std::string m = option;
  m += ": ";
  m += reason;
  throw std::invalid_argument(m);
}

void requirePositive(const char* option, double v) {
  require(std::isfinite(v) && v > 0, option, "must be > 0 (got " + number(v) + ")");
}

// The control family's own fields.
void validateControl(const PlannerSpec& spec) {
  const UnicycleBounds& b = spec.unicycle;
  requirePositive("--max-speed", b.maxSpeed);
  requirePositive("--max-turn-rate", b.maxTurnRate);
  require(b.minSpeed == 0 || b.minSpeed == -b.maxSpeed, "--reverse",
          "the least speed must be 0 or -max_speed (got " + number(b.minSpeed) + ")");
  require(std::isfinite(spec.goalTolerance) && spec.goalTolerance >= 0, "--goal-tolerance",
          "must be >= 0 (got " + number(spec.goalTolerance) + ")");
}

}  // namespace

const std::vector<std::string>& plannerNames(PlannerFamily family) {
  static const std::vector<std::string> geometric = {
      "RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "BITstar",
      "FMT",        "PRM", "PRMstar", "LazyPRMstar"};
  static const std::vector<std::string> control = {"RRT", "KPIECE1", "SST"};
  return family == PlannerFamily::kControl ? control : geometric;
}

std::string plannerNameList(PlannerFamily family) {
  std::string s;
  for (const std::string& n : plannerNames(family)) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

void validate(const PlannerSpec& spec) {
  const auto& names = plannerNames(spec.family);
  std::string known = "unknown planner '";
  known += spec.name;
  known += "' (known: ";
  known += plannerNameList(spec.family);
  known += ")";
  require(std::find(names.begin(), names.end(), spec.name) != names.end(), "--controller", known);
  requirePositive("--plan-time", spec.timeBudget);
  require(spec.iterationBudget >= 0, "--plan-iterations",
          "must be >= 0 (got " + std::to_string(spec.iterationBudget) + ")");
  require(spec.objective == "length" || spec.objective == "clearance", "--objective",
          "unknown '" + spec.objective + "' (known: length, clearance)");
  require(std::isfinite(spec.clearanceMargin) && spec.clearanceMargin >= 0, "--clearance-margin",
          "must be >= 0 (got " + number(spec.clearanceMargin) + ")");
  require(std::isfinite(spec.startRepair) && spec.startRepair >= 0 && spec.startRepair < 1,
          "--start-repair", "must be in [0, 1) (got " + number(spec.startRepair) + ")");
  require(std::isfinite(spec.resolution) && spec.resolution > 0 && spec.resolution < 1,
          "--plan-resolution", "must be in (0, 1) (got " + number(spec.resolution) + ")");
  require(std::isfinite(spec.pathSpacing) && spec.pathSpacing >= 0, "--path-spacing",
          "must be >= 0 (got " + number(spec.pathSpacing) + ")");
  // A period so short that t + T rounds to t would replan forever without time moving.
  require(std::isfinite(spec.replanPeriod) && (spec.replanPeriod == 0 || spec.replanPeriod >= 1e-3),
          "--replan-period",
          "must be 0 (plan once) or >= 0.001 s (got " + number(spec.replanPeriod) + ")");
  requirePositive("--lookahead", spec.tracker.lookahead);
  requirePositive("--track-speed", spec.tracker.maxSpeed);
  requirePositive("--track-gain", spec.tracker.gain);
  if (spec.family == PlannerFamily::kControl) validateControl(spec);
}

}  // namespace hb
