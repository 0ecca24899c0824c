// TrialRecord: one finished trial of a suite as it is stored - its key, seed, start, outcome and
// measurements - and TrialJournal, the append-only file that makes a suite resumable.
//
// The journal (DIR/journal.csv) receives whole lines, in completion order, a batch at a time,
// each batch written with one write() and fsync'ed. A run that dies (Ctrl-C, kill -9, power loss)
// leaves at most a torn last line, which the next run cuts off before appending; every complete
// line is a finished trial and is never run again. trials.csv is made from the journal, sorted,
// so its bytes do not depend on completion order (threads, shards).
//
// Each row ends with a checksum column: the first 16 hex digits of the SHA-256 of the row before
// it (",checksum" and the newline excluded). A complete row whose checksum does not match was
// changed after it was written (edited by hand, damaged) and is refused with its file and line;
// results are never made from it. A torn last line (no newline) is not checked: it is cut.
#pragma once

#include <cstddef>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hb {

// A journal larger than this is refused unread (1e6 trials, the suite limit, take about 250 MB).
inline constexpr std::size_t kMaxJournalBytes = std::size_t{1} << 30;

struct TrialRecord {
  std::string env, contender, family, startSet, start, noise;
  double eps = 0.0;
  int index = 0;
  std::uint64_t seed = 0;
  double x0 = 0.0, y0 = 0.0;  // the start set's point (m): the decision point at t = 0
  std::string outcome;
  bool success = false;
  double time = 0.0;  // s: time to target when reached, else the final time
  int jumps = 0;
  double pathLength = 0.0;    // m travelled
  double minClearance = 0.0;  // m; NaN on maps without obstacles
  std::string planStatus;     // ompl contenders: exact | approximate | none; else empty
  double planLength = 0.0, planningTime = 0.0, simplificationTime = 0.0;
  int planStates = 0, replans = 0, homotopySwitches = 0;
  bool planCapped = false;  // a plan hit its wall-clock cap: this trial is not reproducible
  std::string plant;        // the vehicle's plant (plants/plant_registry.hpp)
  std::string startState;   // every component of the start state, space-separated
  std::string finalState;   // every component of the final state, space-separated
  double wallTime = 0.0;    // s, the whole trial (planning and simulation)

  std::string key() const;  // as trialKey()
};

// The deterministic columns of trials.csv (no id) and the row for one record.
const std::string& trialColumns();
std::string trialRow(const TrialRecord& r);
// timings.csv columns after the id: planning_time, simplification_time, wall_time.
std::string timingRow(const TrialRecord& r);

// A journal as read: the records by key, and the line each one is on (the header is line 1).
struct JournalRows {
  std::map<std::string, TrialRecord> records;
  std::map<std::string, int> lines;
};

class TrialJournal {
 public:
  // Opens (creating if needed) DIR/journal.csv, cuts a torn last line, reads every record.
  // Throws UsageError `FILE:LINE: ...` for a complete line that is malformed or fails its
  // checksum (before anything is cut), std::runtime_error when the file is locked.
  // With `discard` the file is emptied (under the lock) instead of read: the run starts over.
  explicit TrialJournal(const std::filesystem::path& file, bool discard = false);
  ~TrialJournal();
  TrialJournal(const TrialJournal&) = delete;
  TrialJournal& operator=(const TrialJournal&) = delete;

  const std::map<std::string, TrialRecord>& records() const { return records_; }
  // The line of each record read when the journal was opened (appended ones are not listed).
  const std::map<std::string, int>& lines() const { return lines_; }
  bool contains(const std::string& key) const { return records_.count(key) > 0; }
  // Appends the batch with one write() and fsync(); duplicates of recorded keys are dropped.
  void append(const std::vector<TrialRecord>& batch);
  // Discards every record (the file keeps its lock and restarts with its header).
  void clear();

  // Reads a journal without opening it for writing (merge); throws as the constructor does.
  static JournalRows read(const std::filesystem::path& file);
  // True when a run (or merge) holds the journal's lock: it is writing that directory now.
  // Takes and drops a shared lock on a read-only descriptor, so it writes nothing.
  static bool isLocked(const std::filesystem::path& file);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::map<std::string, TrialRecord> records_;
  std::map<std::string, int> lines_;
};

}  // namespace hb
