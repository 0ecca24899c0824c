// Input identity of result directories: a run resumed, or shards merged, on changed inputs (the
// suite, a map file, the program) is refused with one line naming what changed, and nothing is
// written; `--on-change restart` starts over instead. Also the atomic writer (fsync, no temporary
// left behind on failure) and `plot` on a directory name that a shell would run.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "experiment/result_writer.hpp"
#include "suite/input_identity.hpp"
#include "suite/suite_spec.hpp"
#include "tests/test_support.hpp"

extern char** environ;

namespace hb {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::run;

// A suite on a private copy of the paper's Example 5.2 map, small enough to run in about a second.
const char* kSuite = R"(name: identity
seed: 11
environments:
  - {name: ex52, file: map.yaml}
contenders:
  - {name: single-barrier, controller: single-barrier}
start_sets:
  - {name: pts, kind: points, points: [[0, 0.3], [0, -0.3], [0.2, 0.5], [0.5, -0.6]]}
noise:
  - {kind: separatrix}
  - {kind: uniform, tau: 0.01}
eps: [0.002, 0.004, 0.006, 0.008, 0.01]
trials: 3
horizon: 8
goal_radius: 0.05
)";

// A shell word for popen(): single quotes, each ' written as '\''.
std::string shellWord(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class InputIdentityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A short scope: the refusals checked below quote this path twice within their 200 characters.
    dir_ =
        hb::testing::tempDir("id", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::copy_file(hb::testing::sourcePath("environments/maps/paper_ex52.yaml"), dir_ / "map.yaml");
    write(dir_ / "suite.yaml", kSuite);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
  std::string suite() const { return (dir_ / "suite.yaml").string(); }
  // Moves the disk of the map: the same keys would now mean other trials.
  void editMap() const {
    std::string m = readFile(dir_ / "map.yaml");
    const std::size_t at = m.find("center: [1, 0]");
    ASSERT_NE(at, std::string::npos) << m;
    write(dir_ / "map.yaml", m.replace(at, 14, "center: [1, 0.05]"));
  }
  testing::CliRun runSuite(const fs::path& out, const std::string& extra = "") const {
    return run("run " + suite() + " --out " + shellWord(out.string()) + " --no-progress " + extra);
  }

  fs::path dir_;
};

long lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

TEST(Sha256, MatchesTheStandardTestVectors) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_F(InputIdentityTest, RecordsTheSuiteTheMapAndTheProgram) {
  const fs::path out = dir_ / "out";
  const auto r = runSuite(out);
  ASSERT_EQ(r.code, 0) << r.out;
  const InputIdentity id = InputIdentity::fromJson(readFile(out / "inputs.json"), "inputs.json");
  ASSERT_EQ(id.files.size(), 3u);
  EXPECT_EQ(id.files[0].role, "suite");
  EXPECT_EQ(id.files[0].sha256, sha256Hex(readFile(dir_ / "suite.yaml")));
  EXPECT_EQ(id.files[1].role, "map ex52");
  EXPECT_EQ(id.files[1].sha256, sha256Hex(readFile(dir_ / "map.yaml")));
  EXPECT_EQ(id.files[2].role, "program");
  EXPECT_EQ(id.files[2].sha256, sha256Hex(readFile(HB_BINARY)));
  // Resuming a finished run on the same inputs runs nothing and changes nothing.
  const std::string trials = readFile(out / "trials.csv");
  const auto again = runSuite(out);
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("(0 run now"), std::string::npos) << again.out;
  EXPECT_EQ(readFile(out / "trials.csv"), trials);
}

// Starts the run and kills it (SIGKILL) once its journal holds some trials but not all.
void runAndKill(const std::string& suite, const fs::path& out) {
  std::vector<std::string> args = {HB_BINARY,    "run",       suite, "--out",
                                   out.string(), "--threads", "1",   "--no-progress"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, HB_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (lines(readFile(out / "journal.csv")) < 20 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
}

// A program rebuilt (replaced) while it runs: /proc/self/exe then names "PATH (deleted)".
TEST(RunningProgram, ThePathDropsTheDeletedMark) {
  EXPECT_EQ(runningProgramPath("/x/build/bench/hybridbench (deleted)"),
            "/x/build/bench/hybridbench");
  EXPECT_EQ(runningProgramPath("/x/hybridbench"), "/x/hybridbench");
  EXPECT_EQ(runningProgramPath(" (deleted)"), " (deleted)");
}

// The run identifies the bytes it is running (read through /proc/self/exe) under PATH, and does
// not fail. The copy is removed as soon as it is running, before the run reads its inputs (if
// the removal came later the test would pass without exercising the case, never fail falsely).
TEST_F(InputIdentityTest, AProgramRemovedWhileItRunsIdentifiesItsOwnBytes) {
  const fs::path copy = dir_ / "hb_copy", out = dir_ / "out";
  fs::copy_file(HB_BINARY, copy);
  const std::string bytes = readFile(copy);
  std::vector<std::string> args = {copy.string(), "run",        suite(),
                                   "--out",       out.string(), "--no-progress"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, copy.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  fs::remove(copy);  // glibc's posix_spawn returns once the child has exec'ed
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const InputIdentity id = InputIdentity::fromJson(readFile(out / "inputs.json"), "inputs.json");
  ASSERT_EQ(id.files.size(), 3u);
  EXPECT_EQ(id.files[2].path, copy.string());
  EXPECT_EQ(id.files[2].sha256, sha256Hex(bytes));
}

TEST_F(InputIdentityTest, AMapEditedBetweenAKillAndAResumeIsRefused) {
  const fs::path out = dir_ / "out";
  runAndKill(suite(), out);
  const std::string journal = readFile(out / "journal.csv");
  editMap();
  const auto r = runSuite(out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("map ex52"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("map.yaml) changed"), std::string::npos) << r.out;
  // Nothing written: the journal holds exactly the old map's trials, no results appeared.
  EXPECT_EQ(readFile(out / "journal.csv"), journal);
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
}

TEST_F(InputIdentityTest, OnChangeRestartDiscardsTheOldTrials) {
  const fs::path out = dir_ / "out", fresh = dir_ / "fresh";
  runAndKill(suite(), out);
  editMap();
  const auto r = runSuite(out, "--on-change restart");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("starting over"), std::string::npos) << r.out;
  const auto f = runSuite(fresh);
  ASSERT_EQ(f.code, 0) << f.out;
  // The same files as a run that only ever saw the new map.
  for (const char* file : {"trials.csv", "summary.csv", "tolerance.csv", "inputs.json"})
    EXPECT_EQ(readFile(out / file), readFile(fresh / file)) << file;
}

TEST_F(InputIdentityTest, AnEditedSuiteFileIsRefused) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(runSuite(out).code, 0);
  std::string s = kSuite;
  s.replace(s.find("horizon: 8"), 10, "horizon: 9");
  write(dir_ / "suite.yaml", s);
  const auto r = runSuite(out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("the suite file changed"), std::string::npos) << r.out;
}

TEST_F(InputIdentityTest, AnotherProgramIsRefused) {
  const SuiteSpec spec = loadSuite(suite());
  const InputIdentity a = identifyInputs(spec);
  const fs::path other = dir_ / "other_program";
  write(other, "not the same bytes");
  const InputIdentity b = identifyInputs(spec, other);
  ASSERT_TRUE(a.differenceTo(b).has_value());
  EXPECT_NE(a.differenceTo(b)->find("program"), std::string::npos) << *a.differenceTo(b);
  EXPECT_FALSE(a.differenceTo(a).has_value());
  // Paths are not compared: the same bytes elsewhere are the same input.
  InputIdentity moved = a;
  moved.files[1].path = "/elsewhere/map.yaml";
  EXPECT_FALSE(a.differenceTo(moved).has_value());
  EXPECT_FALSE(InputIdentity::fromJson(a.toJson(), "x").differenceTo(a).has_value());
  EXPECT_THROW(InputIdentity::fromJson("{\"commit\": 3}", "x"), UsageError);
}

TEST_F(InputIdentityTest, MergeRefusesShardsOfOtherInputsAndWritesNothing) {
  const fs::path s0 = dir_ / "s0", s1 = dir_ / "s1", merged = dir_ / "merged";
  ASSERT_EQ(runSuite(s0, "--shard 0/2").code, 0);
  editMap();
  // Shard 1 on the edited map: the shards disagree.
  ASSERT_EQ(runSuite(s1, "--shard 1/2").code, 0);
  auto r = run("merge " + s0.string() + " " + s1.string() + " --out " + merged.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("ran on other inputs"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(merged));
  // Both shards on the edited map, but the map changed again before the merge.
  fs::remove_all(s0);
  ASSERT_EQ(runSuite(s0, "--shard 0/2").code, 0);
  write(dir_ / "map.yaml", readFile(dir_ / "map.yaml") + "\n# edited\n");
  r = run("merge " + s0.string() + " " + s1.string() + " --out " + merged.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("since the shards ran"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(merged));
}

TEST_F(InputIdentityTest, MergeOfMissingDirectoriesCreatesNothing) {
  const fs::path merged = dir_ / "merged";
  const auto r = run("merge " + (dir_ / "nope0").string() + " " + (dir_ / "nope1").string() +
                     " --out " + merged.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("nope0: not a suite result directory"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(merged));
}

TEST_F(InputIdentityTest, OutThatCannotBeADirectoryNamesTheOption) {
  write(dir_ / "a_file", "x");
  for (const std::string& out : {(dir_ / "a_file").string(), (dir_ / "a_file" / "sub").string(),
                                 std::string("/proc/hb_no_such_dir")}) {
    const auto r = runSuite(out);
    EXPECT_EQ(r.code, 2) << out << ": " << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("error: --out: "), std::string::npos) << r.out;
  }
  EXPECT_EQ(readFile(dir_ / "a_file"), "x");
}

TEST_F(InputIdentityTest, PlotPassesTheDirectoryAsDataNotAsShellText) {
  const fs::path out = dir_ / "x';touch INJECTED;echo '";
  ASSERT_EQ(runSuite(out).code, 0);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  const auto ok = run("plot " + shellWord(out.string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_TRUE(fs::exists(out / "report.md"));        // the name reached the script intact
  write(out / "trials.csv", "not,a,trials,file\n");  // the plot script must fail on it
  const auto bad = run("plot " + shellWord(out.string()));
  fs::current_path(cwd);
  EXPECT_FALSE(fs::exists(dir_ / "INJECTED"));
  EXPECT_NE(bad.code, 0) << bad.out;  // the script's failure is the command's
}

TEST_F(InputIdentityTest, AtomicWritesLeaveNoTemporaryBehindOnFailure) {
  const fs::path target = dir_ / "is_a_dir";
  fs::create_directories(target);
  EXPECT_THROW(writeFileAtomically(target, std::string(1 << 20, 'x')), std::runtime_error);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  writeFileAtomically(dir_ / "f.txt", "one");
  writeFileAtomically(dir_ / "f.txt", "two");
  EXPECT_EQ(readFile(dir_ / "f.txt"), "two");
}

}  // namespace
}  // namespace hb
