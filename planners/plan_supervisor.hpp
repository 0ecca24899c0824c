// PlanSupervisor: plan-and-track as a sampled supervisor of the simulator, on a planar or a 3-D
// map (the PlanningContext's dimension n). Its first event, at t = 0, plans from the measured
// y(0) = x0 + e(0) (not from x0) and gives the path to the trial's PathTracker; with a
// replanning period T > 0 it plans again from y(kT) every T seconds and restarts the tracker on
// the new path (mode q = 0). No exact plan at t = 0 ends the trial as Outcome::kNoPlan; a failed
// replan keeps the current path. On a planar map each new plan is compared with the rest of the
// path it replaces (from y's projection on, see planners/homotopy.hpp): a change of homotopy
// class is a switch; a 3-D map has no homotopy classes, and its plans report no switches. Plan
// seeds: deriveSeed(trialSeed, 100 + k) for the k-th plan. The spec's family picks the planner:
// a geometric plan starts from y's position (its first n coordinates), a control plan
// (planners/ompl_control_planner.hpp, planar maps only) from the measured unicycle state
// (y[0], y[1], y[2]). runTrial (experiment/trial.cpp) runs a plan-and-track trial with it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/simulator.hpp"
#include "planners/ompl_planner.hpp"
#include "planners/path_tracker.hpp"

namespace hb {

struct PlanSummary {
  double time = 0.0;      // s, simulation time the plan was made at
  Vec start;              // the measured position it started from (size n)
  PlanResult result;      // path included
  bool switched = false;  // another homotopy class than the path it replaced
};

// The trial's plan record (contract: TrialResult.plan).
struct PlanRecord {
  std::string status = "none";      // of the first plan: exact | approximate | none
  std::string failure;              // why the first plan failed ("" when exact)
  double planningTime = 0.0;        // s, sum over all plans of the trial
  double simplificationTime = 0.0;  // s, sum over all plans
  double pathLength = 0.0;          // m, first plan
  double minClearance = 0.0;        // m, first plan (FCL, resolution / 10)
  double startRepair = 0.0;         // m, first plan: how far its measured start was moved
  int numStates = 0;                // first plan, after simplification
  int replans = 0;                  // plans after the first
  int failedReplans = 0;            // of those, without an exact solution
  int homotopySwitches = 0;         // 0 on 3-D maps
  bool timeCapHit = false;          // some plan (or simplification) stopped on its wall-clock cap
  std::uint64_t seed = 0;           // OMPL seed of the first plan
  std::vector<PlanSummary> plans;
};

class PlanSupervisor final : public Supervisor {
 public:
  PlanSupervisor(std::shared_ptr<const PlanningContext> context, PlannerSpec spec,
                 PathTracker& tracker, std::uint64_t trialSeed);
  double nextEventTime() const override { return next_; }
  Action onEvent(double t, const Vec& x, const Vec& y, int q) override;
  const PlanRecord& record() const { return record_; }

  static std::uint64_t planSeed(std::uint64_t trialSeed, int k);

 private:
  PlanResult planFrom(const Vec& y, std::uint64_t seed) const;
  std::shared_ptr<const PlanningContext> ctx_;
  PlannerSpec spec_;
  PathTracker& tracker_;
  std::uint64_t trialSeed_;
  double next_ = 0.0;
  PlanRecord record_;
};

// The rest of a tracked path from y on: y, its projection onto segment q, the points after it.
std::vector<Vec> remainingPath(const PathTracker& tracker, const Vec& y, int q);

}  // namespace hb
