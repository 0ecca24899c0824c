// `hybridbench slurm` (see slurm_command.hpp).
#include "bench/cli/slurm_command.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "bench/cli/commands.hpp"
#include "core/errors.hpp"
#include "environments/yaml_fields.hpp"
#include "experiment/result_writer.hpp"
#include "suite/shard_assignment.hpp"
#include "suite/slurm_script.hpp"
#include "suite/suite_plan.hpp"

extern char** environ;

namespace hb {

namespace {

namespace fs = std::filesystem;

struct SlurmOptions {
  std::string suite, out, partition, time;
  int shards = 0, threads = 1;
  bool submit = false;
};

// The first executable `name` on PATH, or empty. Resolved before forking, so that the child only
// calls async-signal-safe functions.
std::string findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = dirs.substr(at, colon - at);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    at = colon + 1;
  }
  return "";
}

// Runs `program args...` in `dir` without a shell and returns its standard output (at most
// 64 KiB kept); its standard error passes through. Throws std::runtime_error unless it exits 0.
std::string runCaptured(const std::string& program, const std::vector<std::string>& args,
                        const fs::path& dir) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string cdir = dir.string();
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(strerror(errno)));
  if (pid == 0) {
    if (::dup2(fds[1], 1) < 0 || ::chdir(cdir.c_str()) != 0) ::_exit(126);
    ::execve(cargv[0], cargv.data(), environ);
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    if (out.size() < 65536) out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(
        program + " " + args.back() + " failed (" +
        (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : "killed by a signal") +
        "); the scripts are in " + cdir);
  return out;
}

long submit(const std::string& sbatch, const std::vector<std::string>& args, const fs::path& dir) {
  const std::string out = runCaptured(sbatch, args, dir);
  const auto id = parseJobId(out);
  if (!id) throw std::runtime_error("sbatch " + args.back() + ": no job id in its output");
  return *id;
}

void writeScript(const fs::path& p, const std::string& text) {
  writeFileAtomically(p, text);
  fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

// Every check before anything is written.
void validate(const SlurmOptions& o) {
  if (o.shards < 1 || o.shards > kMaxSlurmShards)
    throw UsageError("--shards: must be in 1.." + std::to_string(kMaxSlurmShards) + " (got " +
                     std::to_string(o.shards) + ")");
  if (o.threads < 1 || o.threads > kMaxSlurmThreads)
    throw UsageError("--threads: must be in 1.." + std::to_string(kMaxSlurmThreads) + " (got " +
                     std::to_string(o.threads) + ")");
  if (!o.partition.empty() && !isPartitionList(o.partition))
    throw UsageError(
        "--partition: must be partition names of letters, digits, '_', '-', '.' separated by "
        "commas, at most 200 characters");
  if (!o.time.empty() && !isSlurmTime(o.time))
    throw UsageError(
        "--time: must be a SLURM time limit: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S or INFINITE");
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec))
    throw UsageError("--out: " + o.out + " exists and is not a directory");
}

// The job with absolute paths: the executable itself, the suite, DIR (no trailing slash).
SlurmJob jobOf(const SlurmOptions& o, const SuiteSpec& spec) {
  SlurmJob job;
  job.binary = fs::read_symlink("/proc/self/exe").string();
  job.suite = fs::absolute(o.suite).lexically_normal().string();
  job.out = fs::absolute(o.out).lexically_normal().string();
  while (job.out.size() > 1 && job.out.back() == '/') job.out.pop_back();
  job.suiteName = spec.name, job.shards = o.shards, job.threads = o.threads;
  job.partition = o.partition, job.time = o.time;
  return job;
}

// DIR/slurm/{array.sbatch,merge.sbatch,submit.sh}; returns DIR/slurm.
fs::path writeScripts(const SlurmJob& job) {
  const fs::path dir = fs::path(job.out) / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("--out: cannot create " + dir.string() + ": " + ec.message());
  writeScript(dir / "array.sbatch", arrayScript(job));
  writeScript(dir / "merge.sbatch", mergeScript(job));
  writeScript(dir / "submit.sh", submitScript(job));
  return dir;
}

}  // namespace

Command addSlurm(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "slurm", "Write (and with --submit, submit) a SLURM job array of a suite's shards + merge");
  auto o = std::make_shared<SlurmOptions>();
  cmd->add_option("suite", o->suite, "Suite file (YAML)")->required();
  cmd->add_option("--out", o->out, "Result directory: DIR/shard-I, DIR/merged, DIR/slurm")
      ->required();
  cmd->add_option("--shards", o->shards, "Array tasks, one shard each (1..1000)")->required();
  cmd->add_option("--partition", o->partition, "SLURM partition (default: the cluster's)");
  cmd->add_option("--time", o->time, "Time limit per task, e.g. 2:00:00 (default: partition's)");
  cmd->add_option("--threads", o->threads, "Threads per shard = --cpus-per-task (default 1)");
  cmd->add_flag("--submit", o->submit, "Submit with sbatch and print the job ids");
  return [o] {
    validate(*o);
    const std::string sbatch = o->submit ? findOnPath("sbatch") : "";
    if (o->submit && sbatch.empty()) throw UsageError("--submit: sbatch not found on PATH");
    SuiteSpec spec;
    SuitePlan plan;
    try {
      spec = loadSuite(o->suite);
      plan = planSuite(spec);
    } catch (const FileError& e) {
      throw UsageError(e.what());
    }
    const int groups = static_cast<int>(plan.groups.size());
    if (o->shards > groups)
      throw UsageError("--shards: " + std::to_string(o->shards) + " exceeds the suite's " +
                       std::to_string(groups) + " trial groups (a shard would be empty)");
    const SlurmJob job = jobOf(*o, spec);
    inputsValidated();  // the CLI fuzzer stops here: nothing written, nothing submitted
    const fs::path dir = writeScripts(job);
    const ShardBalance b = shardBalance(spec, plan, o->shards);
    std::printf("%s: %d trial groups in %d shards (estimated cost per shard max/min %.2f)\n",
                spec.name.c_str(), groups, o->shards, b.maxOverMin);
    if (!o->submit) {
      std::printf("wrote %s/{array.sbatch,merge.sbatch,submit.sh}; submit with: sh %s\n",
                  dir.c_str(), shellQuote((dir / "submit.sh").string()).c_str());
      return 0;
    }
    const long array = submit(sbatch, {"--parsable", "array.sbatch"}, dir);
    const long merge = submit(
        sbatch, {"--parsable", "--dependency=afterok:" + std::to_string(array), "merge.sbatch"},
        dir);
    std::printf("array job %ld (%d tasks), merge job %ld -> %s\n", array, o->shards, merge,
                mergedDir(job).c_str());
    return 0;
  };
}

}  // namespace hb
