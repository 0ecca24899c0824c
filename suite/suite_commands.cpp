// `hybridbench run | merge | plot` (see suite_commands.hpp).
#include "suite/suite_commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "bench/cli/errors.hpp"
#include "bench/cli/result_writer.hpp"
#include "environments/yaml_fields.hpp"
#include "suite/suite_results.hpp"
#include "suite/suite_runner.hpp"

#ifndef HB_SOURCE_DIR
#define HB_SOURCE_DIR "."
#endif

namespace hb {

namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw UsageError(p.string() + ": cannot open");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// File errors of suites and maps are usage errors: one line, exit 2, nothing written.
template <class F>
auto asUsage(F&& f) {
  try {
    return f();
  } catch (const FileError& e) {
    throw UsageError(e.what());
  }
}

std::pair<int, int> parseShard(const std::string& s) {
  int i = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      i < 0 || i >= n)
    throw UsageError("--shard: must be I/N with 0 <= I < N (got '" + s + "')");
  return {i, n};
}

int plot(const fs::path& dir, int dpi) {
  const std::string script = std::string(HB_SOURCE_DIR) + "/results/plot_suite.py";
  std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir.string() + "'";
  if (dpi > 0) cmd += " --dpi " + std::to_string(dpi);
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

}  // namespace

Command addRun(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a benchmark suite (resumable, sharded, threaded)");
  struct Opts {
    std::string suite, out, shard = "0/1";
    int threads = 0;
    bool noProgress = false, plot = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("suite", o->suite, "Suite file (YAML)")->required();
  cmd->add_option("--out", o->out, "Result directory (created; resumed when it exists)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--shard", o->shard, "Run slice I of N (groups with index mod N = I)");
  cmd->add_flag("--no-progress", o->noProgress, "No progress output");
  cmd->add_flag("--plot", o->plot, "Draw figures and report.md afterwards (hybridbench plot)");
  return [o] {
    if (o->threads < 0) throw UsageError("--threads: must be >= 0");
    const auto [shard, shards] = parseShard(o->shard);
    const SuiteSpec spec = asUsage([&] { return loadSuite(o->suite); });
    const SuitePlan plan = asUsage([&] { return planSuite(spec); });
    RunOptions r;
    r.out = o->out, r.threads = o->threads, r.shard = shard, r.shards = shards;
    r.progress = !o->noProgress;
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
    std::string text, source;
    std::set<int> seen;
    int count = -1;
    RecordMap records;
    fs::create_directories(o->out);
    for (const std::string& d : o->dirs) {
      const std::string t = readAll(fs::path(d) / "suite.yaml");
      if (!text.empty() && t != text)
        throw UsageError(d + ": holds another suite's results than " + o->dirs.front());
      text = t;
      source = readAll(fs::path(d) / "source.txt");
      source = source.substr(0, source.find('\n'));
      std::string shardText = readAll(fs::path(d) / "shard.txt");
      shardText = shardText.substr(0, shardText.find('\n'));
      const auto [i, n] = parseShard(shardText);
      if (count >= 0 && n != count)
        throw UsageError(d + ": a shard of " + std::to_string(n) + ", not of " +
                         std::to_string(count));
      count = n;
      if (!seen.insert(i).second)
        throw UsageError(d + ": shard " + std::to_string(i) + " given twice");
      for (auto& [k, r] : TrialJournal::read(fs::path(d) / "journal.csv")) records.emplace(k, r);
      if (fs::exists(fs::path(d) / "arcs"))
        fs::copy(fs::path(d) / "arcs", fs::path(o->out) / "arcs",
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    if (static_cast<int>(seen.size()) != count)
      throw UsageError("merge: got " + std::to_string(seen.size()) + " of " +
                       std::to_string(count) + " shards");
    const SuiteSpec spec = asUsage([&] { return parseSuite(text, source); });
    const SuitePlan plan = asUsage([&] { return planSuite(spec); });
    inputsValidated();
    const fs::path out = o->out;
    fs::create_directories(out);
    writeFileAtomically(out / "suite.yaml", text);
    writeFileAtomically(out / "source.txt", source + "\n");
    writeFileAtomically(out / "shard.txt", "0/1\n");
    {
      TrialJournal journal(out / "journal.csv");
      std::vector<TrialRecord> all;
      for (auto& [k, r] : records) all.push_back(r);
      journal.append(all);
    }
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
  cmd->add_option("--dpi", o->dpi, "Figure resolution");
  return [o] {
    if (!fs::is_regular_file(fs::path(o->dir) / "trials.csv"))
      throw UsageError(o->dir + ": no trials.csv (not a suite result directory)");
    inputsValidated();
    return plot(o->dir, o->dpi);
  };
}

std::vector<std::pair<std::string, std::function<Command(CLI::App&)>>> suiteCommands() {
  return {{"run", addRun}, {"merge", addMerge}, {"plot", addPlot}};
}

}  // namespace hb
