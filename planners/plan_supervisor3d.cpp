#include "planners/plan_supervisor3d.hpp"

#include <limits>

namespace hb {

PlanSupervisor3d::PlanSupervisor3d(std::shared_ptr<const PlanningContext3d> context,
                                   PlannerSpec spec, PathTracker3d& tracker,
                                   std::uint64_t trialSeed)
    : ctx_(std::move(context)), spec_(std::move(spec)), tracker_(tracker), trialSeed_(trialSeed) {}

Supervisor::Action PlanSupervisor3d::onEvent(double t, const Vec& /*x*/, const Vec& y, int /*q*/) {
  const int k = static_cast<int>(plans_.size());
  const Point3 start(y[0], y[1], y[2]);
  PlanSummary3d s{t, start, plan3d(*ctx_, spec_, start, PlanSupervisor::planSeed(trialSeed_, k))};
  const PlanResult3d& r = s.result;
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
    record_.numStates = r.numStates;
    record_.seed = r.seed;
  } else {
    ++record_.replans;
    if (!exact) ++record_.failedReplans;
  }
  Action a;
  if (exact) {
    tracker_.setPath(TrackedPath3d(r.path));
    a.kind = Action::Kind::kSetMode;
    a.mode = 0;
  } else if (k == 0) {
    a.kind = Action::Kind::kStop;
    a.outcome = Outcome::kNoPlan;
  }
  plans_.push_back(std::move(s));
  return a;
}

SimulationResult runPlanAndTrack3d(const std::shared_ptr<const PlanningContext3d>& context,
                                   const PlannerSpec& spec,
                                   const std::shared_ptr<const Plant>& plant, NoiseModel& noise,
                                   const Vec& x0, const std::vector<const TerminalSet*>& terminals,
                                   const SimulationOptions& options, std::uint64_t trialSeed,
                                   PlanRecord* record) {
  auto tracker = std::make_shared<PathTracker3d>(spec.tracker, TrackedPath3d({context->goal}));
  const ClosedLoop loop(plant, tracker);
  PlanSupervisor3d supervisor(context, spec, *tracker, trialSeed);
  SimulationResult r =
      Simulator(options).run(loop, noise, x0, 0, terminals, trialSeed, &supervisor);
  if (record) *record = supervisor.record();
  return r;
}

}  // namespace hb
