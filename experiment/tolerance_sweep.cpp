#include "experiment/tolerance_sweep.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

#include "analysis/success_rate.hpp"
#include "analysis/tolerance_search.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"

namespace hb {

ToleranceSweep::ToleranceSweep(const Problem& problem, TrialSpec base,
                               std::vector<StartPoint> starts, ToleranceSweepOptions options)
    : problem_(problem), base_(std::move(base)), starts_(std::move(starts)), opt_(options) {
  base_.simulation.recordArc = false;
  validate(opt_, base_.goalRadius);
}

double toleranceGridPoints(const ToleranceSweepOptions& o) {
  return std::floor(o.epsMax / o.epsStep + 1e-9) + 1;
}

void validate(const ToleranceSweepOptions& o, double goalRadius) {
  requirePositive("--eps-max", o.epsMax);
  requirePositive("--eps-step", o.epsStep);
  requirePositive("--refine", o.refine);
  if (o.threads < 1 || o.threads > limits::kMaxThreads)
    throw UsageError("--threads: must be in [1, " + std::to_string(limits::kMaxThreads) +
                     "] (got " + std::to_string(o.threads) + ")");
  if (o.seedsPerStart < 1 || o.seedsPerStart > limits::kMaxSeedsPerStart)
    throw UsageError("--seeds-per-start: must be in [1, " +
                     std::to_string(limits::kMaxSeedsPerStart) + "] (got " +
                     std::to_string(o.seedsPerStart) + ")");
  if (toleranceGridPoints(o) > limits::kMaxEpsGrid)
    throw UsageError("--eps-max / --eps-step: " + formatNumber(toleranceGridPoints(o)) +
                     " grid points, more than the limit " + std::to_string(limits::kMaxEpsGrid));
  if (goalRadius <= o.epsMax)
    throw UsageError("--goal-radius: must exceed --eps-max (" + formatNumber(o.epsMax) +
                     "), or the sweep measures the goal radius instead of the controller");
}

ToleranceRow ToleranceSweep::evaluate(const std::string& noiseKind, double eps,
                                      const std::vector<int>* indices,
                                      std::vector<Outcome>* outcomesOut) const {
  const int perStart = std::max(opt_.seedsPerStart, 1);
  const int all = static_cast<int>(starts_.size()) * perStart;
  const int n = indices ? static_cast<int>(indices->size()) : all;
  std::vector<Outcome> outcomes(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int k = next++; k < n; k = next++) {
      const int i = indices ? (*indices)[static_cast<std::size_t>(k)] : k;
      TrialSpec spec = base_;
      const StartPoint& s = starts_[static_cast<std::size_t>(i / perStart)];
      // A planar start (a saddle start, a decision point) becomes the plant's state at rest.
      spec.start = s.x.size() == problem_.plant->stateDim() ? s.x : problem_.startState(s.x);
      spec.mode = s.mode;
      spec.noise.kind = noiseKind;
      spec.noise.eps = eps;
      spec.seed = deriveSeed(base_.seed, static_cast<std::uint64_t>(i));
      outcomes[static_cast<std::size_t>(k)] = runTrial(problem_, spec).sim.outcome;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < opt_.threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  ToleranceRow row;
  row.eps = eps;
  row.trials = n;
  for (Outcome o : outcomes) {
    ++row.counts[static_cast<std::size_t>(o)];
    if (o == Outcome::kReached) ++row.successes;
  }
  if (outcomesOut) *outcomesOut = std::move(outcomes);
  return row;
}

ToleranceResult ToleranceSweep::run(const std::string& noiseKind) const {
  ToleranceResult r;
  r.controller = problem_.controller->name();
  r.noise = noiseKind;
  r.tau = base_.noise.tau;
  r.gridStep = opt_.epsStep;
  // The nominal run: every trial without noise (the grid's eps = 0 row).
  std::vector<Outcome> nominal;
  r.rows.push_back(evaluate(noiseKind, 0.0, nullptr, &nominal));
  r.trials = r.rows.back().trials;
  std::vector<int> scored;
  for (int i = 0; i < r.trials; ++i)
    if (nominal[static_cast<std::size_t>(i)] == Outcome::kReached) scored.push_back(i);
  r.nominalTrials = static_cast<int>(scored.size());
  if (scored.empty()) return r;
  const int steps = static_cast<int>(toleranceGridPoints(opt_)) - 1;
  std::vector<double> grid;
  for (int k = 0; k <= steps; ++k) grid.push_back(k * opt_.epsStep);
  // Exact midpoints (0 digits) and no step cap: the sweep's committed results bisect so.
  ToleranceSearch search(std::move(grid), opt_.refine, std::numeric_limits<int>::max(), 0);
  for (const double eps : search.grid()) {
    if (eps > 0) r.rows.push_back(evaluate(noiseKind, eps, &scored));
    search.record(eps, eps == 0 || r.rows.back().successes == r.rows.back().trials);
  }
  // Bisection probes are not rows: tolerance.csv holds the grid only.
  while (const std::optional<double> eps = search.nextProbe()) {
    const ToleranceRow row = evaluate(noiseKind, *eps, &scored);
    search.record(*eps, row.successes == row.trials);
  }
  const ToleranceEstimate e = search.result();
  r.tolerance = e.epsStar;
  r.gridTolerance = e.gridPass;
  r.firstFailure = e.gridFail.value_or(-1.0);
  return r;
}

std::string toleranceCsvHeader() {
  std::string h = "controller,noise,tau,eps,trials,successes";
  for (Outcome o : kAllOutcomes) {
    h += ',';
    h += toString(o);
  }
  h += '\n';
  return h;
}

std::string toleranceCsvRows(const ToleranceResult& r) {
  std::string s;
  for (const ToleranceRow& row : r.rows) {
    for (const std::string& field :
         {r.controller, r.noise, formatNumber(r.tau), formatNumber(row.eps),
          std::to_string(row.trials), std::to_string(row.successes)}) {
      s += field;
      s += ',';
    }
    for (int c : row.counts) {
      s += std::to_string(c);
      s += ',';
    }
    s.back() = '\n';
  }
  return s;
}

nlohmann::json toleranceJson(const ToleranceResult& r) {
  return {{"controller", r.controller},
          {"noise", r.noise},
          {"tau", r.tau},
          {"tolerance", r.nominalTrials > 0 ? nlohmann::json(r.tolerance) : nlohmann::json()},
          {"grid_tolerance", r.gridTolerance},
          {"first_failure", r.firstFailure},
          {"grid_step", r.gridStep},
          {"trials_per_eps", r.nominalTrials},
          {"trials", r.trials},
          {"nominal_trials", r.nominalTrials}};
}

std::vector<StartPoint> example51ToleranceStarts(int modes, int randomStarts, std::uint64_t seed) {
  std::vector<StartPoint> starts;
  for (double x2 : {0.0, 0.5, 1.0})
    for (double x1 : {-0.1, -0.05, -0.02, 0.0, 0.02, 0.05, 0.1})
      for (int q = 0; q < std::max(modes, 1); ++q) {
        Vec x(2);
        x << x1, x2;
        starts.push_back({x, modes > 1 ? q : -1});
      }
  Rng rng(deriveSeed(seed, 77));
  for (int i = 0; i < randomStarts; ++i) {
    Vec x(2);
    x << rng.uniform(-2, 2), rng.uniform(-2, 2);
    starts.push_back({x, -1});
  }
  return starts;
}

}  // namespace hb
