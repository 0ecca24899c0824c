// Suite files and the suite runner: the parser's one-line errors, and bench/suites/smoke.yaml run
// end to end through the executable - identical result files for 1 and 2 threads, for two shards
// merged, and after a run killed with SIGKILL part way and started again; the plot step.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"
#include "suite/suite_spec.hpp"
#include "tests/test_support.hpp"

extern char** environ;

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;
using hb::testing::suiteRefusal;
using hb::testing::tempPath;

const std::string kSmoke = hb::testing::sourcePath("bench/suites/smoke.yaml");

struct RunResult {
  int code;
  std::string err;
};

RunResult runBinary(const std::string& args) {
  const hb::testing::CliRun r = hb::testing::run(args, /*stderrOnly=*/true);
  return {r.code, r.out};
}

// ---- the parser ------------------------------------------------------------------------------

const char* kGood = R"(name: t
seed: 3
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid}
start_sets:
  - {name: pts, kind: points, points: [[0, 1]]}
noise:
  - {kind: separatrix}
eps: [0.01, 0.02]
goal_radius: 0.05
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SuiteFile, AGoodFileReads) {
  const SuiteSpec s = parseSuite(kGood, "good.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, 3u);
  ASSERT_EQ(s.contenders.size(), 1u);
  EXPECT_EQ(s.eps, (std::vector<double>{0.01, 0.02}));
  EXPECT_DOUBLE_EQ(s.noise[0].threshold, 1.0);  // an adversary must be beaten every time
}

TEST(SuiteFile, AParameterGridExpandsIntoNamedContenders) {
  const SuiteSpec s =
      parseSuite(replaced("{name: hybrid, controller: hybrid}",
                          "{name: h, controller: hybrid, mu: [2, 3], lambda: [0.5, 0.7]}"),
                 "g.yaml");
  ASSERT_EQ(s.contenders.size(), 4u);
  EXPECT_EQ(s.contenders[0].name, "h_mu2_lambda0.5");
  EXPECT_EQ(s.contenders[3].name, "h_mu3_lambda0.7");
  EXPECT_DOUBLE_EQ(s.contenders[3].controller.params.numbers().at("mu"), 3.0);
}

TEST(SuiteFile, ErrorsNameTheFileLineFieldAndReason) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {replaced("seed: 3\n", ""), "bad.yaml:1: seed: missing required field"},
      {replaced("seed: 3", "seed: 3\ncolour: red"), "bad.yaml:3: colour: unknown key"},
      {replaced("goal_radius: 0.05", "goal_radius: 0.02"),
       "bad.yaml:12: goal_radius: must exceed the largest eps swept (0.02)"},
      {replaced("controller: hybrid}", "controller: pid}"),
       "bad.yaml:6: contenders[0].controller: unknown contender 'pid'"},
      {replaced("controller: hybrid}", "controller: \"ompl:Dijkstra\"}"),
       "unknown contender 'ompl:Dijkstra'"},
      {replaced("controller: hybrid}", "controller: hybrid, mu: 0.9, lambda: 0.5, gamma: 1}"),
       "bad.yaml:6: contenders[0].mu: must be in (1, 1000] (got 0.9)"},
      {replaced("controller: hybrid}", "controller: hybrid, mu: 2, lambda: 1.5, gamma: 1}"),
       "bad.yaml:6: contenders[0].lambda: mu - lambda must be > 1"},
      {replaced("controller: hybrid}", "controller: hybrid, lambda: -1}"),
       "contenders[0].lambda: must be in (0, 1000]"},
      {replaced("{kind: separatrix}", "{kind: pink}"), "bad.yaml:10: noise[0].kind: unknown noise"},
      {replaced("eps: [0.01, 0.02]", "eps: [0.02, 0.01]"), "bad.yaml:11: eps: must be strictly"},
      {replaced("eps: [0.01, 0.02]", "eps: [0.01, .nan]"), "eps[1]: must be a finite number"},
      {replaced("points: [[0, 1]]", "points: [[0, 1, 2, 3]]"),
       "start_sets[0].points[0]: must be a point"},
      {replaced("example: \"5.1\"", "file: nowhere.yaml"), "environments[0].file: no such file"},
      {replaced("{name: hybrid, controller: hybrid}",
                "{name: hybrid, controller: hybrid, environments: [mars]}"),
       "unknown environment 'mars'"},
      {replaced("{name: hybrid, controller: hybrid}",
                "{name: hybrid, controller: hybrid}\n  - {name: hybrid, controller: switching}"),
       "duplicate name 'hybrid'"},
      {"name: [unclosed\n", "bad.yaml:"},
      {replaced("controller: hybrid}", "controller: \"ompl:RRTConnect\"}"),
       "bad.yaml:6: contenders[0]: plan_iterations: required for planner contenders"},
      {replaced("controller: hybrid}", "controller: \"ompl:PRMstar\", plan_iterations: 100}"),
       "contenders[0].controller: planner PRMstar is not reproducible"},
  };
  for (const Case& c : cases) {
    const std::string e = suiteRefusal(c.text, "bad.yaml");
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e << "\nwanted: " << c.expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(SuiteCommand, ABadSuiteExitsTwoWithOneLineAndWritesNothing) {
  const fs::path dir = tempPath("suite", "bad");
  const fs::path file = dir.parent_path() / "bad_suite.yaml";
  std::ofstream(file) << replaced("goal_radius: 0.05", "goal_radius: 0.01");
  const RunResult r = runBinary("run " + file.string() + " --out " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("goal_radius: must exceed"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SuiteCommand, AStartInsideAnObstacleIsRefused) {
  const fs::path dir = tempPath("suite", "inside");
  const fs::path file = dir.parent_path() / "inside_suite.yaml";
  std::ofstream(file) << "name: t\nseed: 1\nenvironments:\n  - {name: m, file: "
                      << hb::testing::sourcePath("environments/maps/paper_ex52.yaml")
                      << "}\ncontenders:\n"
                         "  - {name: sb, controller: single-barrier}\nstart_sets:\n"
                         "  - {name: pts, kind: points, points: [[1, 0]]}\nnoise:\n"
                         "  - {kind: zero}\neps: [0.01]\ngoal_radius: 0.05\n";
  const RunResult r = runBinary("run " + file.string() + " --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("inside_suite.yaml:8: start_sets.pts: start 'p0'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

// ---- the smoke suite end to end -------------------------------------------------------------

class SmokeSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new fs::path(tempPath("suite", "reference"));
    const RunResult r = runBinary("run " + kSmoke + " --out " + reference_->string() +
                                  " --threads 2 --no-progress");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete reference_; }

  static void expectSameResults(const fs::path& dir) {
    for (const char* f :
         {"trials.csv", "summary.csv", "summary_by_tag.csv", "tolerance.csv", "summary.md"})
      EXPECT_EQ(readFile(dir / f), readFile(*reference_ / f)) << f << " differs in " << dir;
  }

  static fs::path* reference_;
};
fs::path* SmokeSuite::reference_ = nullptr;

TEST_F(SmokeSuite, EveryContenderFamilyAndNoiseModelRan) {
  const std::string trials = readFile(*reference_ / "trials.csv");
  for (const char* family : {",hybrid,", ",switching,", ",single-barrier,", ",ompl,"})
    EXPECT_NE(trials.find(family), std::string::npos) << family;
  for (const char* noise : {",zero,", ",uniform,", ",binary,", ",separatrix,", ",mode-aware,"})
    EXPECT_NE(trials.find(noise), std::string::npos) << noise;
  // Theorem 2.6 in the suite's own numbers: the switching rule never beats the adversary on its
  // decision boundary, the hybrid controller does at the largest eps swept.
  const std::string tol = readFile(*reference_ / "tolerance.csv");
  EXPECT_NE(tol.find("ex51,switching,switching,saddle,separatrix,1,0,none_pass"), std::string::npos)
      << tol;
  EXPECT_NE(tol.find("ex51,hybrid,hybrid,saddle,separatrix,1,0.02,all_pass"), std::string::npos)
      << tol;
}

TEST_F(SmokeSuite, OneThreadGivesTheSameFiles) {
  const fs::path dir = tempPath("suite", "one_thread");
  const RunResult r =
      runBinary("run " + kSmoke + " --out " + dir.string() + " --threads 1 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  expectSameResults(dir);
}

TEST_F(SmokeSuite, TwoShardsMergedGiveTheSameFiles) {
  const fs::path a = tempPath("suite", "shard0"), b = tempPath("suite", "shard1"),
                 m = tempPath("suite", "merged");
  ASSERT_EQ(runBinary("run " + kSmoke + " --out " + a.string() + " --shard 0/2 --no-progress").code,
            0);
  ASSERT_EQ(runBinary("run " + kSmoke + " --out " + b.string() + " --shard 1/2 --no-progress").code,
            0);
  // Each shard alone holds only part of the trials.
  EXPECT_LT(readFile(a / "trials.csv").size(), readFile(*reference_ / "trials.csv").size());
  const RunResult r = runBinary("merge " + a.string() + " " + b.string() + " --out " + m.string());
  ASSERT_EQ(r.code, 0) << r.err;
  expectSameResults(m);
  // A shard's directory refuses another shard's run.
  EXPECT_EQ(runBinary("run " + kSmoke + " --out " + a.string() + " --shard 1/2 --no-progress").code,
            2);
}

// The shard and merge path on a small suite of several groups, so that it also runs under the
// sanitizers (the smoke suite's version above is a sweep: tests/test_properties.cmake).
TEST(SuiteShards, TwoShardsMergedGiveTheSameFilesAsOneRun) {
  const std::string suite = hb::testing::sourcePath("tests/suites/shards_ex51.yaml");
  const fs::path one = tempPath("suite", "small_one"), a = tempPath("suite", "small_shard0"),
                 b = tempPath("suite", "small_shard1"), m = tempPath("suite", "small_merged");
  ASSERT_EQ(
      runBinary("run " + suite + " --out " + one.string() + " --threads 2 --no-progress").code, 0);
  ASSERT_EQ(runBinary("run " + suite + " --out " + a.string() + " --shard 0/2 --no-progress").code,
            0);
  ASSERT_EQ(runBinary("run " + suite + " --out " + b.string() + " --shard 1/2 --no-progress").code,
            0);
  EXPECT_LT(readFile(a / "trials.csv").size(), readFile(one / "trials.csv").size());
  const RunResult r = runBinary("merge " + a.string() + " " + b.string() + " --out " + m.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"trials.csv", "summary.csv", "summary_by_tag.csv", "tolerance.csv", "summary.md"})
    EXPECT_EQ(readFile(m / f), readFile(one / f)) << f;
  const RunResult other =
      runBinary("run " + suite + " --out " + a.string() + " --shard 1/2 --no-progress");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("holds shard 0/2"), std::string::npos) << other.err;
}

// CSV rows without the header, split at commas.
std::vector<std::vector<std::string>> csvRows(const fs::path& f) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(f));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    rows.emplace_back();
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) rows.back().push_back(x);
  }
  return rows;
}

// Success per start tag: every cell of the saddle set splits into the map's V saddles and the
// CBF-QP's own, whose counts add up to the cell's in summary.csv; the grid set has no tags.
TEST(SuiteTags, EachSaddleCellIsSplitByWhoseSaddleItsStartsAre) {
  const fs::path dir = tempPath("suite", "start_tags");
  const std::string suite = hb::testing::sourcePath("tests/suites/start_tags.yaml");
  const RunResult r = runBinary("run " + suite + " --out " + dir.string() + " --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, std::pair<int, int>> cells;  // env..eps -> (trials, successes)
  for (const auto& f : csvRows(dir / "summary.csv"))
    if (f[3] == "saddle") cells[f[0] + f[1] + f[4] + f[5]] = {std::stoi(f[6]), std::stoi(f[7])};
  ASSERT_EQ(cells.size(), 4u);  // 2 contenders x (zero, separatrix)
  std::map<std::string, std::pair<int, int>> sums;
  std::set<std::string> tags;
  for (const auto& f : csvRows(dir / "summary_by_tag.csv")) {
    ASSERT_EQ(f.size(), 12u);
    EXPECT_EQ(f[3], "saddle");
    tags.insert(f[6]);
    auto& s = sums[f[0] + f[1] + f[4] + f[5]];
    s.first += std::stoi(f[7]);
    s.second += std::stoi(f[8]);
  }
  EXPECT_EQ(tags, (std::set<std::string>{"V", "cbf-qp"}));
  EXPECT_EQ(sums, cells);
}

long journalLines(const fs::path& f) {
  const std::string s = readFile(f);
  return std::count(s.begin(), s.end(), '\n');
}

// Starts `hybridbench run SMOKE --out DIR --threads 1` and returns once its journal holds
// `lines` lines (or after 5 minutes).
pid_t startRunUntil(const fs::path& dir, long lines) {
  std::vector<std::string> args = {HB_BINARY,    "run",       kSmoke, "--out",
                                   dir.string(), "--threads", "1",    "--no-progress"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, HB_BINARY, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (journalLines(dir / "journal.csv") < lines && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return pid;
}

TEST_F(SmokeSuite, ASecondRunOnTheSameDirectoryIsRefusedWhileTheFirstRuns) {
  const fs::path dir = tempPath("suite", "two_runs");
  const pid_t pid = startRunUntil(dir, 20);
  ASSERT_GT(pid, 0);
  const RunResult second = runBinary("run " + kSmoke + " --out " + dir.string() + " --no-progress");
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the first run finished before the second started";
  EXPECT_EQ(second.code, 2);  // bad input: a directory in use (docs/command_line.md, "Exit codes")
  EXPECT_NE(second.err.find("another hybridbench run is writing this directory"), std::string::npos)
      << second.err;
}

TEST_F(SmokeSuite, AKilledRunResumesWithoutLosingOrDuplicatingTrials) {
  const fs::path dir = tempPath("suite", "killed");
  const std::string out = dir.string();
  const pid_t pid = startRunUntil(dir, 100);
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const long before = journalLines(dir / "journal.csv") - 1;
  EXPECT_FALSE(fs::exists(dir / "trials.csv"));  // results are written only at the end

  const RunResult r = runBinary("run " + kSmoke + " --out " + out + " --threads 2 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  expectSameResults(dir);
  // Every trial once in the journal: the finished ones were not run again.
  std::ifstream in(dir / "journal.csv");
  std::set<std::string> keys;
  long rows = 0;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    keys.insert(f[0] + f[1] + f[3] + f[4] + f[5] + f[6] + f[7]);
  }
  EXPECT_EQ(static_cast<long>(keys.size()), rows);
  EXPECT_GE(before, 99);
  const std::string trials = readFile(dir / "trials.csv");
  EXPECT_EQ(rows, std::count(trials.begin(), trials.end(), '\n') - 1);
}

TEST_F(SmokeSuite, TheOmplLogBecomesADatabaseWithOneRowPerTrial) {
  if (!fs::exists("/usr/bin/ompl_benchmark_statistics")) GTEST_SKIP() << "ompl-demos missing";
  const fs::path db = tempPath("suite", "db").string() + ".db";
  const fs::path log = *reference_ / "ompl" / "paper_ex52.log";
  const std::string cmd = "/usr/bin/python3 /usr/bin/ompl_benchmark_statistics " + log.string() +
                          " -d " + db.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const fs::path out = db.string() + ".txt";
  const std::string q =
      "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + db.string() +
      "'); print(c.execute('select count(*) from runs').fetchone()[0])\" > " + out.string();
  ASSERT_EQ(std::system(q.c_str()), 0);
  const std::string trials = readFile(*reference_ / "trials.csv");
  long expected = 0;
  for (std::size_t at = trials.find(",paper_ex52,"); at != std::string::npos;
       at = trials.find(",paper_ex52,", at + 1))
    ++expected;
  EXPECT_EQ(std::stol(readFile(out)), expected);
}

TEST_F(SmokeSuite, ThePlotStepDrawsItsFiguresAndReport) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const RunResult r = runBinary("plot " + reference_->string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"figures/tolerance.png", "figures/success_paper_ex52.png",
        "figures/trajectories_paper_ex52.png", "figures/successmap_paper_ex52.png", "report.md"})
    EXPECT_GT(fs::file_size(*reference_ / f), 1000u) << f;
}

}  // namespace
}  // namespace hb
