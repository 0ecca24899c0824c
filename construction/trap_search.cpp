// Trap search for the hybrid controller on a map (see trap_search.hpp).
#include "construction/trap_search.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include <Eigen/Geometry>

#include "analysis/critical_points.hpp"
#include "core/closed_loop.hpp"
#include "core/simulator.hpp"
#include "environments/hazard_sets.hpp"
#include "environments/obstacle_field.hpp"
#include "geometry/segment.hpp"

namespace hb {
namespace {

constexpr double kGoalRadius = 0.05;
constexpr int kMaxKinkCandidatesPerMode = 64;

Vec toVec(const Point2& p) {
  Vec v(2);
  v << p.x(), p.y();
  return v;
}

std::vector<std::array<ObstacleSpec, 2>> bladePairs(const MapFields& f) {
  std::vector<std::array<ObstacleSpec, 2>> pairs;
  for (std::size_t k = 0; k < f.wedges[0].size(); ++k)
    pairs.push_back({f.wedges[0][k], f.wedges[1][k]});
  return pairs;
}

// The excluded set of mode q: the obstacles and, per pair k, blade 1 + bit k (as the controller).
std::vector<ObstacleSpec> complementOf(const EnvironmentSpec& env, const MapFields& f, int q) {
  std::vector<ObstacleSpec> c = env.obstacles;
  for (std::size_t k = 0; k < f.wedges[0].size(); ++k) c.push_back(f.wedges[(q >> k) & 1][k]);
  return c;
}

// A blade as its axis segment (blades are thin boxes).
struct Segment2 {
  Point2 a, b;
};
Segment2 axisOf(const ObstacleSpec& blade) {
  const Point2 axis = Eigen::Rotation2Dd(blade.angle) * Point2(blade.halfExtents.x(), 0);
  return {blade.center - axis, blade.center + axis};
}
bool supportsOverlap(const MapFields& f, std::size_t j, std::size_t k, double reach) {
  for (int sj = 0; sj < 2; ++sj)
    for (int sk = 0; sk < 2; ++sk)
      if (const Segment2 a = axisOf(f.wedges[sj][j]), b = axisOf(f.wedges[sk][k]);
          segmentDistance(a.a, a.b, b.a, b.b) <= reach)
        return true;
  return false;
}

// Per mode: the field of its excluded set, whole parts (ids = parts), long blades cut for the
// broadphase only.
ObstacleField modeField(const EnvironmentSpec& env, const MapFields& f, int q) {
  const double diag = (env.boundsHi - env.boundsLo).norm();
  return ObstacleField(complementOf(env, f, q), env.vehicleRadius,
                       std::max(f.barrier.width(), 1.2 * diag / 64));
}

double partDistance(const ObstacleField& field, int part, const Point2& x, ClearanceQuery* out) {
  auto only = [](int index, const void* ctx) { return index == *static_cast<const int*>(ctx); };
  const ClearanceQuery c = field.planarQuery(x, ObstacleFilter{only, &part});
  if (out) *out = c;
  return c.distance;
}

// One kink point between the nodes p0 (nearest part a) and p1 (nearest part b): classified.
void examineKink(const EnvironmentSpec& env, const MapFields& f, const ObstacleField& field, int a,
                 int b, Point2 p0, Point2 p1, TrapSearchReport& r,
                 std::vector<Point2>& candidates) {
  for (int it = 0; it < 20; ++it) {  // bisection on phi = d_a - d_b (<= 0 at p0)
    const Point2 m = 0.5 * (p0 + p1);
    (partDistance(field, a, m, nullptr) <= partDistance(field, b, m, nullptr) ? p0 : p1) = m;
  }
  const Point2 x = 0.5 * (p0 + p1);
  ClearanceQuery ca, cb;
  const double d = std::min(partDistance(field, a, x, &ca), partDistance(field, b, x, &cb));
  if (!(d > 0) || d >= f.barrier.width()) return;
  ++r.kinkPoints;
  const double bp = f.barrier.derivative(d);
  const Point2 toT = x - env.target;
  const Point2 ga = toT + bp * ca.gradient, gb = toT + bp * cb.gradient;
  const Point2 n = ca.gradient - cb.gradient;  // grad phi, towards side b
  const double sa = -ga.dot(n), sb = -gb.dot(n);
  if (!(sa > 0 && sb < 0)) return;  // the flow leaves the kink on some side: no valley
  ++r.kinkValleys;
  const double alpha = sb / (sb - sa);  // (alpha g_a + (1 - alpha) g_b) . n = 0
  const Point2 slide = alpha * ga + (1 - alpha) * gb;
  if (slide.norm() < 0.25 * std::min(ga.norm(), gb.norm()) &&
      static_cast<int>(candidates.size()) < kMaxKinkCandidatesPerMode) {
    ++r.kinkCandidates;
    candidates.push_back(x);
  }
}

// The kinks of V_q on a grid over the workspace: candidate starts for the simulation.
std::vector<Point2> kinkCandidates(const EnvironmentSpec& env, const MapFields& f, int q, int n,
                                   TrapSearchReport& r) {
  const ObstacleField field = modeField(env, f, q);
  const Point2 h = (env.boundsHi - env.boundsLo) / n;
  auto node = [&](int i, int j) { return Point2(env.boundsLo + Point2(i * h.x(), j * h.y())); };
  std::vector<int> nearest((n + 1) * (n + 1));
  std::vector<double> dist(nearest.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const ClearanceQuery c = field.planarQuery(node(i, j));
      nearest[j * (n + 1) + i] = c.obstacle;
      dist[j * (n + 1) + i] = c.distance;
    }
  std::vector<Point2> candidates;
  const double w = f.barrier.width();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (i + di > n || j + dj > n) continue;
        const int s = j * (n + 1) + i, t = (j + dj) * (n + 1) + i + di;
        if (nearest[s] == nearest[t] || nearest[s] < 0 || nearest[t] < 0) continue;
        if (std::min(dist[s], dist[t]) >= w + h.norm() || std::max(dist[s], dist[t]) <= 0) continue;
        examineKink(env, f, field, nearest[s], nearest[t], node(i, j), node(i + di, j + dj), r,
                    candidates);
      }
  return candidates;
}

// Critical points of V_q besides the target (modes other than the two extremes).
std::vector<CriticalPoint> modeCritical(const EnvironmentSpec& env, const MapFields& f, int q) {
  const auto field = std::make_shared<ObstacleField>(modeField(env, f, q));
  const BarrierLyapunov v(env.target, field, f.barrier);
  CriticalPointOptions o;
  o.lo = env.boundsLo;
  o.hi = env.boundsHi;
  // Much coarser than the extremes' search (60 x 60 + 200 seeds): it runs in up to kMaxTrapModes
  // modes, and the simulation search below covers the same basins.
  o.gridPerAxis = 12;
  o.randomSeeds = 0;
  auto free = [&](const Eigen::Vector2d& x) { return field->clearance(x).distance > 0; };
  std::vector<CriticalPoint> out;
  for (const CriticalPoint& c : findCriticalPoints(v, free, o))
    if (!(c.kind == CriticalKind::kMinimum && (c.position - env.target).norm() < 1e-6))
      out.push_back(c);
  return out;
}

// Whether the closed loop may be at x in mode q: (x, q) in C or D.
bool admissible(const Controller& c, const Vec& x, int q) {
  return c.flowSetValue(x, q) <= 0 || c.jumpSetValue(x, q) <= 0;
}

}  // namespace

bool TrapRun::trap() const {
  return (outcome == Outcome::kTimeout && held) || outcome == Outcome::kChattering ||
         outcome == Outcome::kNoSolution || outcome == Outcome::kJumpLimit;
}

const TrapRun* TrapSearchReport::firstTrap() const {
  for (const TrapRun& t : failures)
    if (t.trap()) return &t;
  return nullptr;
}

std::vector<int> trapSearchModes(const EnvironmentSpec& /*env*/, const MapFields& f,
                                 bool* truncated) {
  const int K = static_cast<int>(f.wedges[0].size());
  const int all = K >= 31 ? -1 : (1 << K) - 1;
  std::vector<int> modes;
  auto add = [&](int q) {
    if (std::find(modes.begin(), modes.end(), q) == modes.end()) modes.push_back(q);
  };
  add(0);
  add(all);
  for (int k = 0; k < K; ++k) add(1 << k), add(all ^ (1 << k));
  const double reach = 2 * f.barrier.width();
  for (int j = 0; j < K; ++j)
    for (int k = j + 1; k < K; ++k)
      if (supportsOverlap(f, static_cast<std::size_t>(j), static_cast<std::size_t>(k), reach)) {
        add((1 << j) | (1 << k));          // both flipped from the extreme 0 (with the single
        add(all ^ ((1 << j) | (1 << k)));  // flips: all four combinations of bits j, k)
      }
  *truncated = static_cast<int>(modes.size()) > kMaxTrapModes;
  if (*truncated) modes.resize(kMaxTrapModes);
  return modes;
}

BladeHybridController mapHybridController(const EnvironmentSpec& env, const MapFields& fields) {
  return BladeHybridController(env.obstacles, bladePairs(fields), env.vehicleRadius, env.target,
                               fields.barrier, mapHysteresis(env, HysteresisParameters{}));
}

TrapSearchReport searchTraps(const EnvironmentSpec& env, const MapFields& fields,
                             const TrapSearchOptions& options) {
  TrapSearchReport r;
  r.modes = trapSearchModes(env, fields, &r.modesTruncated);
  const auto controller = std::make_shared<BladeHybridController>(mapHybridController(env, fields));
  const int last = controller->numModes() - 1;
  std::vector<std::pair<Point2, int>> kinkStarts;
  for (int q : r.modes) {
    if (q != 0 && q != last)
      for (const CriticalPoint& c : modeCritical(env, fields, q)) r.critical.emplace_back(q, c);
    for (const Point2& x : kinkCandidates(env, fields, q, options.kinkGridPerAxis, r))
      kinkStarts.emplace_back(x, q);
  }

  const ClosedLoop loop(std::make_shared<SingleIntegrator>(2), controller);
  const GoalBalls goal({toVec(env.target)}, kGoalRadius);
  const CollisionSet collision(fields.obstacles);
  const WorkspaceExit exit(env);
  const std::vector<const TerminalSet*> terminals{&goal, &collision, &exit};
  SimulationOptions so;
  so.horizon = options.horizon;
  so.recordArc = false;
  // Fixed RK4 steps: the work of a run is bounded by horizon / step (error control would shrink
  // the steps without bound in a kink valley, where the field chatters).
  so.integrator.kind = IntegratorKind::kRK4;
  so.integrator.step = options.step;
  const Simulator sim(so);
  int traps = 0;
  auto run = [&](const Point2& p, int q, bool fromKink) {
    if (r.simulations >= options.maxSimulations || traps >= options.maxTraps) return;
    ZeroNoise noise;
    SimulationResult s = sim.run(loop, noise, toVec(p), q, terminals, 1);
    ++r.simulations;
    bool held = true;
    if (s.outcome == Outcome::kTimeout) {
      // Held, or only slow? Once more from where it ended: a trap stays put (within 0.1 m).
      ZeroNoise again;
      const SimulationResult s2 = sim.run(loop, again, s.x, s.q, terminals, 1);
      held = s2.outcome == Outcome::kTimeout && (s2.x - s.x).norm() < 0.1;
      if (s2.outcome == Outcome::kReached) s.outcome = Outcome::kReached;
    }
    if (s.outcome == Outcome::kReached) {
      ++r.reached;
      return;
    }
    r.failures.push_back({p, q, s.outcome, Point2(s.x[0], s.x[1]), s.q, s.t, fromKink, held});
    traps += r.failures.back().trap();
  };

  // Starts: the free nodes of a grid (cell centres) outside the goal ball.
  std::vector<Point2> starts;
  const int n = std::max(1, options.gridPerAxis);
  const Point2 h = (env.boundsHi - env.boundsLo) / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Point2 p = env.boundsLo + Point2((i + 0.5) * h.x(), (j + 0.5) * h.y());
      if ((p - env.target).norm() > kGoalRadius && fields.obstacles->clearance(p).distance > 0)
        starts.push_back(p);
    }
  const int budget = std::max(0, options.maxSimulations - static_cast<int>(kinkStarts.size()));
  const int perStart = starts.empty() ? 0
                                      : std::clamp(budget / static_cast<int>(starts.size()), 1,
                                                   options.modesPerStart);
  for (const auto& [x, q] : kinkStarts)
    if (admissible(*controller, toVec(x), q)) run(x, q, true);
  for (const Point2& p : starts) {
    const Vec x = toVec(p);
    std::set<int> modes{controller->initialMode(x)};
    for (int q : r.modes)
      if (static_cast<int>(modes.size()) < perStart && admissible(*controller, x, q))
        modes.insert(q);
    for (int q : modes) run(p, q, false);
  }
  return r;
}

}  // namespace hb
