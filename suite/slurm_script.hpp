// SlurmJob and the scripts of `hybridbench slurm`: an sbatch job array that runs one shard of a
// suite per array task, a merge job that combines the shards once all of them succeeded, and a
// submit.sh that submits both (the merge with --dependency=afterok on the array). Pure text
// generation, testable without SLURM; slurm_command.hpp validates the inputs and submits.
//
// Every path is written single-quoted for the shell (shellQuote), so paths with spaces, quotes,
// `$`, backquotes or newlines reach `hybridbench` unchanged and are never interpreted. #SBATCH
// directives carry only validated values (array range, job name, partition, time, cpus), never a
// path: sbatch parses those lines itself, without a shell. The jobs' logs go to sbatch's default
// slurm-%A_%a.out / slurm-%j.out in the directory sbatch is started from (DIR/slurm).
#pragma once

#include <optional>
#include <string>

namespace hb {

struct SlurmJob {
  std::string binary;     // absolute path of the hybridbench executable
  std::string suite;      // absolute path of the suite file
  std::string out;        // absolute result directory: shards in OUT/shard-I, merge in OUT/merged
  std::string suiteName;  // the suite's name (a plain name), for the job names
  int shards = 1;         // 1 <= shards <= kMaxSlurmShards
  int threads = 1;        // threads per shard = --cpus-per-task
  std::string partition;  // empty: the cluster's default partition
  std::string time;       // SLURM time limit per task; empty: the partition's default
};

// The largest --shards: SLURM's default MaxArraySize is 1001 (task ids 0..1000).
inline constexpr int kMaxSlurmShards = 1000;
inline constexpr int kMaxSlurmThreads = 1024;

// `s` as one word for POSIX sh and bash: 'a'\''b' for a'b.
std::string shellQuote(const std::string& s);

// A SLURM time limit: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S (minutes, seconds < 60, hours < 24
// after a day count, at most 6 digits in the leading field), or INFINITE / UNLIMITED.
bool isSlurmTime(const std::string& t);

// A partition name, or a comma-separated list of them: letters, digits, '_', '-', '.'; at most
// 200 characters.
bool isPartitionList(const std::string& p);

// The sbatch scripts and the submit script.
std::string arrayScript(const SlurmJob& job);
std::string mergeScript(const SlurmJob& job);
std::string submitScript(const SlurmJob& job);

// The job id in `sbatch --parsable` output ("123" or "123;cluster", then a newline), if any.
std::optional<long> parseJobId(const std::string& parsableOutput);

// OUT/shard-I, and OUT/merged (where the merge job writes).
std::string shardDir(const SlurmJob& job, int shard);
std::string mergedDir(const SlurmJob& job);

}  // namespace hb
