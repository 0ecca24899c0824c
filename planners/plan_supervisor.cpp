#include "planners/plan_supervisor.hpp"

#include <cmath>
#include <limits>

#include "core/rng.hpp"
#include "planners/homotopy.hpp"
#include "planners/ompl_control_planner.hpp"

namespace hb {

std::uint64_t PlanSupervisor::planSeed(std::uint64_t trialSeed, int k) {
  return deriveSeed(trialSeed, 100 + static_cast<std::uint64_t>(k));
}

PlanSupervisor::PlanSupervisor(std::shared_ptr<const PlanningContext> context, PlannerSpec spec,
                               PathTracker& tracker, std::uint64_t trialSeed)
    : ctx_(std::move(context)), spec_(std::move(spec)), tracker_(tracker), trialSeed_(trialSeed) {}

std::vector<Vec> remainingPath(const PathTracker& tracker, const Vec& y, int q) {
  const TrackedPath& p = tracker.path();
  const int k = std::min(q, p.segments() - 1);
  std::vector<Vec> rest{y, p.at(tracker.projection(y, k), k)};
  rest.insert(rest.end(), p.points().begin() + k + 1, p.points().end());
  return rest;
}

PlanResult PlanSupervisor::planFrom(const Vec& y, std::uint64_t seed) const {
  if (spec_.family == PlannerFamily::kGeometric)
    return plan(*ctx_, spec_, y.head(ctx_->dimension()), seed);
  // A control plan starts from the whole measured unicycle state; a planar measurement (a
  // plant without heading) faces the goal.
  const double dx = ctx_->goal[0] - y[0], dy = ctx_->goal[1] - y[1];
  const double theta = y.size() > 2 ? y[2] : std::atan2(dy, dx);
  return planControl(*ctx_, spec_, UnicycleState(y[0], y[1], theta), seed).result;
}

Supervisor::Action PlanSupervisor::onEvent(double t, const Vec& /*x*/, const Vec& y, int q) {
  const int k = static_cast<int>(record_.plans.size());
  const Vec start = y.head(ctx_->dimension());
  PlanSummary s{t, start, planFrom(y, planSeed(trialSeed_, k)), false};
  const PlanResult& r = s.result;
  record_.planningTime += r.planningTime;
  record_.simplificationTime += r.simplificationTime;
  record_.timeCapHit = record_.timeCapHit || r.timeCapHit;
  next_ = spec_.replanPeriod > 0 ? t + spec_.replanPeriod : std::numeric_limits<double>::infinity();
  const bool exact = r.status == PlanStatus::kExact;
  if (k == 0) {
    record_.status = toString(r.status);
    record_.failure = r.failure;
    record_.pathLength = r.pathLength;
    record_.minClearance = r.minClearance;
    record_.startRepair = r.startRepair;
    record_.numStates = r.numStates;
    record_.seed = r.seed;
  } else {
    ++record_.replans;
    if (!exact) ++record_.failedReplans;
  }
  if (exact && k > 0 && ctx_->homotopy) {
    s.switched = !ctx_->homotopy->same(remainingPath(tracker_, start, q), r.path);
    if (s.switched) ++record_.homotopySwitches;
  }
  Action a;
  if (exact) {
    tracker_.setPath(TrackedPath(r.path));
    a.kind = Action::Kind::kSetMode;
    a.mode = 0;
  } else if (k == 0) {
    a.kind = Action::Kind::kStop;
    a.outcome = Outcome::kNoPlan;
  }
  record_.plans.push_back(std::move(s));
  return a;
}

}  // namespace hb
