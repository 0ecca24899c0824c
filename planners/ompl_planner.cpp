#include "planners/ompl_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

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
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "core/rng.hpp"
#include "planners/plan_budget.hpp"

namespace hb {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

// Seed streams of one plan (deriveSeed(planSeed, stream)).
constexpr std::uint64_t kSamplerStream = 1000;  // + allocation index
constexpr std::uint64_t kPlannerStream = 1;
constexpr std::uint64_t kSimplifierStream = 2;
constexpr std::uint64_t kInformedStream = 3000;  // + allocation index

// Uniform sampling in the bounds with a seeded RNG.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

// The map's plane; every default sampler it hands out gets the next seed of its sequence, in the
// (deterministic) order the single-threaded planner asks for them.
class SeededPlane final : public ob::RealVectorStateSpace {
 public:
  explicit SeededPlane(std::uint64_t seed) : RealVectorStateSpace(2), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSampler>(this, deriveSeed(seed_, kSamplerStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

Point2 pointOf(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

void setPoint(ob::State* s, const Point2& p) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  r->values[0] = p.x();
  r->values[1] = p.y();
}

class FieldValidity final : public ob::StateValidityChecker {
 public:
  FieldValidity(const ob::SpaceInformationPtr& si, PlanningContext ctx, double margin)
      : StateValidityChecker(si), ctx_(std::move(ctx)), margin_(margin) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && clearance(s) > 0.0;
  }
  double clearance(const ob::State* s) const override {
    return ctx_.obstacles->clearance(pointOf(s)).distance - margin_;
  }

 private:
  PlanningContext ctx_;
  double margin_;
};

// Direct sampling of the informed set of path length in the plane: the ellipse with foci start
// and goal and major axis c, clipped to the bounds by rejection (OMPL's own
// PathLengthDirectInfSampler keeps its RNG private, so it cannot be seeded).
class EllipseSampler final : public ob::InformedSampler {
 public:
  EllipseSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int maxCalls, std::uint64_t seed)
      : InformedSampler(pdef, maxCalls) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
    a_ = pointOf(pdef->getStartState(0));
    b_ = pointOf(pdef->getGoal()->as<ob::GoalState>()->getState());
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    lo_ = Point2(bounds.low[0], bounds.low[1]);
    hi_ = Point2(bounds.high[0], bounds.high[1]);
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
    return std::min(box, M_PI * 0.25 * c.value() * std::sqrt(c.value() * c.value() - d * d));
  }

 private:
  bool sample(ob::State* s, double cMin, double cMax) {
    const double d = (b_ - a_).norm();
    for (unsigned int i = 0; i < numIters_; ++i) {
      Point2 p;
      if (!std::isfinite(cMax)) {
        p = Point2(rng_.uniformReal(lo_.x(), hi_.x()), rng_.uniformReal(lo_.y(), hi_.y()));
      } else {
        if (cMax <= d) return false;
        const double r = std::sqrt(rng_.uniform01()), phi = 2 * M_PI * rng_.uniform01();
        const double ax = 0.5 * cMax, bx = 0.5 * std::sqrt(cMax * cMax - d * d);
        const Point2 u = d > 0 ? Point2((b_ - a_) / d) : Point2(1, 0);
        const Point2 v(-u.y(), u.x());
        p = 0.5 * (a_ + b_) + ax * r * std::cos(phi) * u + bx * r * std::sin(phi) * v;
      }
      if ((p.array() < lo_.array()).any() || (p.array() > hi_.array()).any()) continue;
      if ((p - a_).norm() + (p - b_).norm() < cMin) continue;
      setPoint(s, p);
      return true;
    }
    return false;
  }
  ompl::RNG rng_;
  Point2 a_, b_, lo_, hi_;
};

class SeededLengthObjective final : public ob::PathLengthOptimizationObjective {
 public:
  SeededLengthObjective(const ob::SpaceInformationPtr& si, std::uint64_t seed)
      : PathLengthOptimizationObjective(si), seed_(seed) {}
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int maxCalls) const override {
    return std::make_shared<EllipseSampler>(pdef, maxCalls,
                                            deriveSeed(seed_, kInformedStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

// A planner whose protected RNG is seeded (kSeeded: planners that have one), optionally without
// progress properties: OMPL's Benchmark samples those from a second thread while the planner
// runs, which BIT* (whose vertex count walks a non-thread-safe GNAT) does not survive.
template <class P, bool kSeeded = true>
class Seeded final : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed, bool progress = true) : P(si) {
    if constexpr (kSeeded) this->rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
    if (!progress) this->plannerProgressProperties_.clear();
  }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, std::uint64_t seed)
      : PathSimplifier(si, goal) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

ob::OptimizationObjectivePtr makeObjective(const ob::SpaceInformationPtr& si,
                                           const std::string& name, std::uint64_t seed) {
  auto length = std::make_shared<SeededLengthObjective>(si, seed);
  if (name == "length") return length;
  // OMPL's "balanced" objective of its tutorial: length, weighted 10, and min clearance, 1.
  auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);
  multi->addObjective(length, 10.0);
  multi->addObjective(std::make_shared<ob::MaximizeMinClearanceObjective>(si), 1.0);
  return multi;
}

}  // namespace

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kNone:
      return "none";
  }
  return "none";
}

void quietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

PlanningContext makePlanningContext(const EnvironmentSpec& env,
                                    std::shared_ptr<const DistanceField> obstacles) {
  PlanningContext c;
  c.obstacles = std::move(obstacles);
  c.lo = env.boundsLo;
  c.hi = env.boundsHi;
  c.goal = env.target;
  for (const ObstacleSpec& o : env.obstacles) {
    if (o.kind != ObstacleKind::kPolygon) {
      c.obstaclePoints.push_back(o.center);
      continue;
    }
    // The centroid of a convex part lies inside the polygon.
    const auto& part = o.convexParts.empty() ? o.vertices : o.convexParts.front();
    Point2 m = Point2::Zero();
    for (const Point2& p : part) m += p;
    c.obstaclePoints.push_back(m / static_cast<double>(part.size()));
  }
  return c;
}

bool isValidPoint(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& p) {
  if ((p.array() < ctx.lo.array()).any() || (p.array() > ctx.hi.array()).any()) return false;
  return ctx.obstacles->clearance(p).distance > spec.clearanceMargin;
}

std::vector<Point2> interpolatePolyline(const std::vector<Point2>& in, double spacing) {
  std::vector<Point2> out;
  for (const Point2& p : in) {
    if (!out.empty() && (p - out.back()).norm() < 1e-9) continue;
    if (!out.empty()) {
      const Point2 a = out.back();
      const int n = static_cast<int>(std::ceil((p - a).norm() / spacing));
      for (int k = 1; k < n; ++k) out.push_back(a + (p - a) * (static_cast<double>(k) / n));
    }
    out.push_back(p);
  }
  return out;
}

double polylineLength(const std::vector<Point2>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

double pathClearance(const DistanceField& field, const std::vector<Point2>& path, double step) {
  // The least clearance over the samples a + (b - a) k / n, k = 0..n, n = ceil(|b - a| / step),
  // of every segment, by branch and bound: clearance is 1-Lipschitz, so between samples i < j
  // with values c_i, c_j no sample is below (c_i + c_j - (j - i) h) / 2, and intervals whose
  // bound is not below the least value found are not searched. The result is the minimum over
  // all samples, at a fraction of the FCL queries (dense only near the minimum).
  auto at = [&](const Point2& p) { return field.clearance(p).distance; };
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> vertex(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) best = std::min(best, vertex[i] = at(path[i]));
  struct Interval {
    int i, j;
    double ci, cj;
  };
  std::vector<Interval> stack;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Point2 a = path[s], b = path[s + 1];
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

ob::SpaceInformationPtr makeSpaceInformation(const PlanningContext& ctx, const PlannerSpec& spec,
                                             std::uint64_t seed) {
  auto space = std::make_shared<SeededPlane>(seed);
  ob::RealVectorBounds bounds(2);
  for (int i = 0; i < 2; ++i) {
    bounds.setLow(static_cast<unsigned>(i), ctx.lo[i]);
    bounds.setHigh(static_cast<unsigned>(i), ctx.hi[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FieldValidity>(si, ctx, spec.clearanceMargin));
  si->setStateValidityCheckingResolution(spec.resolution);
  si->setup();
  return si;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           std::uint64_t seed, bool progressProperties) {
  const std::uint64_t s = deriveSeed(seed, kPlannerStream);
  const bool pp = progressProperties;
  if (name == "RRTConnect") return std::make_shared<Seeded<og::RRTConnect>>(si, s, pp);
  if (name == "RRT") return std::make_shared<Seeded<og::RRT>>(si, s, pp);
  if (name == "RRTstar") return std::make_shared<Seeded<og::RRTstar>>(si, s, pp);
  if (name == "InformedRRTstar") return std::make_shared<Seeded<og::InformedRRTstar>>(si, s, pp);
  if (name == "PRM") return std::make_shared<Seeded<og::PRM>>(si, s, pp);
  if (name == "PRMstar") return std::make_shared<Seeded<og::PRMstar>>(si, s, pp);
  // No RNG member of their own (BIT*'s is private in its ImplicitGraph): samplers only.
  if (name == "LazyPRMstar") return std::make_shared<Seeded<og::LazyPRMstar, false>>(si, s, pp);
  if (name == "BITstar") return std::make_shared<Seeded<og::BITstar, false>>(si, s, pp);
  if (name == "FMT") return std::make_shared<Seeded<og::FMT, false>>(si, s, pp);
  std::string m = "--controller: unknown planner '";
  m += name;
  m += "' (known: ";
  m += plannerNameList();
  m += ")";
  throw std::invalid_argument(m);
}

OmplSetup makeOmplSetup(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& start,
                        std::uint64_t seed) {
  quietOmpl();
  OmplSetup o;
  o.si = makeSpaceInformation(ctx, spec, seed);
  o.pdef = std::make_shared<ob::ProblemDefinition>(o.si);
  ob::ScopedState<> s(o.si->getStateSpace()), g(o.si->getStateSpace());
  setPoint(s.get(), start);
  setPoint(g.get(), ctx.goal);
  o.pdef->setStartAndGoalStates(s, g, 1e-9 * ctx.extent());
  o.pdef->setOptimizationObjective(makeObjective(o.si, spec.objective, seed));
  o.planner = makePlanner(spec.name, o.si, seed);
  o.planner->setProblemDefinition(o.pdef);
  o.planner->setup();
  return o;
}

PlanResult plan(const PlanningContext& ctx, const PlannerSpec& spec, const Point2& start,
                std::uint64_t seed) {
  validate(spec);
  PlanResult r;
  r.seed = seed;
  if (!isValidPoint(ctx, spec, start)) {
    r.failure = "start_invalid";
    return r;
  }
  if (!isValidPoint(ctx, spec, ctx.goal)) {
    r.failure = "goal_invalid";
    return r;
  }
  const OmplSetup o = makeOmplSetup(ctx, spec, start, seed);
  const auto t0 = Clock::now();
  PlanBudget budget(spec.iterationBudget, spec.timeBudget);
  const ob::PlannerStatus status =
      o.planner->solve(ob::PlannerTerminationCondition([&budget] { return budget(); }));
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
  og::PathGeometric path = *o.pdef->getSolutionPath()->as<og::PathGeometric>();
  if (spec.simplify) {
    SeededSimplifier simplifier(o.si, o.pdef->getGoal(), deriveSeed(seed, kSimplifierStream));
    const auto s0 = Clock::now();
    PlanBudget cap(0, spec.timeBudget);
    simplifier.simplify(path, ob::PlannerTerminationCondition([&cap] { return cap(); }));
    r.simplificationTime = std::chrono::duration<double>(Clock::now() - s0).count();
    r.timeCapHit = r.timeCapHit || cap.capHit;
  }
  r.numStates = static_cast<int>(path.getStateCount());
  std::vector<Point2> points;
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    points.push_back(pointOf(path.getState(i)));
  const double spacing = spec.pathSpacing > 0 ? spec.pathSpacing : 0.01 * ctx.extent();
  r.path = interpolatePolyline(points, spacing);
  if (r.path.size() < 2) r.path.push_back(r.path.back());
  r.pathLength = polylineLength(r.path);
  r.minClearance = pathClearance(*ctx.obstacles, r.path, 0.1 * spec.resolution * ctx.extent());
  return r;
}

}  // namespace hb
