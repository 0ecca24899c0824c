// PlanSupervisor3d: plan-and-track in R^3 as a sampled supervisor of the simulator, the 3-D
// counterpart of planners/plan_supervisor.hpp: at t = 0 it plans (plan3d) from the measured
// y(0) and gives the path to the trial's PathTracker3d; with replanPeriod T > 0 it replans from
// y(kT) every T s and restarts the tracker (mode 0). No exact first plan ends the trial as
// Outcome::kNoPlan; a failed replan keeps the path. Plan seeds: PlanSupervisor::planSeed
// (deriveSeed(trialSeed, 100 + k)), as in 2-D. The record is the 2-D PlanRecord's scalars (its
// `plans` list, of planar summaries, stays empty; the 3-D plans are in plans3d()), and
// homotopySwitches is always 0: homotopy classes are counted in the plane only.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/closed_loop.hpp"
#include "core/noise_model.hpp"
#include "core/plant.hpp"
#include "core/simulator.hpp"
#include "planners/ompl_planner3d.hpp"
#include "planners/path_tracker3d.hpp"
#include "planners/plan_supervisor.hpp"  // PlanRecord

namespace hb {

struct PlanSummary3d {
  double time = 0.0;
  Point3 start = Point3::Zero();
  PlanResult3d result;
};

class PlanSupervisor3d final : public Supervisor {
 public:
  PlanSupervisor3d(std::shared_ptr<const PlanningContext3d> context, PlannerSpec spec,
                   PathTracker3d& tracker, std::uint64_t trialSeed);
  double nextEventTime() const override { return next_; }
  Action onEvent(double t, const Vec& x, const Vec& y, int q) override;
  const PlanRecord& record() const { return record_; }
  const std::vector<PlanSummary3d>& plans3d() const { return plans_; }

 private:
  std::shared_ptr<const PlanningContext3d> ctx_;
  PlannerSpec spec_;
  PathTracker3d& tracker_;
  std::uint64_t trialSeed_;
  double next_ = 0.0;
  PlanRecord record_;
  std::vector<PlanSummary3d> plans_;
};

// One plan-and-track trial in R^3 (what experiment/trial.cpp's runPlannerTrial does in 2-D): a
// fresh PathTracker3d with gains spec.tracker, driven by `plant` (a 3-D single integrator),
// supervised by a PlanSupervisor3d seeded with trialSeed, from the true state x0 in mode 0 under
// `noise`, stopped by `terminals`. The plan record goes to *record (if not null).
SimulationResult runPlanAndTrack3d(const std::shared_ptr<const PlanningContext3d>& context,
                                   const PlannerSpec& spec,
                                   const std::shared_ptr<const Plant>& plant, NoiseModel& noise,
                                   const Vec& x0, const std::vector<const TerminalSet*>& terminals,
                                   const SimulationOptions& options, std::uint64_t trialSeed,
                                   PlanRecord* record = nullptr);

}  // namespace hb
