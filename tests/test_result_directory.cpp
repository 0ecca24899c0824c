// Result directories that no command damages: `merge --out` refuses every directory it must not
// write (one of its shards, by any path; a directory inside one; a run's directory of any suite;
// a directory another run holds; one with a journal of another run) before it writes anything,
// with one line and exit 2, leaving every shard byte-identical, arcs included; re-running the
// same merge into its own directory works. Journal rows: a row whose key is not a trial of the
// plan, and a row changed after it was written (its checksum), are refused on resume and on merge
// naming the file and line; a torn last line is still cut and its trial run again.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "suite/input_identity.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::run;

// Three noise models on one map and contender: three trial groups, one per shard of three, each
// keeping its arcs at every eps; the separatrix group bisects (its journal holds probe rows).
// About a second in all.
const char* kSuite = R"(name: merge
seed: 5
environments:
  - {name: ex52, file: map.yaml}
contenders:
  - {name: sb, controller: single-barrier}
start_sets:
  - {name: pts, kind: points, points: [[0, 0.02], [0, -0.3]]}
  - {name: low, kind: points, points: [[0.2, -0.4]]}
  - {name: side, kind: points, points: [[-0.3, 0.1]]}
noise:
  - {kind: zero}
  - {kind: separatrix}
  - {kind: uniform, tau: 0.01}
eps: [0.01, 0.05]
trials: 2
horizon: 8
goal_radius: 0.1
arcs: {start_sets: [pts, low, side], eps: all}
)";

// This test process's directory for the suite's shards and the copies each test damages.
const fs::path& baseDir() {
  static const fs::path d = hb::testing::tempDir("result_directory");
  return d;
}

// Every entry under `root` (not following symlinks): a directory, a link's target or the bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    if (e.is_symlink())
      s[name] = "-> " + fs::read_symlink(e.path()).string();
    else if (e.is_directory())
      s[name] = "<dir>";
    else
      s[name] = readFile(e.path());
  }
  return s;
}

// The entries that differ between two snapshots, by name (empty: the same bytes everywhere).
std::string changes(const std::map<std::string, std::string>& before,
                    const std::map<std::string, std::string>& after) {
  std::string out;
  for (const auto& [name, bytes] : before)
    if (!after.count(name))
      out += " removed " + name;
    else if (after.at(name) != bytes)
      out += " changed " + name;
  for (const auto& [name, bytes] : after)
    if (!before.count(name)) out += " added " + name;
  return out;
}

long lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

// The fields of a CSV line (no quoting in the journal).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

std::string joined(const std::vector<std::string>& f) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}

// A journal row as the runner writes it: the fields and their checksum (journal.csv format).
std::string signedRow(const std::vector<std::string>& f) {
  const std::string body = joined(f);
  return body + "," + sha256Hex(body).substr(0, 16) + "\n";
}

// The lines of a journal file (the header first), without their newlines.
std::vector<std::string> journalLines(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(readFile(file));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void append(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::app) << text;
}

// The suite, its map and its three shards are made once; each test works on copies of the
// shards, so a merge that did write into one cannot spoil the next test.
class ResultDirectory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(baseDir());
    fs::create_directories(baseDir() / "shards");
    fs::copy_file(hb::testing::sourcePath("environments/maps/paper_ex52.yaml"),
                  baseDir() / "map.yaml");
    std::ofstream(baseDir() / "suite.yaml") << kSuite;
    for (int i = 0; i < 3; ++i) {
      const auto r = run("run " + suite() + " --no-progress --shard " + std::to_string(i) +
                         "/3 --out " + (baseDir() / "shards" / ("s" + std::to_string(i))).string());
      ASSERT_EQ(r.code, 0) << r.out;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(baseDir()); }

  void SetUp() override {
    dir_ = baseDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(baseDir() / "shards", dir_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string suite() { return (baseDir() / "suite.yaml").string(); }
  fs::path shard(int i) const { return dir_ / ("s" + std::to_string(i)); }
  // The shard of the most trials (the groups are dealt by estimated cost, not in plan order).
  int busiest() const {
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if (lines(readFile(shard(i) / "journal.csv")) > lines(readFile(shard(best) / "journal.csv")))
        best = i;
    return best;
  }
  // `run` resuming shard i into its directory.
  std::string resume(int i) const {
    return "run " + suite() + " --no-progress --shard " + std::to_string(i) + "/3 --out " +
           shard(i).string();
  }
  std::vector<std::string> resumeAndMerge(int i) const;
  testing::CliRun merge(const fs::path& out) const {
    return run("merge " + shard(0).string() + " " + shard(1).string() + " " + shard(2).string() +
               " --out " + out.string());
  }
  // The merge into `out` is refused: exit 2, one line naming --out and `reason`, and nothing
  // under the test's directory changed (the shards, their arcs, `out` itself).
  void expectRefused(const fs::path& out, const std::string& reason) const {
    const auto before = snapshot(dir_);
    const auto r = merge(out);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_EQ(r.out.rfind("hybridbench merge: error: --out: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
    EXPECT_EQ(changes(before, snapshot(dir_)), "") << "merge --out " << out << " wrote: " << r.out;
  }

  fs::path dir_;
};

TEST_F(ResultDirectory, TheShardsKeepArcsAndOneBisects) {
  std::string tolerance;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(fs::is_directory(shard(i) / "arcs")) << i;  // else the merge tests miss arcs
    tolerance += readFile(shard(i) / "tolerance.csv");
  }
  // Probe rows in a journal: the resume and merge tests check that they stay accepted.
  EXPECT_NE(tolerance.find(",bisected,"), std::string::npos) << tolerance;
}

TEST_F(ResultDirectory, MergeOutIsNoneOfItsShards) {
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("--out s" + std::to_string(i));
    expectRefused(shard(i), "is the shard directory");
    // Another spelling of the same directory: relative with `..`, and with a trailing slash.
    expectRefused(dir_ / "s0" / ".." / ("s" + std::to_string(i)) / "", "is the shard directory");
  }
}

TEST_F(ResultDirectory, MergeOutThroughASymlinkToAShardIsRefused) {
  fs::create_directory_symlink(shard(1), dir_ / "link");
  expectRefused(dir_ / "link", "is the shard directory");
  expectRefused(dir_ / "link" / "merged", "is inside the shard directory");
}

TEST_F(ResultDirectory, MergeOutInsideAShardIsRefused) {
  expectRefused(shard(2) / "merged", "is inside the shard directory");
  expectRefused(shard(0) / "arcs", "is inside the shard directory");
}

TEST_F(ResultDirectory, MergeOutIsNoRunDirectoryOfAnotherSuite) {
  const fs::path other = dir_ / "other";
  const auto r = run("run " + hb::testing::sourcePath("tests/suites/tiny_ex51.yaml ") +
                     "--no-progress --out " + other.string());
  ASSERT_EQ(r.code, 0) << r.out;
  expectRefused(other, "holds shard 0/1 of a suite run");
}

TEST_F(ResultDirectory, MergeOutIsNoShardOfThisSuiteNotMerged) {
  // A copy of shard 1 (a shard of this very suite and inputs, but not an input of this merge).
  fs::copy(shard(1), dir_ / "copy", fs::copy_options::recursive);
  expectRefused(dir_ / "copy", "holds shard 1/3 of a suite run");
}

TEST_F(ResultDirectory, MergeOutIsNoDirectoryALiveRunHolds) {
  // What a run holds while it writes: the lock on its journal (taken before shard.txt is
  // written, so both a whole shard directory and one with just the journal).
  fs::copy(shard(1), dir_ / "live", fs::copy_options::recursive);
  fs::create_directories(dir_ / "starting");
  std::ofstream(dir_ / "starting" / "journal.csv") << "";
  std::vector<int> fds;
  for (const char* d : {"live", "starting"}) {
    fds.push_back(::open((dir_ / d / "journal.csv").c_str(), O_RDONLY | O_CLOEXEC));
    ASSERT_GE(fds.back(), 0);
    ASSERT_EQ(::flock(fds.back(), LOCK_EX | LOCK_NB), 0);
  }
  expectRefused(dir_ / "live", "is being written by a running hybridbench");
  expectRefused(dir_ / "starting", "is being written by a running hybridbench");
  for (int fd : fds) ::close(fd);
}

TEST_F(ResultDirectory, MergeOutIsNoDirectoryOfOtherFiles) {
  fs::create_directories(dir_ / "journal_only");
  std::ofstream(dir_ / "journal_only" / "journal.csv") << "a,b\n1,2\n";
  expectRefused(dir_ / "journal_only", "holds the journal of another run");
  fs::create_directories(dir_ / "notes");
  std::ofstream(dir_ / "notes" / "notes.txt") << "mine\n";
  expectRefused(dir_ / "notes", "is not empty and not a merge's");
}

TEST_F(ResultDirectory, MergeRunsAgainIntoItsOwnDirectory) {
  const fs::path merged = dir_ / "merged", empty = dir_ / "empty";
  const auto shards = snapshot(shard(0));
  auto r = merge(merged);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::is_regular_file(merged / "merged.txt"));
  EXPECT_FALSE(fs::exists(merged / "shard.txt"));  // not a shard: no run resumes it as one
  EXPECT_TRUE(fs::is_directory(merged / "arcs"));
  const std::string trials = readFile(merged / "trials.csv");
  r = merge(merged);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readFile(merged / "trials.csv"), trials);
  // An empty directory made beforehand is a new one.
  fs::create_directories(empty);
  r = merge(empty);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readFile(empty / "trials.csv"), trials);
  EXPECT_EQ(changes(shards, snapshot(shard(0))), "");
  // A merge's directory is not a shard to merge.
  r = run("merge " + merged.string() + " --out " + (dir_ / "again").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("a merge's result directory"), std::string::npos) << r.out;
}

// ---- journal rows -----------------------------------------------------------------------------

TEST_F(ResultDirectory, JournalRowsCarryTheirChecksum) {
  const std::vector<std::string> rows = journalLines(shard(1) / "journal.csv");
  ASSERT_GT(rows.size(), 1u);
  EXPECT_EQ(fields(rows[0]).back(), "checksum");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::vector<std::string> f = fields(rows[i]);
    f.pop_back();
    EXPECT_EQ(signedRow(f), rows[i] + "\n") << "line " << i + 1;
  }
}

// The shard's journal with one more row, a copy of its line `from` with field `field` set to
// `value` and signed anew (a valid row of another key). Returns the new row's line number.
long addRowOfAnotherKey(const fs::path& journal, std::size_t from, std::size_t field,
                        const std::string& value) {
  std::vector<std::string> f = fields(journalLines(journal).at(from));
  f.pop_back();
  f.at(field) = value;
  append(journal, signedRow(f));
  return lines(readFile(journal));
}

TEST_F(ResultDirectory, JournalRowOutsideThePlanIsRefusedOnResume) {
  const int i = busiest();
  const fs::path journal = shard(i) / "journal.csv";
  const long line = addRowOfAnotherKey(journal, 1, 7, "99");  // repeat 99: not planned
  const auto before = snapshot(dir_);
  const auto r = run(resume(i));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(journal.string() + ":" + std::to_string(line) +
                       ": key: not a trial of shard " + std::to_string(i) + "/3 of this suite: "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("resumed"), std::string::npos) << r.out;
  EXPECT_EQ(changes(before, snapshot(dir_)), "");
}

TEST_F(ResultDirectory, JournalRowOutsideThePlanIsRefusedOnMerge) {
  const fs::path journal = shard(2) / "journal.csv";
  const long line = addRowOfAnotherKey(journal, 1, 4, "p7");  // a start the set does not have
  const auto before = snapshot(dir_);
  const auto r = merge(dir_ / "merged");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(journal.string() + ":" + std::to_string(line) + ": key: "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(changes(before, snapshot(dir_)), "");  // no merged directory either
}

TEST_F(ResultDirectory, JournalRowOfAnotherShardIsRefusedOnMerge) {
  // A valid row of the plan, but of shard 0's group, in shard 1's journal.
  const std::string row = journalLines(shard(0) / "journal.csv").at(1) + "\n";
  append(shard(1) / "journal.csv", row);
  const long line = lines(readFile(shard(1) / "journal.csv"));
  const auto r = merge(dir_ / "merged");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("journal.csv:" + std::to_string(line) +
                       ": key: not a trial of shard 1/3 of this suite"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

// The two commands that read a shard's journal: resuming shard i, and merging the three.
std::vector<std::string> ResultDirectory::resumeAndMerge(int i) const {
  return {resume(i), "merge " + shard(0).string() + " " + shard(1).string() + " " +
                         shard(2).string() + " --out " + (dir_ / "merged").string()};
}

TEST_F(ResultDirectory, ARepeatedJournalRowIsRefusedOnResumeAndMerge) {
  const int i = busiest();
  const fs::path journal = shard(i) / "journal.csv";
  append(journal, journalLines(journal).at(1) + "\n");  // line 2 again, checksum and all
  const long line = lines(readFile(journal));
  const auto before = snapshot(dir_);
  for (const std::string& cmd : resumeAndMerge(i)) {
    const auto r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd << ": " << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(journal.string() + ":" + std::to_string(line) +
                         ": key: the trial of line 2 again"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(changes(before, snapshot(dir_)), "") << cmd;
  }
}

// Line 3 of the journal with its time field changed, the checksum left as it was.
void editRow(const fs::path& journal) {
  std::vector<std::string> rows = journalLines(journal);
  ASSERT_GT(rows.size(), 3u);
  std::vector<std::string> f = fields(rows[2]);
  f.at(13) = f.at(13) == "1.5" ? "2.5" : "1.5";
  rows[2] = joined(f);
  std::string text;
  for (const std::string& r : rows) text += r + "\n";
  std::ofstream(journal, std::ios::binary | std::ios::trunc) << text;
}

TEST_F(ResultDirectory, AHandEditedJournalRowIsRefused) {
  const int i = busiest();
  const fs::path journal = shard(i) / "journal.csv";
  editRow(journal);
  const auto before = snapshot(dir_);
  for (const std::string& cmd : resumeAndMerge(i)) {
    const auto r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd << ": " << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(journal.string() + ":3: checksum: does not match the row"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(changes(before, snapshot(dir_)), "") << cmd;
  }
}

TEST_F(ResultDirectory, ATornJournalTailIsStillCutAndRunAgain) {
  const int i = busiest();
  const fs::path journal = shard(i) / "journal.csv";
  const std::string trials = readFile(shard(i) / "trials.csv");
  const std::vector<std::string> rows = journalLines(journal);
  ASSERT_GT(rows.size(), 3u);
  // The last two rows lost, the first of them half written (a kill -9 mid-append), and once
  // whole but for its newline.
  for (const std::size_t keep : {rows[rows.size() - 2].size() / 2, rows[rows.size() - 2].size()}) {
    std::string text;
    for (std::size_t i = 0; i + 2 < rows.size(); ++i) text += rows[i] + "\n";
    std::ofstream(journal, std::ios::binary | std::ios::trunc)
        << text << rows[rows.size() - 2].substr(0, keep);
    const auto r = run(resume(i));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(2 run now"), std::string::npos) << r.out;
    EXPECT_EQ(readFile(shard(i) / "trials.csv"), trials);
    EXPECT_EQ(journalLines(journal).size(), rows.size());
  }
}

}  // namespace
}  // namespace hb
