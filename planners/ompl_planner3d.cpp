#include "planners/ompl_planner3d.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "core/rng.hpp"
#include "planners/plan_budget.hpp"

namespace hb {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

// The seed streams of planners/ompl_planner.cpp.
constexpr std::uint64_t kSamplerStream = 1000;
constexpr std::uint64_t kSimplifierStream = 2;
constexpr std::uint64_t kInformedStream = 3000;

class SeededSampler3d final : public ob::RealVectorStateSampler {
 public:
  SeededSampler3d(const ob::StateSpace* space, std::uint64_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

// R^3; every default sampler gets the next seed of its sequence.
class SeededSpace3d final : public ob::RealVectorStateSpace {
 public:
  explicit SeededSpace3d(std::uint64_t seed) : RealVectorStateSpace(3), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSampler3d>(this, deriveSeed(seed_, kSamplerStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

Point3 pointOf(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

void setPoint(ob::State* s, const Point3& p) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < 3; ++i) r->values[i] = p[i];
}

class FieldValidity3d final : public ob::StateValidityChecker {
 public:
  FieldValidity3d(const ob::SpaceInformationPtr& si, PlanningContext3d ctx, double margin)
      : StateValidityChecker(si), ctx_(std::move(ctx)), margin_(margin) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && clearance(s) > 0.0;
  }
  double clearance(const ob::State* s) const override {
    return ctx_.obstacles->clearance(pointOf(s)).distance - margin_;
  }

 private:
  PlanningContext3d ctx_;
  double margin_;
};

// Direct sampling of the informed set of path length in R^3: the prolate spheroid with foci
// start and goal and major axis c (semi-axes c/2, sqrt(c^2 - d^2)/2, twice), clipped to the
// bounds by rejection; a uniform point of the unit ball by rejection from the cube.
class SpheroidSampler final : public ob::InformedSampler {
 public:
  SpheroidSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int maxCalls, std::uint64_t seed)
      : InformedSampler(pdef, maxCalls) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
    a_ = pointOf(pdef->getStartState(0));
    b_ = pointOf(pdef->getGoal()->as<ob::GoalState>()->getState());
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    for (int i = 0; i < 3; ++i) {
      lo_[i] = bounds.low[static_cast<std::size_t>(i)];
      hi_[i] = bounds.high[static_cast<std::size_t>(i)];
    }
    const double d = (b_ - a_).norm();
    u_ = d > 0 ? Point3((b_ - a_) / d) : Point3::UnitX();
    Eigen::Index k = 0;
    u_.cwiseAbs().minCoeff(&k);
    v_ = u_.cross(Point3::Unit(k)).normalized();
    w_ = u_.cross(v_);
  }
  bool sampleUniform(ob::State* s, const ob::Cost& maxCost) override {
    return sample(s, 0.0, maxCost.value());
  }
  bool sampleUniform(ob::State* s, const ob::Cost& minCost, const ob::Cost& maxCost) override {
    return sample(s, minCost.value(), maxCost.value());
  }
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ob::Cost& c) const override {
    const double box = (hi_ - lo_).prod();
    if (!std::isfinite(c.value())) return box;
    const double d = (b_ - a_).norm();
    if (c.value() <= d) return 0.0;
    const double ax = 0.5 * c.value(), bx = 0.5 * std::sqrt(c.value() * c.value() - d * d);
    return std::min(box, 4.0 / 3.0 * M_PI * ax * bx * bx);
  }

 private:
  bool sample(ob::State* s, double cMin, double cMax) {
    const double d = (b_ - a_).norm();
    for (unsigned int i = 0; i < numIters_; ++i) {
      Point3 p;
      if (!std::isfinite(cMax)) {
        for (int k = 0; k < 3; ++k) p[k] = rng_.uniformReal(lo_[k], hi_[k]);
      } else {
        if (cMax <= d) return false;
        Point3 z;
        do {
          z = Point3(rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1));
        } while (z.squaredNorm() > 1.0);
        const double ax = 0.5 * cMax, bx = 0.5 * std::sqrt(cMax * cMax - d * d);
        p = 0.5 * (a_ + b_) + ax * z.x() * u_ + bx * z.y() * v_ + bx * z.z() * w_;
      }
      if ((p.array() < lo_.array()).any() || (p.array() > hi_.array()).any()) continue;
      if ((p - a_).norm() + (p - b_).norm() < cMin) continue;
      setPoint(s, p);
      return true;
    }
    return false;
  }
  ompl::RNG rng_;
  Point3 a_, b_, lo_, hi_, u_, v_, w_;
};

class SeededLengthObjective3d final : public ob::PathLengthOptimizationObjective {
 public:
  SeededLengthObjective3d(const ob::SpaceInformationPtr& si, std::uint64_t seed)
      : PathLengthOptimizationObjective(si), seed_(seed) {}
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int maxCalls) const override {
    return std::make_shared<SpheroidSampler>(pdef, maxCalls,
                                             deriveSeed(seed_, kInformedStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

class SeededSimplifier3d final : public og::PathSimplifier {
 public:
  SeededSimplifier3d(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, std::uint64_t seed)
      : PathSimplifier(si, goal) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

ob::OptimizationObjectivePtr makeObjective3d(const ob::SpaceInformationPtr& si,
                                             const std::string& name, std::uint64_t seed) {
  auto length = std::make_shared<SeededLengthObjective3d>(si, seed);
  if (name == "length") return length;
  auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);  // as in 2-D: 10 : 1
  multi->addObjective(length, 10.0);
  multi->addObjective(std::make_shared<ob::MaximizeMinClearanceObjective>(si), 1.0);
  return multi;
}

}  // namespace

PlanningContext3d makePlanningContext3d(const EnvironmentSpec3d& env,
                                        std::shared_ptr<const DistanceField> obstacles) {
  PlanningContext3d c;
  c.obstacles = std::move(obstacles);
  c.lo = env.boundsLo;
  c.hi = env.boundsHi;
  c.goal = env.target;
  return c;
}

bool isValidPoint3d(const PlanningContext3d& ctx, const PlannerSpec& spec, const Point3& p) {
  if (!p.allFinite()) return false;
  if ((p.array() < ctx.lo.array()).any() || (p.array() > ctx.hi.array()).any()) return false;
  return ctx.obstacles->clearance(p).distance > spec.clearanceMargin;
}

std::vector<Point3> interpolatePolyline3d(const std::vector<Point3>& in, double spacing) {
  std::vector<Point3> out;
  for (const Point3& p : in) {
    if (!out.empty() && (p - out.back()).norm() < 1e-9) continue;
    if (!out.empty()) {
      const Point3 a = out.back();
      const int n = static_cast<int>(std::ceil((p - a).norm() / spacing));
      for (int k = 1; k < n; ++k) out.push_back(a + (p - a) * (static_cast<double>(k) / n));
    }
    out.push_back(p);
  }
  return out;
}

double polylineLength3d(const std::vector<Point3>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

double pathClearance(const DistanceField& field, const std::vector<Point3>& path, double step) {
  // Branch and bound on the 1-Lipschitz clearance, as pathClearance in 2-D: the minimum over
  // all samples, dense only near it.
  auto at = [&](const Point3& p) { return field.clearance(p).distance; };
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> vertex(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) best = std::min(best, vertex[i] = at(path[i]));
  struct Interval {
    int i, j;
    double ci, cj;
  };
  std::vector<Interval> stack;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Point3 a = path[s], b = path[s + 1];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    const double h = len / n;
    stack.assign(1, Interval{0, n, vertex[s], vertex[s + 1]});
    while (!stack.empty()) {
      const Interval v = stack.back();
      stack.pop_back();
      if (v.j - v.i <= 1 || 0.5 * (v.ci + v.cj - (v.j - v.i) * h) >= best) continue;
      const int m = v.i + (v.j - v.i) / 2;
      const double cm = at(a + (b - a) * (static_cast<double>(m) / n));
      best = std::min(best, cm);
      stack.push_back({m, v.j, cm, v.cj});
      stack.push_back({v.i, m, v.ci, cm});
    }
  }
  return best;
}

ob::SpaceInformationPtr makeSpaceInformation3d(const PlanningContext3d& ctx,
                                               const PlannerSpec& spec, std::uint64_t seed) {
  auto space = std::make_shared<SeededSpace3d>(seed);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(static_cast<unsigned>(i), ctx.lo[i]);
    bounds.setHigh(static_cast<unsigned>(i), ctx.hi[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FieldValidity3d>(si, ctx, spec.clearanceMargin));
  si->setStateValidityCheckingResolution(spec.resolution);
  si->setup();
  return si;
}

PlanResult3d plan3d(const PlanningContext3d& ctx, const PlannerSpec& spec, const Point3& start,
                    std::uint64_t seed) {
  validate(spec);
  if (spec.family != PlannerFamily::kGeometric)
    throw std::invalid_argument("--controller: control planners have no 3-D form");
  PlanResult3d r;
  r.seed = seed;
  if (!isValidPoint3d(ctx, spec, start)) {
    r.failure = "start_invalid";
    return r;
  }
  if (!isValidPoint3d(ctx, spec, ctx.goal)) {
    r.failure = "goal_invalid";
    return r;
  }
  quietOmpl();
  const ob::SpaceInformationPtr si = makeSpaceInformation3d(ctx, spec, seed);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
  setPoint(s.get(), start);
  setPoint(g.get(), ctx.goal);
  pdef->setStartAndGoalStates(s, g, 1e-9 * ctx.extent());
  pdef->setOptimizationObjective(makeObjective3d(si, spec.objective, seed));
  const ob::PlannerPtr planner = makePlanner(spec.name, si, seed);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto t0 = Clock::now();
  PlanBudget budget(spec.iterationBudget, spec.timeBudget);
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([&budget] { return budget(); }));
  r.planningTime = std::chrono::duration<double>(Clock::now() - t0).count();
  r.timeCapHit = budget.capHit;
  if (status == ob::PlannerStatus::EXACT_SOLUTION)
    r.status = PlanStatus::kExact;
  else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    r.status = PlanStatus::kApproximate;
  if (r.status != PlanStatus::kExact) {
    r.failure = r.status == PlanStatus::kApproximate ? "approximate" : "no_solution";
    return r;
  }
  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  if (spec.simplify) {
    SeededSimplifier3d simplifier(si, pdef->getGoal(), deriveSeed(seed, kSimplifierStream));
    const auto s0 = Clock::now();
    PlanBudget cap(0, spec.timeBudget);
    simplifier.simplify(path, ob::PlannerTerminationCondition([&cap] { return cap(); }));
    r.simplificationTime = std::chrono::duration<double>(Clock::now() - s0).count();
    r.timeCapHit = r.timeCapHit || cap.capHit;
  }
  r.numStates = static_cast<int>(path.getStateCount());
  std::vector<Point3> points;
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    points.push_back(pointOf(path.getState(i)));
  const double spacing = spec.pathSpacing > 0 ? spec.pathSpacing : 0.01 * ctx.extent();
  r.path = interpolatePolyline3d(points, spacing);
  if (r.path.size() < 2) r.path.push_back(r.path.back());
  r.pathLength = polylineLength3d(r.path);
  r.minClearance = pathClearance(*ctx.obstacles, r.path, 0.1 * spec.resolution * ctx.extent());
  return r;
}

}  // namespace hb
