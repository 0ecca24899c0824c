// The scripts of `hybridbench slurm` (see slurm_script.hpp).
#include "suite/slurm_script.hpp"

#include <cctype>
#include <vector>

namespace hb {

namespace {

bool allDigits(const std::string& s, std::size_t minLen, std::size_t maxLen) {
  if (s.size() < minLen || s.size() > maxLen) return false;
  for (unsigned char c : s)
    if (!std::isdigit(c)) return false;
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

// A field after the leading one: one or two digits, below `limit`.
bool smallField(const std::string& s, int limit) {
  return allDigits(s, 1, 2) && std::stoi(s) < limit;
}

// The #SBATCH lines both jobs share.
std::string commonDirectives(const SlurmJob& job) {
  std::string s = "#SBATCH --cpus-per-task=" + std::to_string(job.threads) + "\n";
  if (!job.partition.empty()) s += "#SBATCH --partition=" + job.partition + "\n";
  if (!job.time.empty()) s += "#SBATCH --time=" + job.time + "\n";
  return s;
}

// A job name from the suite's name: its plain-name characters only (sbatch reads the directive
// line itself, so nothing else may get there).
std::string jobName(const SlurmJob& job, const std::string& suffix) {
  std::string name = "hb-";
  for (unsigned char c : job.suiteName)
    if (std::isalnum(c) || c == '_' || c == '-' || c == '.') name += static_cast<char>(c);
  return name + suffix;
}

}  // namespace

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

bool isSlurmTime(const std::string& t) {
  if (t == "INFINITE" || t == "UNLIMITED") return true;
  const std::size_t dash = t.find('-');
  if (dash != std::string::npos) {  // D-H, D-H:M, D-H:M:S
    if (!allDigits(t.substr(0, dash), 1, 6)) return false;
    const std::vector<std::string> f = split(t.substr(dash + 1), ':');
    if (f.size() > 3 || !smallField(f[0], 24)) return false;
    for (std::size_t i = 1; i < f.size(); ++i)
      if (!smallField(f[i], 60)) return false;
    return true;
  }
  const std::vector<std::string> f = split(t, ':');  // M, M:S, H:M:S
  if (f.size() > 3 || !allDigits(f[0], 1, 6)) return false;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (!smallField(f[i], 60)) return false;
  return true;
}

bool isPartitionList(const std::string& p) {
  if (p.empty() || p.size() > 200) return false;
  for (const std::string& name : split(p, ',')) {
    if (name.empty()) return false;
    for (unsigned char c : name)
      if (!std::isalnum(c) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

std::string shardDir(const SlurmJob& job, int shard) {
  return job.out + "/shard-" + std::to_string(shard);
}

std::string mergedDir(const SlurmJob& job) {
  return job.out + "/merged";
}

std::string arrayScript(const SlurmJob& job) {
  const std::string n = std::to_string(job.shards);
  return "#!/bin/bash\n"
         "# Suite '" +
         job.suiteName + "' as " + n +
         " shards, one per array task (written by `hybridbench slurm`).\n"
         "# A task that died: `sbatch --array=I array.sbatch` from this directory re-runs shard I\n"
         "# (its run resumes the shard's journal); then submit merge.sbatch again.\n"
         "#SBATCH --job-name=" +
         jobName(job, "") + "\n#SBATCH --array=0-" + std::to_string(job.shards - 1) + "\n" +
         commonDirectives(job) +
         "set -euo pipefail\n"
         ": \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is a job array}\"\n"
         "hb=" +
         shellQuote(job.binary) + "\nsuite=" + shellQuote(job.suite) +
         "\nout=" + shellQuote(job.out) +
         "\n"
         "exec \"$hb\" run \"$suite\" --out \"$out/shard-$SLURM_ARRAY_TASK_ID\" \\\n"
         "  --shard \"$SLURM_ARRAY_TASK_ID/" +
         n + "\" --threads " + std::to_string(job.threads) + "\n";
}

std::string mergeScript(const SlurmJob& job) {
  return "#!/bin/bash\n"
         "# Merges the " +
         std::to_string(job.shards) + " shards of suite '" + job.suiteName +
         "' into merged/ (written by `hybridbench slurm`;\n"
         "# submitted with --dependency=afterok on the array job: it runs once every shard\n"
         "# succeeded, and is cancelled when one failed).\n"
         "#SBATCH --job-name=" +
         jobName(job, "-merge") + "\n#SBATCH --kill-on-invalid-dep=yes\n" + commonDirectives(job) +
         "set -euo pipefail\n"
         "hb=" +
         shellQuote(job.binary) + "\nout=" + shellQuote(job.out) +
         "\n"
         "shards=()\n"
         "for ((i = 0; i < " +
         std::to_string(job.shards) +
         "; i++)); do shards+=(\"$out/shard-$i\"); done\n"
         "exec \"$hb\" merge \"${shards[@]}\" --out \"$out/merged\"\n";
}

std::string submitScript(const SlurmJob& job) {
  return "#!/bin/sh\n"
         "# Submits the shards of suite '" +
         job.suiteName +
         "' as one job array and the merge job after it\n"
         "# (afterok). The jobs' logs go to this directory (slurm-*.out).\n"
         "set -eu\n"
         "out=" +
         shellQuote(job.out) +
         "\n"
         "cd \"$out/slurm\"\n"
         "array=$(sbatch --parsable array.sbatch)\n"
         "array=${array%%;*}\n"
         "merge=$(sbatch --parsable --dependency=afterok:\"$array\" merge.sbatch)\n"
         "merge=${merge%%;*}\n"
         "printf 'array job %s (%s tasks), merge job %s -> %s\\n' \"$array\" " +
         std::to_string(job.shards) + " \"$merge\" \"$out/merged\"\n";
}

std::optional<long> parseJobId(const std::string& text) {
  std::size_t i = 0;
  long id = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    if (id > 100'000'000'000L) return std::nullopt;  // no job id has 12 digits
    id = id * 10 + (text[i] - '0');
    ++i;
  }
  if (i == 0) return std::nullopt;
  if (i < text.size() && text[i] != ';' && text[i] != '\n' && text[i] != '\r') return std::nullopt;
  return id;
}

}  // namespace hb
