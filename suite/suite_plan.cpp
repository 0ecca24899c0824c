// Expansion of a suite into trial groups (see suite_plan.hpp).
#include "suite/suite_plan.hpp"

#include "experiment/noise_registry.hpp"
#include "plants/plant_registry.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "contenders/contender_registry.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/trial.hpp"

namespace hb {

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

namespace {

bool applies(const std::vector<std::string>& only, const std::string& env) {
  return only.empty() || std::find(only.begin(), only.end(), env) != only.end();
}

Vec vec2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

[[noreturn]] void failAt(const SuiteSpec& s, int line, const std::string& field,
                         const std::string& reason) {
  throw FileError(s.file, line, field, reason);
}

// A start is usable when it is in free space with `clearance` to spare and outside the goal.
struct StartFilter {
  const Problem* problem;
  double clearance;
  double goalRadius;
  bool operator()(const Vec& x) const {
    if (!problem->environment.region.contains(x)) return false;
    // The hazards are the body's: checked at the start state whose decision point is x.
    const Vec x0 = problem->startState(x);
    if (!problem->hazards.empty() && problem->hazards[0]->value(x0) <= clearance) return false;
    // The decision point too, in the contender's map (obstacles inflated by the look-ahead l:
    // the body's clearance at x less l).
    const double l = problem->realiser ? problem->realiser->inflation() : 0.0;
    if (l > 0 && !problem->hazards.empty() && problem->hazards[0]->value(x) - l <= clearance)
      return false;
    for (std::size_t i = 1; i < problem->hazards.size(); ++i)  // e.g. outside a workspace disk
      if (problem->hazards[i]->value(x0) <= 0) return false;
    for (const Vec& t : problem->environment.targets)
      if ((x - t).norm() <= goalRadius) return false;
    return true;
  }
};

std::vector<NamedPoint> boundaryStarts(const Problem& p, const SuiteStartSet& s) {
  // Example 5.1 has no saddle: its decision boundary is the line M = {x1 = 0}; start on it and
  // across it, at three heights.
  std::vector<NamedPoint> out;
  if (!p.boundary) return out;
  for (int i = 0; i < 3; ++i) {
    const Vec m = vec2(0.0, 0.5 * i);
    const std::string base = "m" + std::to_string(i);
    out.push_back({base, m});
    const Vec n = p.boundary->normal(m);
    for (int k = -s.count; k <= s.count; ++k)
      if (k != 0) out.push_back({base + "_u" + std::to_string(k), m + s.radius * k / s.count * n});
  }
  return out;
}

// A 3-D map's grid: nx x ny x nz cell centres (nz = ny unless given), named g<i>_<j>_<k>.
std::vector<NamedPoint> gridStarts3d(const Problem& p, const SuiteStartSet& s,
                                     const StartFilter& ok) {
  std::vector<NamedPoint> out;
  const Vec& lo = p.environment.region.lo;
  const Vec& hi = p.environment.region.hi;
  const std::array<int, 3> n{s.size[0], s.size[1], s.size[2] > 0 ? s.size[2] : s.size[1]};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::array<int, 3> idx{i, j, k};
        Vec x(3);
        for (int a = 0; a < 3; ++a)
          x[a] = lo[a] + s.margin + (idx[a] + 0.5) / n[a] * (hi[a] - lo[a] - 2 * s.margin);
        if (ok(x))
          out.push_back(
              {"g" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k), x});
      }
  return out;
}

std::vector<NamedPoint> gridStarts(const Problem& p, const SuiteStartSet& s,
                                   const StartFilter& ok) {
  if (p.environment.region.lo.size() == 3) return gridStarts3d(p, s, ok);
  std::vector<NamedPoint> out;
  const Vec& lo = p.environment.region.lo;
  const Vec& hi = p.environment.region.hi;
  for (int j = 0; j < s.size[1]; ++j)
    for (int i = 0; i < s.size[0]; ++i) {
      const double fx = (i + 0.5) / s.size[0], fy = (j + 0.5) / s.size[1];
      const Vec x = vec2(lo[0] + s.margin + fx * (hi[0] - lo[0] - 2 * s.margin),
                         lo[1] + s.margin + fy * (hi[1] - lo[1] - 2 * s.margin));
      if (ok(x)) out.push_back({"g" + std::to_string(i) + "_" + std::to_string(j), x});
    }
  return out;
}

std::vector<NamedPoint> randomStarts(const SuiteSpec& spec, const SuiteEnvironment& env,
                                     const Problem& p, const SuiteStartSet& s,
                                     const StartFilter& ok) {
  Rng rng(deriveSeed(spec.seed, fnv1a64(env.name + "|" + s.name)));
  std::vector<NamedPoint> out;
  const Vec& lo = p.environment.region.lo;
  const Vec& hi = p.environment.region.hi;
  // At most 50 draws per wanted point (plus 1000): a free space that accepts fewer than ~2 % of
  // the box's points cannot give the set honestly, and is refused rather than drawn for
  // minutes (64-bit: count may be up to limits::kMaxRandomStartsPerSet).
  const long long maxTries = 50LL * s.count + 1000;
  long long tries = 0;
  for (; tries < maxTries && static_cast<int>(out.size()) < s.count; ++tries) {
    // One draw per coordinate, in order (sequenced statements: the 2-D sets stay as they were).
    Vec x(lo.size());
    for (Eigen::Index c = 0; c < lo.size(); ++c) x[c] = rng.uniform(lo[c], hi[c]);
    if (ok(x)) out.push_back({"r" + std::to_string(out.size()), x});
  }
  if (static_cast<int>(out.size()) < s.count)
    failAt(spec, s.line, "start_sets." + s.name + ".count",
           "drew only " + std::to_string(out.size()) + " of " + std::to_string(s.count) +
               " free starts on '" + env.name + "' in " + std::to_string(tries) +
               " draws (too little free space outside the goal ball)");
  return out;
}

std::vector<NamedPoint> namedStarts(const SuiteSpec& spec, const SuiteEnvironmentData& env,
                                    const SuiteStartSet& s) {
  std::vector<NamedPoint> out;
  if (!env.map) return out;
  for (const NamedStart& n : env.map->starts)
    if (s.names.empty() || std::count(s.names.begin(), s.names.end(), n.name))
      out.push_back({n.name, n.position});
  for (const std::string& want : s.names)
    if (std::none_of(out.begin(), out.end(), [&](const NamedPoint& p) { return p.name == want; }))
      failAt(spec, s.line, "start_sets." + s.name,
             "map '" + env.spec->name + "' has no start named '" + want + "'");
  return out;
}

// The contenders of one environment that apply, with their problems, in suite order.
using BuiltContenders =
    std::vector<std::pair<const SuiteContender*, std::shared_ptr<const Problem>>>;

// The first `limit` (0: all) of `saddles`.
std::vector<Problem::SaddleBoundary> firstSaddles(std::vector<Problem::SaddleBoundary> saddles,
                                                  int limit) {
  if (limit > 0 && saddles.size() > static_cast<std::size_t>(limit))
    saddles.resize(static_cast<std::size_t>(limit));
  return saddles;
}

// Whether the vehicle's body may start at workspace point z (no terminal hazard holds there).
bool bodyFree(const Problem& p, const Vec& z) {
  const Vec x0 = p.startState(z);
  for (const auto& h : p.hazards)
    if (h->value(x0) <= 0) return false;
  return true;
}

// A saddle start set is shared by every contender of the environment: the starts of the map's
// single-barrier V saddles (named saddle<i>...), then those of each contender's own attacked
// saddles that are not among the saddles so far (saddle<i>...@<contender>). Every contender thus
// starts where any of them can be held (Theorem 2.6 holds each at its own saddles), so no
// contender is spared its own hard starts or measured only on another's.
std::vector<NamedPoint> sharedSaddleStarts(const SuiteStartSet& s, const Problem& p,
                                           const BuiltContenders& built) {
  const auto saddles = firstSaddles(p.saddles, s.saddles);
  std::vector<NamedPoint> all = saddleStarts(saddles, s.radius, s.count);
  std::vector<Vec> seen;
  for (const auto& b : saddles) seen.push_back(b.saddle);
  const auto isNew = [&seen](const Vec& x) {
    for (const Vec& y : seen)
      if ((x - y).norm() <= 1e-6 * std::max(1.0, y.norm())) return false;
    return true;
  };
  for (const auto& [c, problem] : built) {
    std::vector<Problem::SaddleBoundary> own;
    for (const auto& b : firstSaddles(problem->attackSaddles, s.saddles))
      if (isNew(b.saddle)) own.push_back(b), seen.push_back(b.saddle);
    for (const NamedPoint& x : saddleStarts(own, s.radius, s.count, "@" + c->name))
      if (bodyFree(p, x.x)) all.push_back(x);
  }
  return all;
}

std::vector<NamedPoint> startsFor(const SuiteSpec& spec, const SuiteEnvironmentData& env,
                                  const Problem& p, const SuiteStartSet& s, double clearance,
                                  const BuiltContenders& built) {
  const StartFilter ok{&p, clearance, spec.goalRadius};
  switch (s.kind) {
    case StartSetKind::kNamed:
      return namedStarts(spec, env, s);
    case StartSetKind::kPoints: {
      std::vector<NamedPoint> out;
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (s.points[i].size() != env.dimension())
          failAt(spec, s.line, "start_sets." + s.name + ".points[" + std::to_string(i) + "]",
                 "has " + std::to_string(s.points[i].size()) + " coordinates; map '" +
                     env.spec->name + "' is " + std::to_string(env.dimension()) + "-D");
        out.push_back({"p" + std::to_string(i), s.points[i]});
      }
      return out;
    }
    case StartSetKind::kSaddle:
      if (!env.map) return boundaryStarts(p, s);  // a paper example: points on its M
      return sharedSaddleStarts(s, p, built);
    case StartSetKind::kGrid:
      return gridStarts(p, s, ok);
    case StartSetKind::kRandom:
      return randomStarts(spec, *env.spec, p, s, ok);
  }
  return {};
}

// Grid and random starts keep clear of obstacles by more than any contender's margin (a
// planner's validity margin), so that every contender can start from every point of a shared
// start set.
double startClearance(const SuiteSpec& spec) {
  double c = 0.0;
  for (const SuiteContender& k : spec.contenders) {
    const ContenderType& type = ContenderRegistry::global().get(k.controller.kind);
    c = std::max(c, type.startClearance(Parameters(type.parameters(), k.controller.params)));
  }
  return c + 0.01;
}

// The vehicle of an environment's cells: the entry's, else the suite's, else the map's own
// (nullopt: makeMapProblem takes the map's), else unbounded.
std::optional<VehicleSpec> vehicleOverride(const SuiteSpec& spec, const SuiteEnvironment& e) {
  return e.vehicle ? e.vehicle : spec.vehicle;
}

VehicleSpec vehicleOf(const SuiteSpec& spec, const SuiteEnvironmentData& env) {
  return vehicleOverride(spec, *env.spec).value_or(env.map ? env.map->vehicle : VehicleSpec{});
}

// The Problem of a contender on an environment, or null with the reason it does not apply
// (where the suite skips such cells). A bad parameter, and an inapplicable contender the suite
// does not skip, are the suite file's error.
std::shared_ptr<const Problem> buildProblem(const SuiteSpec& suite, const SuiteContender& c,
                                            const SuiteEnvironmentData& env, std::string& reason) {
  const std::string field = "contenders[" + std::to_string(c.entry) + "]";
  try {
    if (!env.map)
      return std::make_shared<Problem>(makeExample51(c.controller, vehicleOf(suite, env)));
    return std::make_shared<Problem>(
        makeMapProblem(*env.map, *env.fields, c.controller, vehicleOverride(suite, *env.spec)));
  } catch (const ParameterError& e) {
    failAt(suite, c.line, field + "." + e.field(), e.reason() + " on '" + env.spec->name + "'");
  } catch (const NotApplicable& e) {
    if (!c.skipInapplicable)
      failAt(suite, c.line, field + ".controller",
             c.controller.kind + " does not apply to '" + env.spec->name + "': " + e.reason() +
                 " (set `inapplicable: skip` to skip such cells)");
    reason = e.reason();
  } catch (const UsageError& e) {  // e.g. the vehicle's bound
    failAt(suite, c.line, field, std::string(e.what()) + " on '" + env.spec->name + "'");
  }
  return nullptr;
}

std::string noiseReason(const TrialGroup& g) {
  const NoiseType& type = NoiseRegistry::global().get(g.noise->spec.kind);
  if (type.needsJumpSet() && g.problem->system->numModes() < 2)
    return "the " + type.name() + " adversary attacks a jump set; this contender has none";
  if (type.needsBoundary(g.noise->spec) && !g.problem->boundary)
    return g.problem->plansPaths()
               ? "a planner has no decision boundary to attack (it meets random noise)"
               : "no decision boundary to attack (its closed loop has no saddle on this map)";
  return "";
}

// A noise entry's channel bounds (heading_eps, velocity_eps) apply to the cells whose plant has
// the channel: one entry serves a suite of unicycles and double integrators alike.
NoiseSpec cellNoise(const SuiteNoise& n, const Problem& p) {
  NoiseSpec out = n.spec;
  out.channels.clear();
  const std::vector<NoiseChannel> have = plantType(p.vehicle).noiseChannels();
  for (const auto& c : n.spec.channels)
    for (const NoiseChannel& h : have)
      if (h.name == c.first) out.channels.push_back(c);
  return out;
}

// A channel bound that no cell's plant has is a mistake in the file (velocity_eps on a suite of
// unicycles), not a no-op.
void checkNoiseChannels(const SuiteSpec& spec, const SuitePlan& plan) {
  for (std::size_t i = 0; i < spec.noise.size(); ++i)
    for (const auto& [name, eps] : spec.noise[i].spec.channels) {
      bool used = false;
      for (const TrialGroup& g : plan.groups)
        for (const auto& c : g.noiseSpec.channels) used = used || c.first == name;
      if (!used)
        failAt(spec, spec.noise[i].line, "noise[" + std::to_string(i) + "]." + name + "_eps",
               "no plant of the suite's cells has a " + name +
                   " (unicycles have heading, double integrators velocity)");
    }
}

// "x, y" or "x, y, z".
std::string formatPoint(const Vec& x) {
  std::string out;
  for (Eigen::Index i = 0; i < x.size(); ++i) out += (i ? ", " : "") + formatNumber(x[i]);
  return out;
}

// Why `s` is no valid trial start for the group's contender (inside an obstacle, outside the
// workspace, within a planner's clearance margin), or "" when it is one.
std::string startProblem(const SuiteSpec& spec, const TrialGroup& g, const NamedPoint& s) {
  const Vec x0 = g.problem->startState(s.x);
  for (const auto& h : g.problem->hazards)
    if (h->value(x0) <= 0)
      return h->outcome() == Outcome::kCollision ? "is inside an obstacle"
                                                 : "is outside the workspace";
  TrialSpec t;
  t.start = x0;
  t.goalRadius = spec.goalRadius;
  t.simulation = spec.simulation;
  t.noise = g.noiseSpec;
  try {
    validate(*g.problem, t);
  } catch (const UsageError& e) {
    return std::string("for contender '") + g.contender->name + "': " + e.what();
  }
  return "";
}

// Whether a start is one of another contender's own saddle starts (saddle<i>...@<contender>).
bool ownSaddleStart(const NamedPoint& s) {
  return s.name.find('@') != std::string::npos;
}

// Every start of a group must be a valid trial start for its contender (e.g. outside the
// planner's clearance margin); a bad named start or point is the suite file's error. Another
// contender's own saddle may lie where this one cannot start (a CBF-QP's on an obstacle's
// boundary, inside a planner's margin): those starts are left out of this contender's groups
// and listed as skipped.
void checkStarts(const SuiteSpec& spec, TrialGroup& g, SuitePlan& plan) {
  std::vector<NamedPoint> kept;
  std::string left;
  for (const NamedPoint& s : g.starts) {
    const std::string why = startProblem(spec, g, s);
    if (why.empty()) {
      kept.push_back(s);
    } else if (ownSaddleStart(s)) {
      left += (left.empty() ? "" : ", ") + s.name;
    } else {
      failAt(spec, g.startSet->line, "start_sets." + g.startSet->name,
             "start '" + s.name + "' (" + formatPoint(s.x) + ") on '" + g.env->spec->name + "' " +
                 why);
    }
  }
  if (!left.empty())
    plan.skipped.push_back({g.env->spec->name, g.contender->name, g.startSet->name,
                            g.noise->spec.kind,
                            "starts it cannot start from (another contender's saddles): " + left});
  g.starts = std::move(kept);
}

// The map and its fields as the cell's contenders see it: with a look-ahead realiser the
// obstacles are inflated by the look-ahead distance (experiment/env_problem.hpp). The free-space
// check of the target and the named starts is the map's own.
std::unique_ptr<SuiteEnvironmentData> loadEnvironmentData(const SuiteSpec& spec,
                                                          const SuiteEnvironment& e) {
  auto d = std::make_unique<SuiteEnvironmentData>();
  d->spec = &e;
  if (e.example.empty()) {
    d->map = loadEnvironment(e.file);
    auto fields = std::make_shared<MapFields>(buildMapFields(*d->map));
    // A 3-D map's loader checked its target and starts (environment_loader.hpp).
    if (d->map->dimension() == 2) checkFreeSpace(*d->map, *fields);
    EnvironmentSpec seen;
    try {
      seen = contenderMap(*d->map, vehicleOf(spec, *d));
    } catch (const UsageError& err) {
      failAt(spec, e.line, "environments." + e.name + ".vehicle", err.what());
    }
    if (seen.vehicleRadius != d->map->vehicleRadius)
      fields = std::make_shared<MapFields>(buildMapFields(seen));
    d->fields = fields;
  }
  return d;
}

// Trials a group may run: every start and repeat at every grid eps and at every bisection probe
// (zero noise: once).
double plannedTrials(const SuiteSpec& spec, const TrialGroup& g) {
  const double perEps = static_cast<double>(g.starts.size()) * g.repeats;
  if (g.zeroNoise()) return perEps;
  return perEps * (static_cast<double>(spec.eps.size()) + spec.toleranceMaxSteps);
}

void addGroups(const SuiteSpec& spec, const SuiteEnvironmentData& env, const SuiteContender& c,
               const std::shared_ptr<const Problem>& problem, const BuiltContenders& built,
               SuitePlan& plan, double& trials) {
  const double clearance = startClearance(spec);
  for (const SuiteStartSet& s : spec.startSets) {
    if (!applies(s.environments, env.spec->name)) continue;
    const std::vector<NamedPoint> starts = startsFor(spec, env, *problem, s, clearance, built);
    for (const SuiteNoise& n : spec.noise) {
      TrialGroup g;
      g.env = &env;
      g.contender = &c;
      g.startSet = &s;
      g.noise = &n;
      g.family = problem->family;
      g.problem = problem;
      g.starts = starts;
      g.noiseSpec = cellNoise(n, *problem);
      std::string reason = starts.empty() ? "the start set is empty on this map" : noiseReason(g);
      if (!reason.empty()) {
        plan.skipped.push_back({env.spec->name, c.name, s.name, n.spec.kind, reason});
        continue;
      }
      g.repeats = (n.random() || g.problem->plansPaths()) ? spec.trials : 1;  // planners draw
      trials += plannedTrials(spec, g);
      if (trials > limits::kMaxSuiteTrials)
        failAt(spec, s.line, "start_sets." + s.name,
               "the suite plans more than " + limits::text(limits::kMaxSuiteTrials) +
                   " trials (envs x contenders x starts x noise x (eps + max_steps) x trials)");
      checkStarts(spec, g, plan);
      if (g.starts.empty()) continue;
      g.index = static_cast<int>(plan.groups.size());
      plan.groups.push_back(std::move(g));
    }
  }
}

// Each noisy group's zero-noise twin (same environment, contender and start set: the same
// starts). Set once every group is in place, so the pointers stay valid with the plan.
void linkNominalGroups(SuitePlan& plan) {
  std::map<std::tuple<const void*, const void*, const void*>, const TrialGroup*> zero;
  for (const TrialGroup& g : plan.groups)
    if (g.zeroNoise()) zero[{g.env, g.contender, g.startSet}] = &g;
  for (TrialGroup& g : plan.groups) {
    if (g.zeroNoise()) continue;
    const auto it = zero.find({g.env, g.contender, g.startSet});
    if (it != zero.end()) g.nominal = it->second;
  }
}

}  // namespace

SuitePlan planSuite(const SuiteSpec& spec) {
  SuitePlan plan;
  plan.spec = &spec;
  for (const SuiteEnvironment& e : spec.environments)
    plan.envs.push_back(loadEnvironmentData(spec, e));
  double trials = 0;
  for (const auto& env : plan.envs) {
    BuiltContenders built;
    for (const SuiteContender& c : spec.contenders) {
      if (!applies(c.environments, env->spec->name)) continue;
      std::string reason;
      auto problem = buildProblem(spec, c, *env, reason);
      if (!problem) {
        plan.skipped.push_back({env->spec->name, c.name, "*", "*", reason});
        continue;
      }
      built.emplace_back(&c, std::move(problem));
    }
    for (const auto& [c, problem] : built) addGroups(spec, *env, *c, problem, built, plan, trials);
  }
  checkNoiseChannels(spec, plan);
  linkNominalGroups(plan);
  return plan;
}

std::string trialKey(const TrialGroup& g, int start, double eps, int index) {
  std::string k = g.env->spec->name;
  for (const std::string* part :
       {&g.contender->name, &g.startSet->name, &g.starts[static_cast<std::size_t>(start)].name,
        &g.noise->spec.kind}) {
    k += '|';
    k += *part;
  }
  k += '|';
  k += formatNumber(eps);
  k += '|';
  k += std::to_string(index);
  return k;
}

std::vector<TrialTask> groupTasks(const SuiteSpec& spec, const TrialGroup& g, double eps) {
  if (g.zeroNoise()) eps = 0.0;
  const bool arcSet =
      std::count(spec.arcs.startSets.begin(), spec.arcs.startSets.end(), g.startSet->name) > 0;
  const bool arcNoise =
      spec.arcs.noise.empty() ||
      std::count(spec.arcs.noise.begin(), spec.arcs.noise.end(), g.noise->spec.kind) > 0;
  const std::vector<double>& keep = spec.arcs.eps;
  const bool arcEps = spec.arcs.allEps || g.zeroNoise() ||
                      (keep.empty() ? eps == spec.eps.back()
                                    : std::find(keep.begin(), keep.end(), eps) != keep.end());
  std::vector<TrialTask> out;
  for (int s = 0; s < static_cast<int>(g.starts.size()); ++s)
    for (int i = 0; i < g.repeats; ++i) {
      TrialTask t;
      t.group = &g;
      t.start = s;
      t.eps = eps;
      t.index = i;
      t.key = trialKey(g, s, eps, i);
      t.seed = deriveSeed(spec.seed, fnv1a64(t.key));
      t.recordArc = arcSet && arcNoise && arcEps && i == 0;
      out.push_back(std::move(t));
    }
  return out;
}

}  // namespace hb
