// Aggregation of a suite's trial records (the journal) by its plan: the records of each group by
// eps, the counts and means of a cell, the tolerance search replayed per group, and the vehicle of
// each environment. What every result file is written from; times in seconds, lengths in metres.
#pragma once

#include <array>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/tolerance_search.hpp"
#include "core/outcome.hpp"
#include "plants/vehicle_spec.hpp"
#include "suite/suite_plan.hpp"
#include "suite/trial_record.hpp"

namespace hb {

using RecordMap = std::map<std::string, TrialRecord>;

// The success count of a group at one eps, or nothing when some of its trials are not recorded.
// With `only`, just the trials of the starts it marks (one flag per start of the group).
struct CellCount {
  int trials = 0, successes = 0;
};
std::optional<CellCount> cellCount(const SuiteSpec& spec, const TrialGroup& g, double eps,
                                   const RecordMap& records,
                                   const std::vector<char>* only = nullptr);

// Which starts of a noisy group its contender reaches without noise: those whose every trial in
// the group's zero-noise twin (TrialGroup::nominal, matched by start name) succeeded. Nothing while
// one of those trials is not recorded, or when the group has no twin.
std::optional<std::vector<char>> nominalStarts(const SuiteSpec& spec, const TrialGroup& g,
                                               const RecordMap& records);

// A noisy group's tolerance search replayed over the records. It is scored over the nominal
// starts only: at each eps the success rate among the trials of the starts that succeed without
// noise must meet the threshold. A contender is thus measured against what it achieves itself,
// and a start it fails anyway cannot count as a noise-induced failure (nor can its failure make
// the tolerance 0). The grid first, then each bisection probe whose trials are all recorded.
struct GroupTolerance {
  ToleranceSearch search;
  std::optional<std::vector<char>> nominal;  // known once the zero-noise twin is recorded
  int nominalCount = 0;                      // starts marked in `nominal`
  // Nothing to run while the nominal starts are unknown, or when there are none.
  std::optional<double> nextProbe() const;
  bool done() const;  // the search finished, or there is no nominal start to score
  bool noNominal() const { return nominal && nominalCount == 0; }
};
GroupTolerance replayTolerance(const SuiteSpec& spec, const TrialGroup& g,
                               const RecordMap& records);

// The keys of every trial a run of `g` can have recorded so far: the whole eps grid (eps 0 for
// zero noise) and each bisection probe the search replayed over `records` reaches, the last one
// perhaps in part. A journal row outside them is not one of the plan's trials.
std::set<std::string> recordableKeys(const SuiteSpec& spec, const TrialGroup& g,
                                     const RecordMap& records);

// The pieces the result writers share (suite/csv_results, markdown_summary, ompl_export,
// manifest); not an interface for callers outside suite/.
namespace results {

// The records of each group, by eps (ascending), in task order within an eps.
struct GroupRows {
  const TrialGroup* group;
  std::map<double, std::vector<const TrialRecord*>> byEps;
};

// The rows of `groups`, in plan order.
std::vector<GroupRows> collect(const SuiteSpec& spec, const std::vector<const TrialGroup*>& groups,
                               const RecordMap& records);

// Counts and sums of one cell (a group at one eps): successes, outcome counts, and the sums of
// time and path length over successes and of min clearance over finite values.
struct Cell {
  int trials = 0, successes = 0;
  std::array<int, std::size(kAllOutcomes)> counts{};
  double time = 0, path = 0, clearance = 0;
  int clearanceN = 0;
};

Cell cellOf(const std::vector<const TrialRecord*>& rows);

// One row of tolerance.csv: a noisy group's search result ("incomplete" while a probe is
// missing, "no_nominal" when no start succeeds without noise), its trials per eps, its nominal
// starts, and the (nominal) counts at the bracket's ends.
struct ToleranceRow {
  const TrialGroup* group = nullptr;
  std::string status = "incomplete";
  ToleranceEstimate est;
  int perEps = 0;
  int starts = 0, nominalStarts = 0;
  CellCount atPass, atFail;  // at est.epsPass (empty when it is 0) and est.epsFail
  // The least eps* over the cell's worst-case models (every noise model but the random ones),
  // and the model that sets it; empty until all of them are done.
  std::string worstModel;
  ToleranceEstimate worst;
};

std::vector<ToleranceRow> tolerances(const SuiteSpec& spec, const std::vector<GroupRows>& all,
                                     const RecordMap& records);

// Every contender of an environment's cells drives the same vehicle (its plant saturates u).
std::map<std::string, VehicleSpec> vehicles(const SuitePlan& plan);

}  // namespace results
}  // namespace hb
