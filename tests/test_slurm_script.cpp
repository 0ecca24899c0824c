// The scripts of `hybridbench slurm`, without SLURM: quoting survives any path (spaces, quotes,
// $(...), backquotes, newlines) through /bin/sh and bash without running anything, the array
// script passes `run SUITE --out DIR/shard-I --shard I/N` to the binary, the merge script
// passes every shard, submit.sh chains the merge on the array's job id; the time, partition
// and job-id parsers.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "suite/slurm_script.hpp"
#include "tests/test_support.hpp"

extern char** environ;

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh directory whose name needs quoting.
fs::path awkwardDir(const std::string& name) {
  const fs::path d = hb::testing::tempDir("slurm_script", name + " it's $HOME");
  return d;
}

// Runs `shell script` in `dir` with extra environment entries; stdout to dir/stdout.
int runScript(const std::string& shell, const fs::path& script, const fs::path& dir,
              const std::vector<std::string>& env = {}) {
  std::vector<std::string> envs(env);
  for (char** e = environ; *e; ++e) {  // minus the variables `env` sets
    const std::string var(*e);
    const std::string name = var.substr(0, var.find('=') + 1);
    if (std::none_of(env.begin(), env.end(),
                     [&](const std::string& x) { return x.rfind(name, 0) == 0; }))
      envs.push_back(var);
  }
  std::vector<char*> envp;
  for (std::string& e : envs) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string sh = shell, path = script.string();
  char* argv[] = {sh.data(), path.data(), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  const std::string out = (dir / "stdout").string();
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, sh.c_str(), &fa, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A stand-in executable that writes its arguments, one per NUL-terminated field, to `log`.
void fakeProgram(const fs::path& p, const fs::path& log, const std::string& extra = "") {
  writeFile(p, "#!/bin/sh\nprintf '%s\\0' \"$@\" >> " + shellQuote(log.string()) + "\n" + extra);
  fs::permissions(p, fs::perms::owner_all);
}

std::vector<std::string> fields(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == '\0') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

const std::vector<std::string> kAwkward = {"plain",
                                           "a b",
                                           "it's",
                                           "x';touch INJECTED;echo '",
                                           "$(touch INJECTED)",
                                           "`touch INJECTED`",
                                           "line\nbreak",
                                           "back\\slash",
                                           "*",
                                           "~",
                                           "\"dq\"",
                                           "-n",
                                           ""};

TEST(SlurmScript, ShellQuoteIsOneLiteralWordInShAndBash) {
  const fs::path d = awkwardDir("quote");
  for (const char* shell : {"/bin/sh", "/bin/bash"})
    for (const std::string& s : kAwkward) {
      writeFile(d / "q.sh", "printf '%s|' " + shellQuote(s) + "\n");
      ASSERT_EQ(runScript(shell, d / "q.sh", d), 0) << s;
      EXPECT_EQ(readFile(d / "stdout"), s + "|") << shell;
      EXPECT_FALSE(fs::exists(d / "INJECTED")) << s;
    }
}

SlurmJob jobIn(const fs::path& d) {
  SlurmJob job;
  job.binary = (d / "hb bin'x").string();
  job.suite = (d / "my suite $(touch INJECTED).yaml").string();
  job.out = (d / "out `dir`").string();
  job.suiteName = "smoke";
  job.shards = 3;
  job.threads = 4;
  job.partition = "debug";
  job.time = "1:30:00";
  return job;
}

TEST(SlurmScript, TheArrayScriptRunsShardIOfNWithTheGivenPaths) {
  const fs::path d = awkwardDir("array");
  const SlurmJob job = jobIn(d);
  fakeProgram(job.binary, d / "args");
  const std::string script = arrayScript(job);
  writeFile(d / "array.sbatch", script);
  ASSERT_EQ(runScript("/bin/bash", d / "array.sbatch", d, {"SLURM_ARRAY_TASK_ID=2"}), 0);
  EXPECT_EQ(fields(readFile(d / "args")),
            (std::vector<std::string>{"run", job.suite, "--out", job.out + "/shard-2", "--shard",
                                      "2/3", "--threads", "4"}));
  EXPECT_FALSE(fs::exists(d / "INJECTED"));
  for (const char* directive :
       {"#SBATCH --array=0-2\n", "#SBATCH --cpus-per-task=4\n", "#SBATCH --partition=debug\n",
        "#SBATCH --time=1:30:00\n", "#SBATCH --job-name=hb-smoke\n"})
    EXPECT_NE(script.find(directive), std::string::npos) << directive;
  // No directive carries a path (sbatch reads them without a shell).
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_EQ(line.find('/'), std::string::npos) << line;
    }
}

TEST(SlurmScript, TheArrayScriptRefusesToRunOutsideAnArrayTask) {
  const fs::path d = awkwardDir("noarray");
  const SlurmJob job = jobIn(d);
  fakeProgram(job.binary, d / "args");
  writeFile(d / "array.sbatch", arrayScript(job));
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_NE(runScript("/bin/bash", d / "array.sbatch", d), 0);
  EXPECT_FALSE(fs::exists(d / "args"));
}

TEST(SlurmScript, TheMergeScriptMergesEveryShard) {
  const fs::path d = awkwardDir("merge");
  SlurmJob job = jobIn(d);
  job.partition.clear(), job.time.clear();
  fakeProgram(job.binary, d / "args");
  const std::string script = mergeScript(job);
  writeFile(d / "merge.sbatch", script);
  ASSERT_EQ(runScript("/bin/bash", d / "merge.sbatch", d), 0);
  EXPECT_EQ(fields(readFile(d / "args")),
            (std::vector<std::string>{"merge", job.out + "/shard-0", job.out + "/shard-1",
                                      job.out + "/shard-2", "--out", job.out + "/merged"}));
  EXPECT_EQ(script.find("--partition"), std::string::npos);
  EXPECT_EQ(script.find("--time"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --kill-on-invalid-dep=yes\n"), std::string::npos);
}

TEST(SlurmScript, SubmitChainsTheMergeOnTheArrayJob) {
  const fs::path d = awkwardDir("submit");
  const SlurmJob job = jobIn(d);
  const fs::path bin = d / "bin";
  fs::create_directories(bin);
  fs::create_directories(fs::path(job.out) / "slurm");
  // The fake sbatch records its directory and arguments and answers like --parsable does.
  fakeProgram(bin / "sbatch", d / "sbatch.log",
              "pwd >> " + shellQuote((d / "pwd.log").string()) +
                  "\ncase \"$*\" in *array.sbatch) echo '41;cluster' ;; *) echo 42 ;; esac\n");
  writeFile(d / "submit.sh", submitScript(job));
  const char* path = std::getenv("PATH");
  ASSERT_EQ(runScript("/bin/sh", d / "submit.sh", d,
                      {"PATH=" + bin.string() + ":" + (path ? path : "/usr/bin:/bin")}),
            0);
  EXPECT_EQ(fields(readFile(d / "sbatch.log")),
            (std::vector<std::string>{"--parsable", "array.sbatch", "--parsable",
                                      "--dependency=afterok:41", "merge.sbatch"}));
  EXPECT_EQ(readFile(d / "pwd.log"), job.out + "/slurm\n" + job.out + "/slurm\n");
  EXPECT_EQ(readFile(d / "stdout"),
            "array job 41 (3 tasks), merge job 42 -> " + job.out + "/merged\n");
  EXPECT_FALSE(fs::exists(d / "INJECTED"));
}

TEST(SlurmScript, TimeLimitsFollowSlurmsFormats) {
  for (const char* ok : {"30", "0", "30:00", "1:30:00", "100:00:00", "2-0", "2-12", "2-12:30",
                         "2-12:30:15", "INFINITE", "UNLIMITED"})
    EXPECT_TRUE(isSlurmTime(ok)) << ok;
  for (const char* bad : {"", "-1", "1:60", "1:2:3:4", "2-24", "2-1:60", "1h", "1 0", "1:", ":1",
                          "1;rm -rf", "1234567", "2-", "-2", "1-2-3", "infinite", "1:2:60"})
    EXPECT_FALSE(isSlurmTime(bad)) << bad;
}

TEST(SlurmScript, PartitionNamesArePlainNamesSeparatedByCommas) {
  for (const char* ok : {"debug", "gpu-a100", "long.q", "a,b", "p_1"})
    EXPECT_TRUE(isPartitionList(ok)) << ok;
  for (const char* bad : {"", "a b", "a,", ",a", "a;b", "$(x)", "a\nb", "a'b"})
    EXPECT_FALSE(isPartitionList(bad)) << bad;
  EXPECT_FALSE(isPartitionList(std::string(201, 'a')));
}

TEST(SlurmScript, JobIdsAreReadFromParsableOutput) {
  EXPECT_EQ(parseJobId("123\n"), 123);
  EXPECT_EQ(parseJobId("123;cluster\n"), 123);
  EXPECT_EQ(parseJobId("7"), 7);
  for (const char* bad : {"", "\n", "abc", "12a", "sbatch: error", "-1", "99999999999999999999"})
    EXPECT_FALSE(parseJobId(bad)) << bad;
}

}  // namespace
}  // namespace hb
