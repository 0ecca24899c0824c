// `hybridbench run | merge | plot` (see suite_commands.hpp).
#include "bench/cli/suite_commands.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <tuple>

#include "bench/cli/slurm_command.hpp"
#include "core/errors.hpp"
#include "core/input_file.hpp"
#include "core/limits.hpp"
#include "environments/yaml_fields.hpp"
#include "experiment/result_writer.hpp"
#include "suite/input_identity.hpp"
#include "suite/shard_assignment.hpp"
#include "suite/suite_results.hpp"
#include "suite/suite_runner.hpp"

#ifndef HB_SOURCE_DIR
#define HB_SOURCE_DIR "."
#endif

extern char** environ;

namespace hb {

namespace {

namespace fs = std::filesystem;

// File errors of suites and maps are usage errors: one line, exit 2, nothing written.
template <class F>
auto asUsage(F&& f) {
  try {
    return f();
  } catch (const FileError& e) {
    throw UsageError(e.what());
  }
}

// I/N in plain decimal digits, 0 <= I < N <= 100000 (no sign, no overflow: std::from_chars).
std::pair<int, int> parseShard(const std::string& s) {
  const auto fail = [&] {
    throw UsageError("--shard: must be I/N with 0 <= I < N <= 100000 (got '" + s + "')");
  };
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) fail();
  const auto number = [&](std::size_t from, std::size_t to) {
    int v = -1;
    const char* first = s.data() + from;
    const char* last = s.data() + to;
    if (first == last || *first < '0' || *first > '9') fail();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last) fail();
    return v;
  };
  const int i = number(0, slash), n = number(slash + 1, s.size());
  if (n < 1 || n > 100000 || i >= n) fail();
  return {i, n};
}

// Runs results/plot_suite.py on DIR as an argument vector (fork + exec, no shell): a directory
// name is data, never a command. Returns the script's exit code (127: it could not start).
int plot(const fs::path& dir, int dpi) {
  const std::string script = std::string(HB_SOURCE_DIR) + "/results/plot_suite.py";
  std::vector<std::string> args = {"/usr/bin/python3", script, dir.string()};
  if (dpi > 0) args.insert(args.end(), {"--dpi", std::to_string(dpi)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "plot: cannot start %s\n", argv[0]);
    return 127;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The shard directories of a merge, checked before anything is written: each one a finished or
// interrupted run directory of the same suite, on the same inputs.
struct ShardDir {
  fs::path dir;
  int index = 0, count = 0;
  InputIdentity inputs;
};

// What merge leaves in its --out: the mark that it made the directory (a shard's has shard.txt).
constexpr const char* kMergedMark = "merged.txt";

std::string firstLine(const fs::path& p) {
  const std::string text = readInputFileOrRefuse(p, kMaxFileBytes);
  return text.substr(0, text.find('\n'));
}

ShardDir readShardDir(const std::string& d) {
  ShardDir s;
  s.dir = d;
  if (fs::is_regular_file(s.dir / kMergedMark) && !fs::exists(s.dir / "shard.txt"))
    throw UsageError(d + ": a merge's result directory, not a shard of a run");
  for (const char* f : {"suite.yaml", "source.txt", "shard.txt", "inputs.json", "journal.csv"})
    if (!fs::is_regular_file(s.dir / f))
      throw UsageError(d + ": not a suite result directory (no " + f + ")");
  std::tie(s.index, s.count) = parseShard(firstLine(s.dir / "shard.txt"));
  s.inputs = InputIdentity::fromJson(readInputFileOrRefuse(s.dir / "inputs.json", kMaxFileBytes),
                                     (s.dir / "inputs.json").string());
  return s;
}

// The shard directories named, each a shard of the same suite and inputs, every shard once.
std::vector<ShardDir> readShardDirs(const std::vector<std::string>& dirs) {
  std::vector<ShardDir> shards;
  std::set<int> seen;
  for (const std::string& d : dirs) {
    shards.push_back(readShardDir(d));
    const ShardDir& s = shards.back();
    const ShardDir& first = shards.front();
    if (readInputFileOrRefuse(s.dir / "suite.yaml", kMaxFileBytes) !=
        readInputFileOrRefuse(first.dir / "suite.yaml", kMaxFileBytes))
      throw UsageError(d + ": holds another suite's results than " + dirs.front());
    if (s.count != first.count)
      throw UsageError(d + ": a shard of " + std::to_string(s.count) + ", not of " +
                       std::to_string(first.count));
    if (const auto diff = first.inputs.differenceTo(s.inputs))
      throw UsageError(d + ": ran on other inputs than " + dirs.front() + ": " + *diff);
    if (!seen.insert(s.index).second)
      throw UsageError(d + ": shard " + std::to_string(s.index) + " given twice");
  }
  const int count = shards.front().count;
  if (static_cast<int>(seen.size()) != count)
    throw UsageError("merge: got " + std::to_string(seen.size()) + " of " + std::to_string(count) +
                     " shards");
  return shards;
}

// The shard that `out` is, or lies inside. Paths are compared as the directories they name
// (symlinks resolved, then device and inode: fs::equivalent), so no spelling of a shard's path
// - relative, through a symlink, with `..` - gets past.
const ShardDir* enclosingShard(const fs::path& out, const std::vector<ShardDir>& shards) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(out, ec), ec);
  if (ec) p = fs::absolute(out, ec).lexically_normal();
  for (;; p = p.parent_path()) {
    for (const ShardDir& s : shards)
      if (fs::equivalent(p, s.dir, ec)) return &s;
    if (p == p.parent_path()) return nullptr;
  }
}

// merge writes only into a new (or empty) directory or one an earlier merge made (kMergedMark;
// its inputs are compared once they are known): never into a shard it reads or a directory
// inside one, a run's directory of any suite (shard.txt, journal.csv), or one a live run or
// merge holds (the journal's lock). All before anything is written, so a refusal leaves every
// directory as it was.
void checkMergeOut(const fs::path& out, const std::vector<ShardDir>& shards) {
  const std::string o = "--out: " + out.string();
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw UsageError(o + " exists and is not a directory");
  if (const ShardDir* s = enclosingShard(out, shards))
    throw UsageError(o + (fs::equivalent(out, s->dir, ec) ? " is" : " is inside") +
                     " the shard directory " + s->dir.string() + " being merged");
  if (!fs::exists(st)) return;
  if (TrialJournal::isLocked(out / "journal.csv"))
    throw UsageError(o + " is being written by a running hybridbench (its journal is locked)");
  if (fs::exists(out / "shard.txt"))
    throw UsageError(o + " holds shard " + firstLine(out / "shard.txt") +
                     " of a suite run; use a new --out");
  if (fs::exists(out / kMergedMark)) return;
  if (fs::exists(out / "journal.csv"))
    throw UsageError(o + " holds the journal of another run; use a new --out");
  if (!fs::is_empty(out, ec))
    throw UsageError(o + " is not empty and not a merge's; use a new --out");
}

// An earlier merge's --out is reused only for the same inputs (the same suite, maps, program).
void checkMergeOutInputs(const fs::path& out, const InputIdentity& now) {
  if (!fs::exists(out / "journal.csv")) return;
  if (!fs::is_regular_file(out / "inputs.json"))
    throw UsageError("--out: " + out.string() + " holds trials of unknown inputs; use a new --out");
  const InputIdentity was = InputIdentity::fromJson(
      readInputFileOrRefuse(out / "inputs.json", kMaxFileBytes), (out / "inputs.json").string());
  if (const auto diff = was.differenceTo(now))
    throw UsageError("--out: " + out.string() + " holds results of other inputs: " + *diff);
}

// The shards' journals combined. Each row must be a trial its shard can have run: a row of
// another key (added by hand, or another suite's) is refused with its file and line.
RecordMap readJournals(const SuiteSpec& spec, const SuitePlan& plan,
                       const std::vector<ShardDir>& shards) {
  RecordMap records;
  for (const ShardDir& s : shards) {
    const fs::path file = s.dir / "journal.csv";
    const JournalRows rows = TrialJournal::read(file);
    checkJournalKeys(spec, shardGroups(spec, plan, s.index, s.count), rows.records, rows.lines,
                     file, std::to_string(s.index) + "/" + std::to_string(s.count));
    for (const auto& [k, r] : rows.records) records.emplace(k, r);
  }
  return records;
}

// The merge's files in `out`: its mark first (so an interrupted merge can be run again into the
// same directory), then, under the journal's lock, the inputs, arcs and the combined journal.
void writeMerged(const fs::path& out, const std::vector<ShardDir>& shards, const std::string& text,
                 const std::string& source, const InputIdentity& now, const RecordMap& records) {
  try {
    fs::create_directories(out);
  } catch (const fs::filesystem_error& e) {
    throw UsageError("--out: cannot create " + out.string() + ": " + e.code().message());
  }
  std::string mark;
  for (int i = 0; i < shards.front().count; ++i)
    mark += (i ? " " : "") + std::to_string(i) + "/" + std::to_string(shards.front().count);
  writeFileAtomically(out / kMergedMark, mark + "\n");
  TrialJournal journal(out / "journal.csv", true);  // rewritten whole: the shards' union
  writeFileAtomically(out / "inputs.json", now.toJson());
  for (const ShardDir& s : shards)
    if (fs::exists(s.dir / "arcs"))
      fs::copy(s.dir / "arcs", out / "arcs",
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  writeFileAtomically(out / "suite.yaml", text);
  writeFileAtomically(out / "source.txt", source + "\n");
  std::vector<TrialRecord> all;
  for (const auto& [k, r] : records) all.push_back(r);
  journal.append(all);
}

}  // namespace

Command addRun(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a benchmark suite (resumable, sharded, threaded)");
  struct Opts {
    std::string suite, out, shard = "0/1";
    int threads = 0;
    std::string onChange = "refuse";
    bool noProgress = false, plot = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("suite", o->suite, "Suite file (YAML)")->required();
  cmd->add_option("--out", o->out, "Result directory (created; resumed when it exists)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--shard", o->shard, "Run slice I of N (groups balanced by estimated cost)");
  cmd->add_flag("--no-progress", o->noProgress, "No progress output");
  cmd->add_flag("--plot", o->plot, "Draw figures and report.md afterwards (hybridbench plot)");
  cmd->add_option("--on-change", o->onChange,
                  "When --out holds trials of other inputs (suite, maps, program): refuse | "
                  "restart (discard them)");
  return [o] {
    if (o->threads < 0 || o->threads > limits::kMaxThreads)
      throw UsageError("--threads: must be in 0.." + std::to_string(limits::kMaxThreads) +
                       " (got " + std::to_string(o->threads) + ")");
    if (o->onChange != "refuse" && o->onChange != "restart")
      throw UsageError("--on-change: must be refuse or restart (got '" + o->onChange + "')");
    const auto [shard, shards] = parseShard(o->shard);
    const SuiteSpec spec = asUsage([&] { return loadSuite(o->suite); });
    const SuitePlan plan = asUsage([&] { return planSuite(spec); });
    RunOptions r;
    r.out = o->out, r.threads = o->threads, r.shard = shard, r.shards = shards;
    r.progress = !o->noProgress;
    r.restartOnChange = o->onChange == "restart";
    inputsValidated();
    const RunReport rep = runSuite(spec, plan, r);
    std::printf("%s: %ld trials (%ld run now, %ld resumed) in %.1f s, %.1f trials/s -> %s\n",
                spec.name.c_str(), rep.trialsTotal, rep.trialsRun, rep.trialsResumed,
                rep.wallSeconds, rep.wallSeconds > 0 ? rep.trialsRun / rep.wallSeconds : 0.0,
                o->out.c_str());
    return o->plot ? plot(r.out, 0) : 0;
  };
}

Command addMerge(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Combine the result directories of a suite's shards");
  struct Opts {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dirs", o->dirs, "Shard result directories")->required();
  cmd->add_option("--out", o->out, "Merged result directory")->required();
  return [o] {
    const std::vector<ShardDir> shards = readShardDirs(o->dirs);
    const fs::path out = o->out;
    checkMergeOut(out, shards);
    const int count = shards.front().count;
    const std::string text =
        readInputFileOrRefuse(shards.front().dir / "suite.yaml", kMaxFileBytes);
    const std::string source = firstLine(shards.front().dir / "source.txt");
    const SuiteSpec spec = asUsage([&] { return parseSuite(text, source); });
    const SuitePlan plan = asUsage([&] { return planSuite(spec); });
    // The merged files are computed from the maps on disk now: they must be the shards' maps.
    const InputIdentity now = identifyInputs(spec);
    if (const auto diff = shards.front().inputs.differenceTo(now))
      throw UsageError("merge: " + *diff + " since the shards ran");
    const RecordMap records = readJournals(spec, plan, shards);
    checkMergeOutInputs(out, now);
    inputsValidated();
    writeMerged(out, shards, text, source, now, records);
    std::vector<const TrialGroup*> groups;
    for (const TrialGroup& g : plan.groups) groups.push_back(&g);
    ResultContext ctx;
    for (int i = 0; i < count; ++i)
      ctx.shards.push_back(std::to_string(i) + "/" + std::to_string(count));
    const long n = writeSuiteResults(plan, groups, records, out, ctx);
    long unfinished = 0;  // shards that were interrupted: their groups' tolerance is incomplete
    for (const TrialGroup* g : groups)
      if (!g->zeroNoise() && !replayTolerance(spec, *g, records).done()) ++unfinished;
    if (unfinished > 0)
      std::fprintf(stderr,
                   "warning: %ld trial group(s) are incomplete (a shard did not finish): resume "
                   "it with the same run command, then merge again\n",
                   unfinished);
    std::printf("merged %d shards: %ld trials -> %s\n", count, n, out.c_str());
    return 0;
  };
}

Command addPlot(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "Figures and report.md of a suite result directory");
  struct Opts {
    std::string dir;
    int dpi = 0;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dir", o->dir, "Suite result directory")->required();
  cmd->add_option("--dpi", o->dpi, "Figure resolution (10..1200; default: the script's)");
  return [o] {
    if (o->dpi != 0 && (o->dpi < 10 || o->dpi > 1200))
      throw UsageError("--dpi: must be in 10..1200 (got " + std::to_string(o->dpi) + ")");
    if (!fs::is_regular_file(fs::path(o->dir) / "trials.csv"))
      throw UsageError(o->dir + ": no trials.csv (not a suite result directory)");
    inputsValidated();
    return plot(o->dir, o->dpi);
  };
}

std::vector<std::pair<std::string, std::function<Command(CLI::App&)>>> suiteCommands() {
  return {{"run", addRun}, {"merge", addMerge}, {"plot", addPlot}, {"slurm", addSlurm}};
}

}  // namespace hb
