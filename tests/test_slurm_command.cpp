// `hybridbench slurm` through the executable, without a cluster: bad options and suites are one
// line, exit 2, nothing written; the scripts name the executable and the suite by absolute path;
// --submit runs sbatch (a stand-in on PATH) from DIR/slurm, chains the merge on the array's job
// id and prints both ids; a failing sbatch is exit 1.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/test_support.hpp"

extern char** environ;

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;

const std::string kSmoke = hb::testing::sourcePath("bench/suites/smoke.yaml");

const fs::path& tempRoot() {
  static const fs::path d = hb::testing::tempDir("slurm_command");
  return d;
}

struct Result {
  int code;
  std::string out;  // stdout and stderr
};

// Runs the executable with `args` (no shell), PATH replaced when `path` is given.
Result run(std::vector<std::string> args, const std::string& path = "") {
  args.insert(args.begin(), HB_BINARY);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> envs;
  for (char** e = environ; *e; ++e)
    if (path.empty() || std::string(*e).rfind("PATH=", 0) != 0) envs.emplace_back(*e);
  if (!path.empty()) envs.push_back("PATH=" + path);
  std::vector<char*> envp;
  for (std::string& e : envs) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string log = (tempRoot() / "output").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, HB_BINARY, &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return {-1, "spawn failed"};
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(log)};
}

// A stand-in sbatch in DIR/bin: logs its arguments (NUL-separated) and directory, answers like
// --parsable (array 41 with a cluster suffix, merge 42), or fails with `exitCode`.
std::string fakeSbatch(const fs::path& dir, int exitCode = 0) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch")
      << "#!/bin/sh\nprintf '%s\\0' \"$@\" >> '" << (dir / "sbatch.log").string() << "'\n"
      << "pwd >> '" << (dir / "pwd.log").string() << "'\n"
      << "[ " << exitCode << " -eq 0 ] || { echo 'sbatch: error: no partition' >&2; exit "
      << exitCode << "; }\n"
      << "case \"$*\" in *array.sbatch) echo '41;cluster' ;; *) echo 42 ;; esac\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  return bin.string() + ":/usr/bin:/bin";
}

TEST(SlurmCommand, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path root = tempRoot();
  const fs::path out = root / "bad";
  fs::remove_all(out);
  std::ofstream(root / "a_file") << "x";
  struct Case {
    std::vector<std::string> args;
    std::string names;  // the option or file the message must name
  };
  const std::vector<Case> cases = {
      {{"--shards", "0"}, "--shards"},
      {{"--shards", "1001"}, "--shards"},
      {{"--shards", "-3"}, "--shards"},
      {{"--shards", "abc"}, "--shards"},
      {{"--shards", "999"}, "--shards"},  // more shards than the smoke suite has groups
      {{"--shards", "2", "--threads", "0"}, "--threads"},
      {{"--shards", "2", "--threads", "5000"}, "--threads"},
      {{"--shards", "2", "--time", "1:60"}, "--time"},
      {{"--shards", "2", "--time", "1;touch x"}, "--time"},
      {{"--shards", "2", "--partition", "a b"}, "--partition"},
      {{"--shards", "2", "--partition", "$(touch x)"}, "--partition"},
      {{"--shards", "2", "--partition", "a\nb"}, "--partition"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"slurm", kSmoke, "--out", out.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << c.args[1] << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.args[1];
  }
  // A missing suite, a bad suite, --out naming a file, --submit without sbatch.
  const Result missing =
      run({"slurm", (root / "nope.yaml").string(), "--out", out.string(), "--shards", "2"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("nope.yaml"), std::string::npos) << missing.out;
  std::ofstream(root / "bad.yaml") << "name: x\nseed: -1\n";
  const Result bad =
      run({"slurm", (root / "bad.yaml").string(), "--out", out.string(), "--shards", "2"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("bad.yaml:"), std::string::npos) << bad.out;
  const Result file = run({"slurm", kSmoke, "--out", (root / "a_file").string(), "--shards", "2"});
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.out.find("--out"), std::string::npos) << file.out;
  const Result noSbatch = run({"slurm", kSmoke, "--out", out.string(), "--shards", "2", "--submit"},
                              (root / "empty_path").string());
  EXPECT_EQ(noSbatch.code, 2);
  EXPECT_NE(noSbatch.out.find("--submit: sbatch not found"), std::string::npos) << noSbatch.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SlurmCommand, WritesTheScriptsWithAbsolutePaths) {
  const fs::path out = tempRoot() / "scripts";
  fs::remove_all(out);
  const Result r = run({"slurm", kSmoke, "--out", out.string(), "--shards", "3", "--time",
                        "0:30:00", "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"array.sbatch", "merge.sbatch", "submit.sh"}) {
    ASSERT_TRUE(fs::is_regular_file(out / "slurm" / f)) << f;
    EXPECT_NE(fs::status(out / "slurm" / f).permissions() & fs::perms::owner_exec, fs::perms::none);
  }
  const std::string array = readFile(out / "slurm" / "array.sbatch");
  EXPECT_NE(array.find("hb='" + fs::canonical(HB_BINARY).string() + "'"), std::string::npos)
      << array;
  EXPECT_NE(array.find("suite='" + fs::absolute(kSmoke).lexically_normal().string() + "'"),
            std::string::npos)
      << array;
  EXPECT_NE(array.find("#SBATCH --array=0-2\n"), std::string::npos);
  EXPECT_NE(array.find("#SBATCH --time=0:30:00\n"), std::string::npos);
  EXPECT_NE(array.find("--shard \"$SLURM_ARRAY_TASK_ID/3\" --threads 2"), std::string::npos);
  EXPECT_EQ(array.find("--partition"), std::string::npos);
  EXPECT_NE(r.out.find("submit with: sh '" + (out / "slurm" / "submit.sh").string() + "'"),
            std::string::npos)
      << r.out;
  // Nothing runs yet: no shard directories.
  EXPECT_FALSE(fs::exists(out / "shard-0"));
}

TEST(SlurmCommand, SubmitRunsSbatchAndPrintsTheJobIds) {
  const fs::path root = tempRoot() / "submit";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path out = root / "out dir 'x'";
  const Result r =
      run({"slurm", kSmoke, "--out", out.string(), "--shards", "3", "--submit"}, fakeSbatch(root));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("array job 41 (3 tasks), merge job 42 -> " + out.string() + "/merged\n"),
            std::string::npos)
      << r.out;
  const std::string log = readFile(root / "sbatch.log");
  using namespace std::string_literals;
  EXPECT_EQ(log, "--parsable\0array.sbatch\0--parsable\0--dependency=afterok:41\0merge.sbatch\0"s);
  EXPECT_EQ(readFile(root / "pwd.log"),
            (out / "slurm").string() + "\n" + (out / "slurm").string() + "\n");
}

TEST(SlurmCommand, AFailingSbatchIsExitOne) {
  const fs::path root = tempRoot() / "failing";
  fs::remove_all(root);
  fs::create_directories(root);
  const Result r =
      run({"slurm", kSmoke, "--out", (root / "out").string(), "--shards", "2", "--submit"},
          fakeSbatch(root, 3));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("sbatch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit 3"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hb
