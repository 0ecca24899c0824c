// SuiteRunner: runs a planned suite into a result directory - every trial of the grid phase,
// then the bisection probes of the noise-tolerance search, on a pool of threads - skipping the
// trials its journal already holds, and writes the result files at the end (suite_results.hpp).
//
// Determinism: a trial's seed comes from the suite seed and its key, trials do not share state,
// and result files are sorted, so the files do not depend on the thread count or on how often the
// run was interrupted. A shard (--shard I/N) runs the groups shard_assignment.hpp deals it
// (balanced by estimated cost); merging the shards' journals gives the files of the unsharded run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "suite/suite_plan.hpp"
#include "suite/trial_record.hpp"

namespace hb {

struct RunOptions {
  std::filesystem::path out;
  int threads = 0;  // 0 = all hardware threads
  int shard = 0, shards = 1;
  bool progress = true;  // progress on stderr: a bar on a terminal, periodic lines otherwise
  // When DIR holds trials of other inputs (suite, maps, program: see input_identity.hpp): false
  // refuses the run (UsageError naming what changed), true discards them and starts over.
  bool restartOnChange = false;
  std::filesystem::path program;  // the executable whose bytes identify the program (default:
                                  // this process's own)
};

struct RunReport {
  long trialsRun = 0;      // by this invocation
  long trialsResumed = 0;  // found in the journal and not run again
  long trialsTotal = 0;    // in the result files
  double wallSeconds = 0.0;
};

// One trial of a task, as the runner records it (its arc written under DIR when selected).
TrialRecord runSuiteTrial(const SuiteSpec& spec, const TrialTask& task,
                          const std::filesystem::path& dir);

// Throws UsageError `FILE:LINE: key: ...` for the first row (by line) of a journal whose trial is
// not one that `groups` can have recorded (recordableKeys in result_aggregation.hpp): a row the
// plan never runs, which would count as resumed and enter the results. `shard` is "I/N".
void checkJournalKeys(const SuiteSpec& spec, const std::vector<const TrialGroup*>& groups,
                      const std::map<std::string, TrialRecord>& records,
                      const std::map<std::string, int>& lines, const std::filesystem::path& file,
                      const std::string& shard);

// Throws UsageError when DIR holds another shard's results, rows outside this shard's plan, or
// results of other inputs (unless restartOnChange), or --out cannot be a directory.
RunReport runSuite(const SuiteSpec& spec, const SuitePlan& plan, const RunOptions& options);

}  // namespace hb
