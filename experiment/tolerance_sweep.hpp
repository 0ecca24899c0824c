// ToleranceSweep: the noise tolerance of a contender, measured by simulation.
//
// For a list of trials (starts, initial modes, seeds) and one noise model, every trial is run
// without noise first; the trials that reach the goal so (the nominal ones) are then run at each
// eps of the grid step, 2 step, ... up to epsMax. The tolerance is scored over the nominal trials,
// as a suite's eps* (a trial the contender fails without noise is not a noise-induced failure):
// the largest grid eps at which every nominal trial, and every one at every smaller grid eps,
// reaches the goal; it is then refined by bisection (ToleranceSearch, exact midpoints) between
// that eps and the first failing one, to `refine` (this assumes a single pass/fail change inside
// that grid interval, which the grid is meant to make likely). Without a nominal trial there is
// nothing to score (`nominalTrials` = 0, no tolerance).
// Trials run on `threads` threads; results do not depend on the thread count.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/trial.hpp"

namespace hb {

struct StartPoint {
  Vec x;
  int mode = -1;  // 0-based, -1 = the controller's choice
};

struct ToleranceRow {
  double eps = 0.0;
  int trials = 0;
  int successes = 0;
  std::array<int, std::size(kAllOutcomes)> counts{};
};

struct ToleranceResult {
  std::string controller, noise;
  double tau = 0.0;
  std::vector<ToleranceRow> rows;
  double tolerance = 0.0;      // refined
  double gridTolerance = 0.0;  // largest passing grid point
  double firstFailure = -1.0;  // first failing grid point, -1 if none failed
  double gridStep = 0.0;
  int trials = 0;         // per eps, every start and seed
  int nominalTrials = 0;  // of those, the ones that reach the goal without noise: those scored
};

struct ToleranceSweepOptions {
  double epsMax = 0.2;
  double epsStep = 0.002;
  double refine = 1e-4;
  int seedsPerStart = 1;
  int threads = 1;
};

// Throws UsageError naming the option when a sweep setting is impossible or exceeds the limits
// of core/limits.hpp (eps grid points, seeds per start, threads).
void validate(const ToleranceSweepOptions& options, double goalRadius);

// Points of the eps grid 0, step, ..., epsMax (as a double: the options may be absurd).
double toleranceGridPoints(const ToleranceSweepOptions& options);

class ToleranceSweep {
 public:
  ToleranceSweep(const Problem& problem, TrialSpec base, std::vector<StartPoint> starts,
                 ToleranceSweepOptions options);

  ToleranceResult run(const std::string& noiseKind) const;
  // The outcome counts at one eps (used by the grid and by the bisection), over the trials
  // `indices` (every trial when null; trial i keeps its seed whatever the subset), and each
  // trial's outcome in `outcomes` when given.
  ToleranceRow evaluate(const std::string& noiseKind, double eps,
                        const std::vector<int>* indices = nullptr,
                        std::vector<Outcome>* outcomes = nullptr) const;

 private:
  const Problem& problem_;
  TrialSpec base_;
  std::vector<StartPoint> starts_;
  ToleranceSweepOptions opt_;
};

std::string toleranceCsvHeader();
std::string toleranceCsvRows(const ToleranceResult& r);
nlohmann::json toleranceJson(const ToleranceResult& r);

// The start set of Example 5.1's tolerance measurement: the source on the x_2 axis and its
// neighbourhood (x_1 in {-0.1, -0.05, -0.02, 0, 0.02, 0.05, 0.1}, x_2 in {0, 0.5, 1}) in both
// initial modes, plus `randomStarts` seeded uniform starts in [-2, 2]^2 in the controller's mode.
std::vector<StartPoint> example51ToleranceStarts(int modes, int randomStarts, std::uint64_t seed);

}  // namespace hb
