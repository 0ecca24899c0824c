// The suite runner (see suite_runner.hpp).
#include "suite/suite_runner.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "environments/yaml_fields.hpp"  // kMaxFileBytes
#include "experiment/result_writer.hpp"
#include "experiment/trial.hpp"
#include "suite/input_identity.hpp"
#include "suite/shard_assignment.hpp"
#include "suite/suite_results.hpp"

namespace hb {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// --out must be a directory we can create or use; say so with the option's name, not as a raw
// filesystem error, before anything is written.
void checkOutDir(const fs::path& out) {
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw UsageError("--out: " + out.string() + " exists and is not a directory");
  // An existing directory must take new files too (read-only mount, immutable, /proc/self).
  if (fs::exists(st) && ::access(out.c_str(), W_OK | X_OK) != 0)
    throw UsageError("--out: cannot write in " + out.string());
  // A FIFO or directory planted as the journal is refused before it is sized or opened.
  const fs::path journal = out / "journal.csv";
  const fs::file_status js = fs::status(journal, ec);
  if (fs::exists(js) && !fs::is_regular_file(js))
    throw UsageError("--out: " + journal.string() + ": not a regular file");
  if (fs::exists(st)) return;
  fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  while (!fs::exists(parent, ec) && parent.has_parent_path() && parent != parent.parent_path())
    parent = parent.parent_path();
  if (fs::exists(parent, ec) && !fs::is_directory(parent, ec))
    throw UsageError("--out: " + parent.string() + " is not a directory");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw UsageError("--out: cannot create " + out.string() + " (" + parent.string() +
                     " is not writable)");
}

// What makes an existing DIR unusable for this run (empty: nothing); read-only.
std::string changedInputs(const SuiteSpec& spec, const RunOptions& o, const InputIdentity& now) {
  const fs::path copy = o.out / "suite.yaml", inputs = o.out / "inputs.json";
  if (fs::exists(copy) && readInputFileOrRefuse(copy, kMaxFileBytes) != spec.text)
    return "the suite file changed (" + copy.string() + " differs from " + spec.file + ")";
  if (fs::exists(inputs)) {
    const InputIdentity was =
        InputIdentity::fromJson(readInputFileOrRefuse(inputs, kMaxFileBytes), inputs.string());
    if (const auto d = was.differenceTo(now)) return *d + " since this run started";
  } else if (fs::exists(o.out / "journal.csv") && fs::file_size(o.out / "journal.csv") > 0) {
    return "it holds trials without an inputs.json (an older hybridbench): they cannot be checked";
  }
  return {};
}

// DIR belongs to one suite with one set of inputs (suite.yaml, inputs.json) and one shard. A
// change of inputs refuses the run, or with --on-change restart discards the old trials (under
// the journal's lock, so a run still writing the directory is never cut).
std::unique_ptr<TrialJournal> prepareDir(const SuiteSpec& spec, const RunOptions& o,
                                         const std::vector<const TrialGroup*>& groups) {
  checkOutDir(o.out);
  const InputIdentity now = identifyInputs(spec, o.program);
  const std::string changed = changedInputs(spec, o, now);
  if (!changed.empty() && !o.restartOnChange)
    throw UsageError(o.out.string() + ": " + changed +
                     "; resume with the same inputs, use a new --out, or --on-change restart");
  const fs::path shard = o.out / "shard.txt";
  const std::string mine = std::to_string(o.shard) + "/" + std::to_string(o.shards) + "\n";
  if (changed.empty() && fs::exists(shard) && readInputFileOrRefuse(shard, kMaxFileBytes) != mine) {
    std::string theirs = readInputFileOrRefuse(shard, kMaxFileBytes);
    theirs = theirs.substr(0, theirs.find('\n'));
    throw UsageError(o.out.string() + ": holds shard " + theirs + " of this suite, not --shard " +
                     mine.substr(0, mine.size() - 1));
  }
  try {
    fs::create_directories(o.out);
  } catch (const fs::filesystem_error& e) {
    throw UsageError("--out: cannot create " + o.out.string() + ": " + e.code().message());
  }
  // Inputs changed (and --on-change restart): the old journal is discarded before it is read,
  // so one written by an older hybridbench, in other columns, does not stop the restart.
  auto journal = std::make_unique<TrialJournal>(o.out / "journal.csv", !changed.empty());
  // Checked before the directory's files are rewritten: a refused resume leaves it as it was.
  checkJournalKeys(spec, groups, journal->records(), journal->lines(), o.out / "journal.csv",
                   mine.substr(0, mine.size() - 1));
  if (!changed.empty()) {
    std::fprintf(stderr, "%s: %s: starting over (--on-change restart)\n", o.out.c_str(),
                 changed.c_str());
    journal->clear();
    fs::remove_all(o.out / "arcs");
  }
  writeFileAtomically(o.out / "suite.yaml", spec.text);
  writeFileAtomically(o.out / "inputs.json", now.toJson());
  writeFileAtomically(shard, mine);
  // merge resolves the suite's relative map paths from here.
  writeFileAtomically(o.out / "source.txt",
                      fs::absolute(spec.file).lexically_normal().string() + "\n");
  return journal;
}

std::string arcPath(const TrialTask& t) {
  const TrialGroup& g = *t.group;
  std::string name = g.starts[static_cast<std::size_t>(t.start)].name;
  name += "__";
  name += g.noise->spec.kind;
  name += "__";
  name += formatNumber(t.eps);
  name += ".csv";
  return (fs::path("arcs") / g.env->spec->name / g.contender->name / g.startSet->name / name)
      .string();
}

// A state's components separated by spaces, %.10g (a CSV field without commas).
std::string stateText(const Vec& x) {
  std::string s;
  char buf[32];
  for (int i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.10g", x[i]);
    s += (i ? " " : "") + std::string(buf);
  }
  return s;
}

}  // namespace

TrialRecord runSuiteTrial(const SuiteSpec& spec, const TrialTask& t, const fs::path& dir) {
  const TrialGroup& g = *t.group;
  const NamedPoint& start = g.starts[static_cast<std::size_t>(t.start)];
  TrialSpec ts;
  ts.start = g.problem->startState(start.x);
  ts.noise = g.noiseSpec;
  ts.noise.eps = t.eps;
  ts.simulation = spec.simulation;
  ts.simulation.recordArc = t.recordArc;
  ts.simulation.recordEvery = spec.arcs.every;
  ts.goalRadius = spec.goalRadius;
  ts.seed = t.seed;
  const auto t0 = Clock::now();
  const TrialResult r = runTrial(*g.problem, ts);
  TrialRecord rec;
  rec.wallTime = std::chrono::duration<double>(Clock::now() - t0).count();
  rec.env = g.env->spec->name, rec.contender = g.contender->name, rec.family = g.family;
  rec.startSet = g.startSet->name, rec.start = start.name, rec.noise = g.noise->spec.kind;
  rec.eps = t.eps, rec.index = t.index, rec.seed = t.seed;
  rec.x0 = start.x[0], rec.y0 = start.x[1];
  rec.plant = g.problem->vehicle.plant;
  rec.startState = stateText(ts.start);
  rec.finalState = stateText(r.sim.x);
  rec.outcome = std::string(toString(r.sim.outcome));
  rec.success = r.sim.outcome == Outcome::kReached;
  rec.time = r.sim.t, rec.jumps = r.sim.j, rec.pathLength = r.sim.stats.pathLength;
  rec.minClearance = r.sim.minTerminalValue.size() > 1 ? r.sim.minTerminalValue[1] : std::nan("");
  if (r.plan) {
    rec.planStatus = r.plan->status, rec.planLength = r.plan->pathLength;
    rec.planStates = r.plan->numStates, rec.replans = r.plan->replans;
    rec.homotopySwitches = r.plan->homotopySwitches;
    rec.planCapped = r.plan->timeCapHit;
    rec.planningTime = r.plan->planningTime, rec.simplificationTime = r.plan->simplificationTime;
  }
  if (t.recordArc) {
    const fs::path p = dir / arcPath(t);
    fs::create_directories(p.parent_path());
    writeFileAtomically(p, arcCsv(r.sim.arc, *g.problem->plant));
  }
  return rec;
}

namespace {

// Trials done, rate and ETA on stderr: redrawn in place on a terminal, a line every 10 s (and at
// the end of each phase) otherwise, so logs of batch jobs stay short.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(::isatty(2) == 1) {}
  void phase(std::string name, long total) {
    name_ = std::move(name), total_ = total, done_ = 0, start_ = Clock::now(), last_ = {};
  }
  void update(long done, bool final = false) {
    done_ = done;
    if (!enabled_ || total_ == 0) return;
    const auto now = Clock::now();
    if (!final && now - last_ < (tty_ ? std::chrono::milliseconds(200) : std::chrono::seconds(10)))
      return;
    last_ = now;
    const double secs = std::chrono::duration<double>(now - start_).count();
    const double rate = secs > 0 ? done_ / secs : 0.0;
    const long eta = rate > 0 ? std::lround((total_ - done_) / rate) : 0;
    const int width = 30;
    const int filled = static_cast<int>(width * done_ / total_);
    std::fprintf(stderr, "%s%-12s [%s%s] %ld/%ld trials  %.1f/s  ETA %ld:%02ld%s", tty_ ? "\r" : "",
                 name_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done_, total_, rate, eta / 60, eta % 60,
                 tty_ && !final ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  std::string name_;
  long total_ = 0, done_ = 0;
  Clock::time_point start_, last_;
};

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs the tasks the journal does not hold on `threads` threads; the calling thread appends
// finished trials to the journal in batches (whatever finished since the last append, waking
// at least every 0.25 s) and draws the progress.
long runTasks(const SuiteSpec& spec, const std::vector<TrialTask>& tasks, TrialJournal& journal,
              const RunOptions& o, Progress& progress, const std::string& phase) {
  std::vector<const TrialTask*> todo;
  for (const TrialTask& t : tasks)
    if (!journal.contains(t.key)) todo.push_back(&t);
  if (todo.empty()) return 0;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;
  std::condition_variable cv;
  std::vector<TrialRecord> pending;
  std::exception_ptr error;
  auto work = [&] {
    for (std::size_t i; !stop && (i = next++) < todo.size();) {
      try {
        TrialRecord r = runSuiteTrial(spec, *todo[i], o.out);
        std::lock_guard lock(m);
        pending.push_back(std::move(r));
      } catch (const std::exception& e) {
        std::lock_guard lock(m);  // name the trial: the message is all the user gets
        if (!error)
          error = std::make_exception_ptr(std::runtime_error(todo[i]->key + ": " + e.what()));
        stop = true;
      }
      cv.notify_one();
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(threadCount(o.threads), static_cast<int>(todo.size()));
  for (int k = 0; k < n; ++k) pool.emplace_back(work);
  long written = 0;
  progress.phase(phase, static_cast<long>(todo.size()));
  try {
    while (true) {
      std::vector<TrialRecord> batch;
      {
        std::unique_lock lock(m);
        cv.wait_for(lock, std::chrono::milliseconds(250));
        batch.swap(pending);
      }
      journal.append(batch);
      written += static_cast<long>(batch.size());
      progress.update(written);
      if (written == static_cast<long>(todo.size()) || stop) break;
    }
  } catch (...) {  // a failed append (disk full): stop the workers before reporting it
    stop = true;
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  std::vector<TrialRecord> rest;
  rest.swap(pending);
  journal.append(rest);
  written += static_cast<long>(rest.size());
  progress.update(written, true);
  if (error) std::rethrow_exception(error);
  return written;
}

}  // namespace

void checkJournalKeys(const SuiteSpec& spec, const std::vector<const TrialGroup*>& groups,
                      const std::map<std::string, TrialRecord>& records,
                      const std::map<std::string, int>& lines, const fs::path& file,
                      const std::string& shard) {
  std::set<std::string> planned;
  for (const TrialGroup* g : groups) planned.merge(recordableKeys(spec, *g, records));
  const std::string* first = nullptr;  // the unplanned row of the lowest line
  int line = 0;
  for (const auto& [key, r] : records) {
    if (planned.count(key)) continue;
    const auto at = lines.find(key);
    const int n = at == lines.end() ? 0 : at->second;
    if (!first || n < line) first = &key, line = n;
  }
  const std::string of = shard == "0/1" ? "this suite" : "shard " + shard + " of this suite";
  if (first)
    throw UsageError(file.string() + ":" + std::to_string(line) + ": key: not a trial of " + of +
                     ": " + *first);
}

RunReport runSuite(const SuiteSpec& spec, const SuitePlan& plan, const RunOptions& o) {
  const auto t0 = Clock::now();
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw UsageError("--shard: must be I/N with 0 <= I < N");
  const std::vector<const TrialGroup*> mine = shardGroups(spec, plan, o.shard, o.shards);
  const std::unique_ptr<TrialJournal> journalFile = prepareDir(spec, o, mine);
  TrialJournal& journal = *journalFile;
  RunReport report;
  report.trialsResumed = static_cast<long>(journal.records().size());
  Progress progress(o.progress);

  std::vector<TrialTask> tasks;
  for (const TrialGroup* g : mine)
    for (double eps : g->zeroNoise() ? std::vector<double>{0.0} : spec.eps)
      for (TrialTask& t : groupTasks(spec, *g, eps)) tasks.push_back(std::move(t));
  report.trialsRun += runTasks(spec, tasks, journal, o, progress, "grid");
  for (int round = 1;; ++round) {
    tasks.clear();
    for (const TrialGroup* g : mine) {
      if (g->zeroNoise()) continue;
      const GroupTolerance s = replayTolerance(spec, *g, journal.records());
      if (const auto probe = s.nextProbe())
        for (TrialTask& t : groupTasks(spec, *g, *probe)) tasks.push_back(std::move(t));
    }
    if (tasks.empty()) break;
    report.trialsRun +=
        runTasks(spec, tasks, journal, o, progress, "bisection " + std::to_string(round));
  }
  report.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ResultContext ctx;
  ctx.wallSeconds = report.wallSeconds;
  ctx.trialsRun = report.trialsRun;
  ctx.threads = threadCount(o.threads);
  ctx.shards = {std::to_string(o.shard) + "/" + std::to_string(o.shards)};
  report.trialsTotal = writeSuiteResults(plan, mine, journal.records(), o.out, ctx);
  return report;
}

}  // namespace hb
