#include "core/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What a flow interval watches. Each watch is a function phi of the state whose event is
// "phi has become <= 0" (strict: "< 0"), located by root finding.
enum class WatchKind { kJumpEntry, kFlowExit, kTerminal, kNoise, kDiscontinuity };

struct Watch {
  WatchKind kind;
  int index = 0;             // terminal set or discontinuity surface
  double orientation = 1.0;  // discontinuity: sign of the surface value at the interval's start
};

constexpr int kMaxWatches = 32;

// Fixed-size ring of the last K+1 event times, for the chattering test.
class EventWindow {
 public:
  explicit EventWindow(const ChatteringLimit& limit)
      : times_(static_cast<std::size_t>(std::max(limit.jumps, 0) + 1)), limit_(limit) {}
  // Records an event at t; true when more than K events fall within the window.
  bool push(double t) {
    times_[head_] = t;
    head_ = (head_ + 1) % times_.size();
    if (++count_ < static_cast<long>(times_.size())) return false;
    return t - times_[head_] <= limit_.window;  // times_[head_] is the oldest of the K+1
  }

 private:
  std::vector<double> times_;
  std::size_t head_ = 0;
  long count_ = 0;
  ChatteringLimit limit_;
};

// The state of one solution under construction.
class SolutionBuilder {
 public:
  SolutionBuilder(const SimulationOptions& opt, const HybridSystem& sys, NoiseModel& noise,
                  const std::vector<const TerminalSet*>& terminals, std::uint64_t seed,
                  Supervisor* supervisor)
      : opt_(opt),
        sys_(sys),
        noise_(noise),
        terminals_(terminals),
        supervisor_(supervisor),
        rng_(deriveSeed(seed, 1)),
        integrator_(opt.integrator),
        jumpWindow_(opt.chattering),
        restartWindow_(opt.chattering) {}

  SimulationResult run(const Vec& x0, int q0, std::uint64_t seed);

 private:
  bool end(Outcome o) {
    res_.outcome = o;
    return true;
  }
  void record() {
    if (opt_.recordArc) res_.arc.add(t_, j_, x_, q_, noise_.value());
  }
  void applyDueNoiseEvents();
  bool checkTerminals();
  bool applyDueSupervisorEvents();  // true when the supervisor ended the solution
  void advanceTo(const Vec& xNew) {
    res_.stats.pathLength += (xNew - x_).norm();
    x_ = xNew;
  }
  bool node();  // one decision at the current point; true when the solution has ended
  bool jump();
  bool flow();
  int collectWatches(std::array<Watch, kMaxWatches>& w, bool inD) const;
  double phi(const Watch& w, const Vec& x) const;
  static bool occurred(const Watch& w, double value) {
    return w.kind == WatchKind::kFlowExit ? value < 0.0 : value <= 0.0;
  }
  double locate(const FlowField& f, const Watch& w, const Vec& x0, double h) const;
  void trackMinima();
  double stepLimit(const Vec& e, double left) const;

  const SimulationOptions& opt_;
  const HybridSystem& sys_;
  NoiseModel& noise_;
  const std::vector<const TerminalSet*>& terminals_;
  Supervisor* supervisor_;
  Rng rng_;
  Integrator integrator_;
  EventWindow jumpWindow_, restartWindow_;
  SimulationResult res_;
  double t_ = 0.0;
  int j_ = 0;
  int q_ = 0;
  Vec x_;
  long steps_ = 0;
};

SimulationResult SolutionBuilder::run(const Vec& x0, int q0, std::uint64_t seed) {
  if (x0.size() != sys_.dimension()) throw std::invalid_argument("simulate: x0 has wrong size");
  if (q0 < 0 || q0 >= sys_.numModes()) throw std::invalid_argument("simulate: mode out of range");
  x_ = x0;
  q_ = q0;
  noise_.reset(x0, q0, deriveSeed(seed, 2), sys_);
  res_.minTerminalValue.assign(terminals_.size(), kInf);
  if (opt_.recordArc)
    res_.arc.reserve(
        static_cast<std::size_t>(
            std::min(opt_.horizon / opt_.integrator.step / std::max(opt_.recordEvery, 1), 2e6)) +
        64);
  trackMinima();
  record();
  while (!node()) {
  }
  res_.t = t_;
  res_.j = j_;
  res_.x = x_;
  res_.q = q_;
  res_.e = noise_.value();
  res_.y = x_ + res_.e;
  res_.stats.noiseSwitches = noise_.switches();
  return std::move(res_);
}

void SolutionBuilder::applyDueNoiseEvents() {
  bool changed = false;
  // A time event at exactly t (flow intervals end at the change time itself).
  for (int guard = 0; guard < 4 && noise_.nextChangeTime() <= t_; ++guard) {
    noise_.onTimeEvent(t_, x_, q_);
    changed = true;
  }
  if (noise_.hasStateEvent() && noise_.stateEventValue(x_) <= 0.0) {
    noise_.onStateEvent(t_, x_, q_);
    changed = true;
  }
  if (changed) record();
}

bool SolutionBuilder::checkTerminals() {
  if (!x_.allFinite()) return end(Outcome::kNonFinite);
  for (const TerminalSet* s : terminals_)
    if (s->value(x_) <= 0.0) return end(s->outcome());
  if (t_ >= opt_.horizon) return end(Outcome::kTimeout);
  return false;
}

bool SolutionBuilder::applyDueSupervisorEvents() {
  // Several events due at once (a supervisor that schedules at t itself) are bounded.
  for (int guard = 0; guard < 4 && supervisor_->nextEventTime() <= t_; ++guard) {
    ++res_.stats.supervisorEvents;
    const Supervisor::Action a = supervisor_->onEvent(t_, x_, x_ + noise_.value(), q_);
    if (a.kind == Supervisor::Action::Kind::kStop) return end(a.outcome);
    if (a.kind == Supervisor::Action::Kind::kSetMode) {
      if (a.mode < 0 || a.mode >= sys_.numModes())
        throw std::logic_error("supervisor: mode out of range");
      q_ = a.mode;
      record();
    }
  }
  return false;
}

bool SolutionBuilder::node() {
  applyDueNoiseEvents();
  if (checkTerminals()) return true;
  if (supervisor_ && applyDueSupervisorEvents()) return true;
  const Vec y = x_ + noise_.value();
  const bool inD = sys_.jumpSetValue(y, q_) <= 0.0;
  const bool inC = sys_.flowSetValue(y, q_) <= 0.0;
  bool doJump = false;
  if (inD) {
    switch (opt_.priority) {
      case Priority::kJumpsFirst:
        doJump = true;
        break;
      case Priority::kFlowsFirst:
        doJump = !inC;
        break;
      case Priority::kRandom:
        doJump = !inC || rng_.coin();
        break;
    }
  }
  if (doJump) return jump();
  if (!inC) return end(Outcome::kNoSolution);
  return flow();
}

bool SolutionBuilder::jump() {
  if (j_ >= opt_.maxJumps) return end(Outcome::kJumpLimit);
  JumpCandidates g;
  const Vec y = x_ + noise_.value();
  sys_.jumpMap(x_, q_, y, g);
  if (g.empty()) return end(Outcome::kNoSolution);
  int pick = 0;
  if (opt_.jumpPolicy == JumpPolicy::kRandom) {
    pick = rng_.below(g.size());
  } else {
    for (int i = 1; i < g.size(); ++i)
      if (g[i].score < g[pick].score) pick = i;  // ties: the first listed
  }
  x_ = g[pick].x;
  q_ = g[pick].q;
  ++j_;
  if (opt_.recordArc) res_.arc.addJump(t_);
  record();
  const Vec before = noise_.value();
  noise_.onJump(t_, x_, q_);
  if (noise_.value() != before) record();
  trackMinima();
  if (jumpWindow_.push(t_)) return end(Outcome::kChattering);
  return false;
}

int SolutionBuilder::collectWatches(std::array<Watch, kMaxWatches>& w, bool inD) const {
  int n = 0;
  if (!inD && opt_.priority != Priority::kFlowsFirst) w[n++] = Watch{WatchKind::kJumpEntry};
  w[n++] = Watch{WatchKind::kFlowExit};
  for (int i = 0; i < static_cast<int>(terminals_.size()) && n < kMaxWatches; ++i)
    w[n++] = Watch{WatchKind::kTerminal, i};
  if (noise_.hasStateEvent() && n < kMaxWatches) w[n++] = Watch{WatchKind::kNoise};
  const Vec y = x_ + noise_.value();
  for (int i = 0; i < sys_.numFlowDiscontinuities() && n < kMaxWatches; ++i) {
    const double s = sys_.flowDiscontinuityValue(y, q_, i);
    if (s != 0.0) w[n++] = Watch{WatchKind::kDiscontinuity, i, s > 0 ? 1.0 : -1.0};
  }
  return n;
}

double SolutionBuilder::phi(const Watch& w, const Vec& x) const {
  const Vec& e = noise_.value();
  switch (w.kind) {
    case WatchKind::kJumpEntry:
      return sys_.jumpSetValue(x + e, q_);
    case WatchKind::kFlowExit:
      return -sys_.flowSetValue(x + e, q_);
    case WatchKind::kTerminal:
      return terminals_[w.index]->value(x);
    case WatchKind::kNoise:
      return noise_.stateEventValue(x);
    case WatchKind::kDiscontinuity:
      return w.orientation * sys_.flowDiscontinuityValue(x + e, q_, w.index);
  }
  return 1.0;
}

// Root of tau -> phi(step(x0, tau)) in (0, h], where the event has not happened at 0 and has
// at h: Illinois (modified regula falsi) with a bisection fallback, to a bracket of
// eventTolerance seconds; returns the bracket's right end, where the event has happened.
double SolutionBuilder::locate(const FlowField& f, const Watch& w, const Vec& x0, double h) const {
  double a = 0.0, b = h;
  double fa = phi(w, x0);
  Vec xb(x0.size());
  integrator_.step(f, x0, b, xb);
  double fb = phi(w, xb);
  int side = 0;
  for (int it = 0; it < 200 && b - a > opt_.eventTolerance; ++it) {
    double m = 0.5 * (a + b);
    if (std::isfinite(fa) && std::isfinite(fb) && fa != fb) {
      m = b - fb * (b - a) / (fb - fa);
      // Keep away from the ends so the bracket always shrinks.
      const double lo = a + 0.01 * (b - a), hi = b - 0.01 * (b - a);
      m = std::clamp(m, lo, hi);
    }
    Vec xm(x0.size());
    integrator_.step(f, x0, m, xm);
    const double fm = phi(w, xm);
    if (occurred(w, fm)) {
      b = m;
      fb = fm;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = m;
      fa = fm;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return b;
}

bool SolutionBuilder::flow() {
  const Vec e = noise_.value();
  const Vec y0 = x_ + e;
  const bool inD = sys_.jumpSetValue(y0, q_) <= 0.0;
  std::array<Watch, kMaxWatches> watches;
  const int nw = collectWatches(watches, inD);
  const FlowField f(sys_, q_, e);
  double tEnd = std::min(opt_.horizon, noise_.nextChangeTime());
  if (supervisor_) tEnd = std::min(tEnd, std::max(supervisor_->nextEventTime(), t_));
  Vec xNew(x_.size());
  while (t_ < tEnd) {
    const double hTaken = integrator_.advance(f, x_, stepLimit(e, tEnd - t_), xNew);
    ++res_.stats.steps;
    if (!xNew.allFinite()) {
      x_ = xNew;  // not an accepted step: the path length stays finite
      t_ += hTaken;
      break;
    }
    double tauFirst = kInf;
    int first = -1;
    for (int i = 0; i < nw; ++i) {
      if (!occurred(watches[i], phi(watches[i], xNew))) continue;
      const double tau = locate(f, watches[i], x_, hTaken);
      if (tau < tauFirst) {
        tauFirst = tau;
        first = i;
      }
    }
    if (first >= 0) {
      integrator_.step(f, x_, tauFirst, xNew);
      advanceTo(xNew);
      t_ += tauFirst;
      ++res_.stats.eventsLocated;
      trackMinima();
      record();
      res_.stats.rhsEvaluations += f.evaluations();
      if (watches[first].kind == WatchKind::kDiscontinuity) {
        ++res_.stats.restarts;
        if (restartWindow_.push(t_)) return end(Outcome::kChattering);
      }
      return false;
    }
    advanceTo(xNew);
    t_ = (tEnd - t_ <= hTaken) ? tEnd : t_ + hTaken;
    trackMinima();
    if (++steps_ % std::max(opt_.recordEvery, 1) == 0 || t_ == tEnd) record();
  }
  res_.stats.rhsEvaluations += f.evaluations();
  return false;
}

// The next step's bound: the time left in the flow interval, and the system's domain guard
// (HybridSystem::maxFlowStep), floored at 1e-6 of the nominal step so that a pathological
// field cannot stall the solution in ever shorter steps.
double SolutionBuilder::stepLimit(const Vec& e, double left) const {
  const double guard = sys_.maxFlowStep(x_, q_, x_ + e);
  if (!(guard < left)) return left;
  return std::max(guard, 1e-6 * integrator_.settings().step);
}

void SolutionBuilder::trackMinima() {
  for (std::size_t i = 0; i < terminals_.size(); ++i)
    res_.minTerminalValue[i] = std::min(res_.minTerminalValue[i], terminals_[i]->value(x_));
}

}  // namespace

SimulationResult Simulator::run(const HybridSystem& system, NoiseModel& noise, const Vec& x0,
                                int q0, const std::vector<const TerminalSet*>& terminals,
                                std::uint64_t seed, Supervisor* supervisor) const {
  SolutionBuilder builder(opt_, system, noise, terminals, seed, supervisor);
  return builder.run(x0, q0, seed);
}

}  // namespace hb
