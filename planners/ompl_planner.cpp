#include "planners/ompl_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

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
#include "planners/start_repair.hpp"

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

// The map's R^n; every default sampler it hands out gets the next seed of its sequence, in the
// (deterministic) order the single-threaded planner asks for them.
class SeededSpace final : public ob::RealVectorStateSpace {
 public:
  SeededSpace(unsigned dimension, std::uint64_t seed)
      : RealVectorStateSpace(dimension), seed_(seed) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SeededSampler>(this, deriveSeed(seed_, kSamplerStream + count_++));
  }

 private:
  std::uint64_t seed_;
  mutable std::atomic<std::uint64_t> count_{0};
};

Vec pointOf(const ob::State* s, unsigned n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  Vec p(n);
  for (unsigned i = 0; i < n; ++i) p[i] = r->values[i];
  return p;
}

void setPoint(ob::State* s, const Vec& p) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < p.size(); ++i) r->values[i] = p[i];
}

class FieldValidity final : public ob::StateValidityChecker {
 public:
  FieldValidity(const ob::SpaceInformationPtr& si, std::shared_ptr<const DistanceField> field,
                double margin)
      : StateValidityChecker(si),
        field_(std::move(field)),
        n_(si->getStateDimension()),
        margin_(margin) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && clearance(s) > 0.0;
  }
  double clearance(const ob::State* s) const override {
    return field_->clearance(pointOf(s, n_)).distance - margin_;
  }

 private:
  std::shared_ptr<const DistanceField> field_;
  unsigned n_;
  double margin_;
};

// The volume of the unit n-ball: V_n = V_{n-2} 2 pi / n from V_0 = 1, V_1 = 2.
double unitBallVolume(int n) {
  double v = n % 2 == 0 ? 1.0 : 2.0;
  for (int k = 2 + n % 2; k <= n; k += 2) v = v * (2 * M_PI) / k;
  return v;
}

// An orthonormal frame of R^n whose first axis is the unit vector u: in the plane u and its
// left normal; in R^3 u, v = u x e_k / |u x e_k| for the coordinate axis e_k least aligned with u,
// and u x v. (The maps are planar or 3-D; other dimensions are refused.)
std::vector<Vec> frameAlong(const Vec& u) {
  if (u.size() == 2) {
    Vec v(2);
    v << -u[1], u[0];
    return {u, v};
  }
  if (u.size() != 3)
    throw std::invalid_argument("informed sampling: no frame in " + std::to_string(u.size()) +
                                " dimensions");
  const Eigen::Vector3d a = u;
  Eigen::Index k = 0;
  a.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d v = a.cross(Eigen::Vector3d::Unit(k)).normalized();
  return {u, Vec(v), Vec(a.cross(v))};
}

// Direct sampling of the informed set of path length in R^n: the prolate hyperspheroid with
// foci start a and goal b and transverse diameter c (semi-axes c / 2 along b - a and
// sqrt(c^2 - |b - a|^2) / 2 across it; an ellipse in the plane), clipped to the bounds by
// rejection (OMPL's own PathLengthDirectInfSampler keeps its RNG private, so it cannot be
// seeded). A point of it is a uniform point of the unit ball, scaled by the semi-axes, turned
// into the frame along b - a and moved to the centre (a + b) / 2.
class SpheroidSampler final : public ob::InformedSampler {
 public:
  SpheroidSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int maxCalls, std::uint64_t seed)
      : InformedSampler(pdef, maxCalls), n_(space_->getDimension()) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
    a_ = pointOf(pdef->getStartState(0), n_);
    b_ = pointOf(pdef->getGoal()->as<ob::GoalState>()->getState(), n_);
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    lo_.resize(n_);
    hi_.resize(n_);
    for (unsigned i = 0; i < n_; ++i) {
      lo_[i] = bounds.low[i];
      hi_[i] = bounds.high[i];
    }
    d_ = (b_ - a_).norm();
    centre_ = 0.5 * (a_ + b_);
    axes_ = frameAlong(d_ > 0 ? Vec((b_ - a_) / d_) : Vec(Vec::Unit(n_, 0)));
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
    if (c.value() <= d_) return 0.0;
    const double bx = 0.5 * std::sqrt(c.value() * c.value() - d_ * d_);
    double v = unitBallVolume(static_cast<int>(n_)) * (0.5 * c.value());
    for (unsigned k = 1; k < n_; ++k) v *= bx;
    return std::min(box, v);
  }

 private:
  bool sample(ob::State* s, double cMin, double cMax) {
    for (unsigned int i = 0; i < numIters_; ++i) {
      Vec p;
      if (!std::isfinite(cMax)) {
        p = inBox();
      } else {
        if (cMax <= d_) return false;
        double r = 1.0;
        Vec w;
        inUnitBall(r, w);
        const double ax = 0.5 * cMax, bx = 0.5 * std::sqrt(cMax * cMax - d_ * d_);
        p = centre_;
        for (unsigned k = 0; k < n_; ++k) p += (k == 0 ? ax : bx) * r * w[k] * axes_[k];
      }
      if ((p.array() < lo_.array()).any() || (p.array() > hi_.array()).any()) continue;
      if ((p - a_).norm() + (p - b_).norm() < cMin) continue;
      setPoint(s, p);
      return true;
    }
    return false;
  }
  // The order of the draws is part of a plan's seed stream (change it and every informed plan
  // changes): the box point's y before its x in the plane, x, y, z in turn in R^3.
  Vec inBox() {
    Vec p(n_);
    if (n_ == 2) {
      p[1] = rng_.uniformReal(lo_[1], hi_[1]);
      p[0] = rng_.uniformReal(lo_[0], hi_[0]);
      return p;
    }
    for (unsigned k = 0; k < n_; ++k) p[k] = rng_.uniformReal(lo_[k], hi_[k]);
    return p;
  }
  // A uniform point r w of the unit ball: in the plane r = sqrt(U), w = (cos phi, sin phi) with
  // phi = 2 pi U'; in R^n, n >= 3, r = 1 and w uniform in the ball by rejection from the cube
  // [-1, 1]^n, its coordinates drawn last to first.
  void inUnitBall(double& r, Vec& w) {
    if (n_ == 2) {
      r = std::sqrt(rng_.uniform01());
      const double phi = 2 * M_PI * rng_.uniform01();
      w.resize(2);
      w << std::cos(phi), std::sin(phi);
      return;
    }
    r = 1.0;
    w.resize(n_);
    do {
      for (unsigned k = n_; k-- > 0;) w[k] = rng_.uniformReal(-1, 1);
    } while (w.squaredNorm() > 1.0);
  }
  unsigned n_;
  ompl::RNG rng_;
  Vec a_, b_, lo_, hi_, centre_;
  double d_ = 0.0;
  std::vector<Vec> axes_;
};

class SeededLengthObjective final : public ob::PathLengthOptimizationObjective {
 public:
  SeededLengthObjective(const ob::SpaceInformationPtr& si, std::uint64_t seed)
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

bool isValidPoint(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& p) {
  if (p.size() != ctx.dimension() || !p.allFinite()) return false;
  if ((p.array() < ctx.lo.array()).any() || (p.array() > ctx.hi.array()).any()) return false;
  return ctx.obstacles->clearance(p).distance > spec.clearanceMargin;
}

std::vector<Vec> interpolatePolyline(const std::vector<Vec>& in, double spacing) {
  std::vector<Vec> out;
  for (const Vec& p : in) {
    if (!out.empty() && (p - out.back()).norm() < 1e-9) continue;
    if (!out.empty()) {
      const Vec a = out.back();
      const int n = static_cast<int>(std::ceil((p - a).norm() / spacing));
      for (int k = 1; k < n; ++k) out.push_back(a + (p - a) * (static_cast<double>(k) / n));
    }
    out.push_back(p);
  }
  return out;
}

double polylineLength(const std::vector<Vec>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

double pathClearance(const DistanceField& field, const std::vector<Vec>& path, double step) {
  // The least clearance over the samples a + (b - a) k / n, k = 0..n, n = ceil(|b - a| / step),
  // of every segment, by branch and bound: clearance is 1-Lipschitz, so between samples i < j
  // with values c_i, c_j no sample is below (c_i + c_j - (j - i) h) / 2, and intervals whose
  // bound is not below the least value found are not searched. The result is the minimum over
  // all samples, at a fraction of the FCL queries (dense only near the minimum).
  auto at = [&](const Vec& p) { return field.clearance(p).distance; };
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> vertex(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) best = std::min(best, vertex[i] = at(path[i]));
  struct Interval {
    int i, j;
    double ci, cj;
  };
  std::vector<Interval> stack;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Vec& a = path[s];
    const Vec& b = path[s + 1];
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
  const auto n = static_cast<unsigned>(ctx.dimension());
  auto space = std::make_shared<SeededSpace>(n, seed);
  ob::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    bounds.setLow(i, ctx.lo[i]);
    bounds.setHigh(i, ctx.hi[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      std::make_shared<FieldValidity>(si, ctx.obstacles, spec.clearanceMargin));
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

OmplSetup makeOmplSetup(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& start,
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

PlanResult plan(const PlanningContext& ctx, const PlannerSpec& spec, const Vec& start,
                std::uint64_t seed) {
  validate(spec);
  if (spec.family != PlannerFamily::kGeometric)
    throw std::invalid_argument("--controller: planner '" + spec.name +
                                "' is of the control family (planControl plans it)");
  PlanResult r;
  r.seed = seed;
  const std::optional<Vec> from = repairedStart(ctx, spec, start);
  if (!from) {
    r.failure = "start_invalid";
    return r;
  }
  if (!isValidPoint(ctx, spec, ctx.goal)) {
    r.failure = "goal_invalid";
    return r;
  }
  r.startRepair = (*from - start).norm();
  const OmplSetup o = makeOmplSetup(ctx, spec, *from, seed);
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
  std::vector<Vec> points;
  if (r.startRepair > 0) points.push_back(start);  // the vehicle is where it was measured
  const unsigned n = o.si->getStateDimension();
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    points.push_back(pointOf(path.getState(i), n));
  const double spacing = spec.pathSpacing > 0 ? spec.pathSpacing : 0.01 * ctx.extent();
  r.path = interpolatePolyline(points, spacing);
  if (r.path.size() < 2) r.path.push_back(r.path.back());
  r.pathLength = polylineLength(r.path);
  r.minClearance = pathClearance(*ctx.obstacles, r.path, 0.1 * spec.resolution * ctx.extent());
  return r;
}

}  // namespace hb
