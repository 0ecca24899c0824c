#include "analysis/tolerance_search.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace hb {

double roundToPrintable(double eps, int significantDigits) {
  if (!std::isfinite(eps)) return eps;
  char buf[64];
  // to_chars/from_chars rather than snprintf/stod: the same digits as "%.10g", in any locale.
  const auto w = std::to_chars(buf, buf + sizeof buf, eps, std::chars_format::general,
                               std::clamp(significantDigits, 1, 17));
  double v = eps;
  std::from_chars(buf, w.ptr, v);
  return v;
}

std::string toString(ToleranceStatus s) {
  switch (s) {
    case ToleranceStatus::kBisected:
      return "bisected";
    case ToleranceStatus::kAllPass:
      return "all_pass";
    case ToleranceStatus::kNonePass:
      return "none_pass";
  }
  return "?";
}

int bisectionStepsNeeded(const std::vector<double>& grid, double resolution) {
  int steps = 0;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    int k = 0;
    // Halve as midpoint() does; the printable rounding of a probe moves it by 1e-10 relative.
    for (double w = grid[i] - grid[i - 1]; w > resolution && k < 1100; w *= 0.5) ++k;
    steps = std::max(steps, k);
  }
  return steps;
}

ToleranceSearch::ToleranceSearch(std::vector<double> grid, double resolution, int maxSteps,
                                 int probeDigits)
    : grid_(std::move(grid)),
      gridResult_(grid_.size(), -1),
      resolution_(resolution),
      maxSteps_(maxSteps),
      probeDigits_(probeDigits) {
  if (grid_.empty()) throw std::invalid_argument("ToleranceSearch: empty eps grid");
  if (!(resolution_ > 0) || !std::isfinite(resolution_))
    throw std::invalid_argument("ToleranceSearch: resolution must be finite and > 0");
  if (maxSteps_ < 0) throw std::invalid_argument("ToleranceSearch: maxSteps must be >= 0");
  if (probeDigits_ < 0 || probeDigits_ > 17)
    throw std::invalid_argument("ToleranceSearch: probeDigits must be in [0, 17]");
  for (double& eps : grid_) {
    if (!std::isfinite(eps) || eps < 0)
      throw std::invalid_argument("ToleranceSearch: grid eps must be finite and >= 0");
    if (probeDigits_ > 0) eps = roundToPrintable(eps, probeDigits_);
  }
  // Checked after rounding: two grid eps printing alike would name the same trials.
  if (std::adjacent_find(grid_.begin(), grid_.end(), std::greater_equal<>()) != grid_.end())
    throw std::invalid_argument("ToleranceSearch: grid eps must be strictly ascending");
}

std::vector<double> ToleranceSearch::pendingGrid() const {
  std::vector<double> pending;
  for (std::size_t i = 0; i < grid_.size(); ++i)
    if (gridResult_[i] < 0) pending.push_back(grid_[i]);
  return pending;
}

bool ToleranceSearch::gridComplete() const {
  return std::find(gridResult_.begin(), gridResult_.end(), -1) == gridResult_.end();
}

std::optional<double> ToleranceSearch::midpoint() const {
  if (!bisecting_ || est_.bisectionSteps >= maxSteps_) return std::nullopt;
  const double lo = est_.epsPass, hi = *est_.epsFail;
  if (hi - lo <= resolution_) return std::nullopt;
  double mid = 0.5 * (lo + hi);
  if (probeDigits_ > 0) mid = roundToPrintable(mid, probeDigits_);
  // A bracket narrower than the printed digits cannot be split any further.
  if (!(lo < mid && mid < hi)) return std::nullopt;
  return mid;
}

std::optional<double> ToleranceSearch::nextProbe() const {
  for (std::size_t i = 0; i < grid_.size(); ++i)
    if (gridResult_[i] < 0) return grid_[i];
  return midpoint();
}

void ToleranceSearch::record(double eps, bool pass) {
  if (probeDigits_ > 0) eps = roundToPrintable(eps, probeDigits_);
  if (!gridComplete()) {
    const auto it = std::find(grid_.begin(), grid_.end(), eps);
    if (it == grid_.end())
      throw std::invalid_argument("ToleranceSearch: eps is not on the grid, which is incomplete");
    int& slot = gridResult_[static_cast<std::size_t>(it - grid_.begin())];
    if (slot >= 0) throw std::invalid_argument("ToleranceSearch: grid eps recorded twice");
    slot = pass ? 1 : 0;
    if (gridComplete()) startBisection();
    return;
  }
  const std::optional<double> mid = midpoint();
  if (!mid || eps != *mid)
    throw std::invalid_argument("ToleranceSearch: eps is not the pending bisection probe");
  (pass ? est_.epsPass : *est_.epsFail) = eps;
  est_.epsStar = est_.epsPass;
  ++est_.bisectionSteps;
}

void ToleranceSearch::startBisection() {
  const auto fail = std::find(gridResult_.begin(), gridResult_.end(), 0);
  if (fail == gridResult_.end()) {
    est_.status = ToleranceStatus::kAllPass;
    est_.epsStar = est_.epsPass = est_.gridPass = grid_.back();
    return;
  }
  const auto f = static_cast<std::size_t>(fail - gridResult_.begin());
  est_.gridFail = est_.epsFail = grid_[f];
  const auto again = std::find(fail, gridResult_.end(), 1);
  if (again != gridResult_.end())
    est_.gridRecovery = grid_[static_cast<std::size_t>(again - gridResult_.begin())];
  if (f == 0) {
    est_.status = ToleranceStatus::kNonePass;
    return;  // eps* = 0 and the bracket [0, first grid eps], as initialised
  }
  est_.status = ToleranceStatus::kBisected;
  est_.epsStar = est_.epsPass = est_.gridPass = grid_[f - 1];
  bisecting_ = true;
}

ToleranceEstimate ToleranceSearch::result() const {
  if (!done()) throw std::logic_error("ToleranceSearch: result() before the search is done");
  return est_;
}

}  // namespace hb
