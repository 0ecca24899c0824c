// ToleranceSearch: the search for a contender's noise tolerance eps* (the largest noise amplitude
// at which its success rate still meets a threshold, see success_rate.hpp) over a grid of eps
// refined by bisection, and the rounding of probes to printable values. eps is in the unit of the
// noise amplitude (metres for measurement noise on a position). Pure logic: nothing here runs a
// trial; used by the tolerance sweep (experiment/) and the suite runner (suite/).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hb {

// eps rounded to the double that "%.10g" prints and parses back to, so that a probe written to a
// result file and read back names the same trials.
double roundToPrintable(double eps, int significantDigits = 10);

enum class ToleranceStatus { kBisected, kAllPass, kNonePass };
std::string toString(ToleranceStatus s);  // "bisected" | "all_pass" | "none_pass"

struct ToleranceEstimate {
  ToleranceStatus status = ToleranceStatus::kNonePass;
  double epsStar = 0.0;            // the tolerance: the passing end of the final bracket
  double epsPass = 0.0;            // the final bracket [epsPass, epsFail]
  std::optional<double> epsFail;   // absent for all_pass (nothing failed)
  double gridPass = 0.0;           // largest grid eps passing with all smaller ones (0 if none)
  std::optional<double> gridFail;  // first failing grid eps, absent for all_pass
  // The smallest grid eps above gridFail that passes again: success is not monotone in eps
  // there. Reported, never used to raise eps*; absent when every grid eps above gridFail fails.
  std::optional<double> gridRecovery;
  int bisectionSteps = 0;
};

// The bisection steps that refine every bracket the grid can leave ([grid_i, grid_i+1]) to at
// most `resolution`: what max_steps must allow for the declared resolution to be the delivered
// one. The bracket below the first grid eps is not bisected (eps* is then reported as below it).
int bisectionStepsNeeded(const std::vector<double>& grid, double resolution);

// The noise-tolerance search as an incremental state machine, so that a caller may evaluate the
// grid in any order or all at once (e.g. in parallel across many cells), then the bisection probes
// one at a time. eps* is the largest grid eps that passes together with every smaller grid eps;
// it is then refined by bisection between it and the next grid eps (which fails) until the
// bracket is at most `resolution` wide or `maxSteps` probes were made. Bisection assumes a single
// pass/fail change inside that bracket; grid results after the first failure are not used, so a
// non-monotone grid cannot raise eps*. Midpoints are rounded with roundToPrintable to
// `probeDigits` significant digits (0 = exact midpoints, kept for the legacy tolerance sweep).
class ToleranceSearch {
 public:
  // Throws std::invalid_argument unless the grid is non-empty, finite, >= 0 and strictly
  // ascending, resolution > 0, maxSteps >= 0 and 0 <= probeDigits <= 17.
  ToleranceSearch(std::vector<double> grid, double resolution, int maxSteps, int probeDigits = 10);

  const std::vector<double>& grid() const { return grid_; }
  // Grid eps not recorded yet, ascending.
  std::vector<double> pendingGrid() const;
  // The smallest unrecorded grid eps, else the current bisection midpoint, else nothing (done).
  std::optional<double> nextProbe() const;
  // Records a grid eps (any order) or the current bisection probe. Throws std::invalid_argument
  // for any other eps or for a grid eps recorded twice.
  void record(double eps, bool pass);
  bool done() const { return !nextProbe(); }
  // Throws std::logic_error before done().
  ToleranceEstimate result() const;

 private:
  bool gridComplete() const;
  void startBisection();
  std::optional<double> midpoint() const;

  std::vector<double> grid_;
  std::vector<int> gridResult_;  // -1 unknown, 0 fail, 1 pass
  double resolution_;
  int maxSteps_, probeDigits_;
  bool bisecting_ = false;
  ToleranceEstimate est_;
};

}  // namespace hb
