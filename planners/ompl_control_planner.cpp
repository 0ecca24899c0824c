#include "planners/ompl_control_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "core/rng.hpp"
#include "planners/plan_budget.hpp"
#include "planners/start_repair.hpp"

namespace hb {
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

using Clock = std::chrono::steady_clock;
using SE2 = ob::SE2StateSpace::StateType;

// Seed streams of one control plan (deriveSeed(planSeed, stream)).
constexpr std::uint64_t kPlannerStream = 1;
constexpr std::uint64_t kGoalStream = 4;
constexpr std::uint64_t kStateSamplerStream = 1000;    // + allocation index
constexpr std::uint64_t kControlSamplerStream = 2000;  // + allocation index

// Longest control (steps) at the finest resolutions: bounds the work of one planner iteration.
constexpr unsigned kMaxControlSteps = 1000;
// The default goal region's radius as a fraction of the extent (0.1 m on paper_ex52).
constexpr double kGoalFraction = 0.02;
// A control spans at most this fraction of the map's extent at full speed.
constexpr double kControlReach = 0.05;
// KPIECE1 extends from its queue of motions closest to the goal this often (OMPL's default,
// 0.05, left 1 in 3 plans from paper_ex52's starts approximate at 30000 iterations; see
// planners/README.md).
constexpr double kKpieceGoalBias = 0.5;
// SST's selection and pruning radii as fractions of the extent (OMPL's defaults, 0.2 and 0.1,
// on a 5 m map such as paper_ex52).
constexpr double kSstSelection = 0.04, kSstPruning = 0.02;

std::uint_fast32_t seed32(std::uint64_t s) {
  return static_cast<std::uint_fast32_t>(s);
}

// To [-pi, pi) (SO(2)'s bounds in OMPL).
double wrapAngle(double a) {
  const double w = std::remainder(a, 2 * M_PI);
  return w >= M_PI ? w - 2 * M_PI : w;
}

UnicycleState stateOf(const ob::State* s) {
  const auto* q = s->as<SE2>();
  return {q->getX(), q->getY(), q->getYaw()};
}

void setState(ob::State* s, const UnicycleState& u) {
  auto* q = s->as<SE2>();
  q->setXY(u[0], u[1]);
  q->setYaw(wrapAngle(u[2]));
}

// Uniform states in the map's bounds (any heading), from a seeded RNG.
class SeededSE2Sampler final : public ob::StateSampler {
 public:
  SeededSE2Sampler(const ob::SE2StateSpace* space, std::uint64_t seed)
      : StateSampler(space), bounds_(space->getBounds()) {
    rng_.setLocalSeed(seed32(seed));
  }
  void sampleUniform(ob::State* s) override {
    setState(s, {rng_.uniformReal(bounds_.low[0], bounds_.high[0]),
                 rng_.uniformReal(bounds_.low[1], bounds_.high[1]), rng_.uniformReal(-M_PI, M_PI)});
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double d) override {
    const UnicycleState n = stateOf(near);
    setState(s, clamped({n[0] + rng_.uniformReal(-d, d), n[1] + rng_.uniformReal(-d, d),
                         n[2] + rng_.uniformReal(-d, d)}));
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    const UnicycleState m = stateOf(mean);
    setState(s,
             clamped({rng_.gaussian(m[0], sd), rng_.gaussian(m[1], sd), rng_.gaussian(m[2], sd)}));
  }

 private:
  UnicycleState clamped(UnicycleState u) const {
    for (int i = 0; i < 2; ++i) u[i] = std::clamp(u[i], bounds_.low[i], bounds_.high[i]);
    return u;
  }
  ob::RealVectorBounds bounds_;
};

// SE2 whose default samplers get the next seed of the plan's sequence, in the (deterministic)
// order the single-threaded planner allocates them.
class SeededSE2 final : public ob::SE2StateSpace {
 public:
  explicit SeededSE2(std::uint64_t seed) : seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSE2Sampler>(this,
                                              deriveSeed(seed_, kStateSamplerStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

class SeededControlSampler final : public oc::RealVectorControlUniformSampler {
 public:
  SeededControlSampler(const oc::ControlSpace* space, std::uint64_t seed)
      : RealVectorControlUniformSampler(space) {
    rng_.setLocalSeed(seed32(seed));
  }
};

// (v, omega) in the unicycle's bounds; its samplers (also those inside OMPL's directed control
// sampler, which draws the control durations) are seeded like the state samplers.
class SeededControlSpace final : public oc::RealVectorControlSpace {
 public:
  SeededControlSpace(const ob::StateSpacePtr& states, const UnicycleBounds& b, std::uint64_t seed)
      : RealVectorControlSpace(states, 2), seed_(seed) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, b.minSpeed);
    bounds.setHigh(0, b.maxSpeed);
    bounds.setLow(1, -b.maxTurnRate);
    bounds.setHigh(1, b.maxTurnRate);
    setBounds(bounds);
  }
  oc::ControlSamplerPtr allocDefaultControlSampler() const override {
    return std::make_shared<SeededControlSampler>(
        this, deriveSeed(seed_, kControlSamplerStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

// The exact unicycle flow for one propagation step (theta wrapped for the SO(2) component).
class UnicyclePropagator final : public oc::StatePropagator {
 public:
  explicit UnicyclePropagator(const oc::SpaceInformationPtr& si) : StatePropagator(si) {}
  void propagate(const ob::State* s, const oc::Control* c, double t,
                 ob::State* out) const override {
    const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    setState(out, unicycleArc(stateOf(s), u[0], u[1], t));
  }
};

// Inside the map's bounds with FCL clearance > margin (the geometric family's validity).
class SE2Validity final : public ob::StateValidityChecker {
 public:
  SE2Validity(const ob::SpaceInformationPtr& si, std::shared_ptr<const DistanceField> field,
              double margin)
      : StateValidityChecker(si), field_(std::move(field)), margin_(margin) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && clearance(s) > 0.0;
  }
  double clearance(const ob::State* s) const override {
    const auto* q = s->as<SE2>();
    return field_->clearance(Point2(q->getX(), q->getY())).distance - margin_;
  }

 private:
  std::shared_ptr<const DistanceField> field_;
  double margin_;
};

// The goal ball in the plane, any heading; goal samples (for the planners' goal bias) are the
// goal position with a seeded random heading.
class GoalBall final : public ob::GoalSampleableRegion {
 public:
  GoalBall(const ob::SpaceInformationPtr& si, const Vec& goal, double radius, std::uint64_t seed)
      : GoalSampleableRegion(si), goal_(goal) {
    setThreshold(radius);
    rng_.setLocalSeed(seed32(seed));
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* q = s->as<SE2>();
    return (Point2(q->getX(), q->getY()) - goal_).norm();
  }
  void sampleGoal(ob::State* s) const override {
    setState(s, {goal_.x(), goal_.y(), rng_.uniformReal(-M_PI, M_PI)});
  }
  unsigned int maxSampleCount() const override { return UINT_MAX; }

 private:
  Point2 goal_;
  mutable ompl::RNG rng_;
};

// A control planner with its protected RNG seeded.
template <class P>
class Seeded final : public P {
 public:
  Seeded(const oc::SpaceInformationPtr& si, std::uint64_t seed) : P(si) {
    this->rng_.setLocalSeed(seed32(seed));
  }
};

ob::PlannerPtr makeControlPlanner(const std::string& name, const oc::SpaceInformationPtr& si,
                                  double extent, std::uint64_t seed) {
  const std::uint64_t s = deriveSeed(seed, kPlannerStream);
  if (name == "RRT") return std::make_shared<Seeded<oc::RRT>>(si, s);
  if (name == "KPIECE1") {
    auto k = std::make_shared<Seeded<oc::KPIECE1>>(si, s);
    k->setGoalBias(kKpieceGoalBias);
    return k;
  }
  if (name == "SST") {
    auto sst = std::make_shared<Seeded<oc::SST>>(si, s);
    sst->setSelectionRadius(kSstSelection * extent);
    sst->setPruningRadius(kSstPruning * extent);
    return sst;
  }
  throw std::invalid_argument("--controller: unknown control planner '" + name +
                              "' (known: " + plannerNameList(PlannerFamily::kControl) + ")");
}

oc::SpaceInformationPtr makeControlSpaceInformation(const PlanningContext& ctx,
                                                    const PlannerSpec& spec, std::uint64_t seed) {
  auto states = std::make_shared<SeededSE2>(seed);
  ob::RealVectorBounds bounds(2);
  for (unsigned i = 0; i < 2; ++i) {
    bounds.setLow(i, ctx.lo[static_cast<int>(i)]);
    bounds.setHigh(i, ctx.hi[static_cast<int>(i)]);
  }
  states->setBounds(bounds);
  auto controls = std::make_shared<SeededControlSpace>(states, spec.unicycle, seed);
  auto si = std::make_shared<oc::SpaceInformation>(states, controls);
  si->setStateValidityChecker(
      std::make_shared<SE2Validity>(si, ctx.obstacles, spec.clearanceMargin));
  si->setStatePropagator(std::make_shared<UnicyclePropagator>(si));
  si->setPropagationStepSize(propagationStep(ctx, spec));
  si->setMinMaxControlDuration(1, maxControlSteps(spec));
  si->setup();
  return si;
}

// The planned trajectory, its controls and durations, from OMPL's solution path.
void readSolution(oc::PathControl path, ControlPlanResult& r) {
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const double* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
    r.controls.emplace_back(u[0], u[1]);
    r.steps.push_back(static_cast<int>(std::lround(path.getControlDuration(i) / r.step)));
  }
  r.result.numStates = static_cast<int>(path.getStateCount());
  path.interpolate();  // every propagation step, as the planner checked them
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    r.states.push_back(stateOf(path.getState(i)));
}

// The tracked path: the trajectory's positions, then the goal itself where the straight segment
// to it is clear (the goal ball is the planner's; the tracker's rest point is the goal, as in
// the geometric family; else the path ends in the ball), interpolated to the path spacing. A
// repaired start's measured position comes first.
void trackedPath(const PlanningContext& ctx, const PlannerSpec& spec, const Vec* measured,
                 ControlPlanResult& r) {
  std::vector<Vec> points;
  if (measured) points.push_back(*measured);
  for (const UnicycleState& s : r.states) points.emplace_back(s.head<2>());
  const double step = 0.1 * spec.resolution * ctx.extent();
  if (pathClearance(*ctx.obstacles, {points.back(), ctx.goal}, step) > spec.clearanceMargin)
    points.push_back(ctx.goal);
  const double spacing = spec.pathSpacing > 0 ? spec.pathSpacing : 0.01 * ctx.extent();
  r.result.path = interpolatePolyline(points, spacing);
  if (r.result.path.size() < 2) r.result.path.push_back(r.result.path.back());
  r.result.pathLength = polylineLength(r.result.path);
  r.result.minClearance = pathClearance(*ctx.obstacles, r.result.path, step);
}

}  // namespace

UnicycleState unicycleArc(const UnicycleState& s, double v, double omega, double t) {
  // Chord form: the displacement is v t sinc(omega t / 2) along theta + omega t / 2, exact for
  // every omega and without the 1 / omega of the centre-of-turn form (sinc by its series near 0).
  const double half = 0.5 * omega * t;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = v * t * sinc, mid = s[2] + half;
  return {s[0] + chord * std::cos(mid), s[1] + chord * std::sin(mid), s[2] + omega * t};
}

double propagationStep(const PlanningContext& ctx, const PlannerSpec& spec) {
  return spec.resolution * ctx.extent() / spec.unicycle.maxSpeed;
}

unsigned maxControlSteps(const PlannerSpec& spec) {
  const double n = std::ceil(kControlReach / spec.resolution);
  return static_cast<unsigned>(std::clamp(n, 1.0, static_cast<double>(kMaxControlSteps)));
}

double goalTolerance(const PlanningContext& ctx, const PlannerSpec& spec) {
  return spec.goalTolerance > 0 ? spec.goalTolerance : kGoalFraction * ctx.extent();
}

ControlPlanResult planControl(const PlanningContext& ctx, const PlannerSpec& spec,
                              const UnicycleState& start, std::uint64_t seed) {
  if (spec.family != PlannerFamily::kControl)
    throw std::invalid_argument("--controller: planner '" + spec.name +
                                "' is not of the control family");
  if (ctx.dimension() != 2)
    throw std::invalid_argument("--controller: control planners have no 3-D form");
  validate(spec);
  quietOmpl();
  ControlPlanResult r;
  r.result.seed = seed;
  const Vec measured = start.head<2>();
  const std::optional<Vec> from = repairedStart(ctx, spec, measured);
  if (!from) {
    r.result.failure = "start_invalid";
    return r;
  }
  if (!isValidPoint(ctx, spec, ctx.goal)) {
    r.result.failure = "goal_invalid";
    return r;
  }
  const oc::SpaceInformationPtr si = makeControlSpaceInformation(ctx, spec, seed);
  r.step = si->getPropagationStepSize();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  r.result.startRepair = (*from - measured).norm();
  ob::ScopedState<> s(si->getStateSpace());
  setState(s.get(), UnicycleState((*from)[0], (*from)[1], start[2]));
  pdef->addStartState(s);
  pdef->setGoal(std::make_shared<GoalBall>(si, ctx.goal, goalTolerance(ctx, spec),
                                           deriveSeed(seed, kGoalStream)));
  const ob::PlannerPtr planner = makeControlPlanner(spec.name, si, ctx.extent(), seed);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto t0 = Clock::now();
  PlanBudget budget(spec.iterationBudget, spec.timeBudget);
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([&budget] { return budget(); }));
  r.result.planningTime = std::chrono::duration<double>(Clock::now() - t0).count();
  r.result.timeCapHit = budget.capHit;
  if (status == ob::PlannerStatus::EXACT_SOLUTION)
    r.result.status = PlanStatus::kExact;
  else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    r.result.status = PlanStatus::kApproximate;
  if (r.result.status != PlanStatus::kExact) {
    r.result.failure = r.result.status == PlanStatus::kApproximate ? "approximate" : "no_solution";
    return r;
  }
  readSolution(*pdef->getSolutionPath()->as<oc::PathControl>(), r);
  trackedPath(ctx, spec, r.result.startRepair > 0 ? &measured : nullptr, r);
  return r;
}

}  // namespace hb
