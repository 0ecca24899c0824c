// InputIdentity: what a suite's trials depend on, as content hashes - the suite file's bytes,
// every map file it names (so the defaults a trial takes from a map are covered too) and the
// program that runs the trials (the executable's bytes; its commit is kept for the reader).
//
// A result directory records its identity in DIR/inputs.json when the run starts. Resuming a
// run, and merging shards, recompute it and refuse when anything differs, naming the file that
// changed: a journal never holds trials of two different inputs under the same keys.
//
// Hashes are SHA-256 in lower-case hex, the same digests `sha256sum FILE` prints, so a user can
// check which file a directory was made from. Paths are recorded for the reader but not compared:
// a directory may be resumed from another checkout or cluster node as long as the bytes agree.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "suite/suite_spec.hpp"

namespace hb {

struct InputFile {
  std::string role;    // "suite", "map <name>" or "program"
  std::string path;    // as resolved when the identity was taken (informational)
  std::string sha256;  // of the bytes
};

struct InputIdentity {
  std::vector<InputFile> files;  // suite first, then maps in suite order, then the program
  std::string commit;            // the program's `git describe` (informational)

  std::string toJson() const;
  // Throws UsageError naming `source` when the text is not an inputs.json.
  static InputIdentity fromJson(const std::string& text, const std::string& source);

  // Empty when `current` has the same inputs as *this (the recorded one); else one phrase
  // naming the first input that differs, e.g. "map paper_ex52 (environments/maps/x.yaml)
  // changed".
  std::optional<std::string> differenceTo(const InputIdentity& current) const;
};

// SHA-256 of bytes, lower-case hex.
std::string sha256Hex(const std::string& bytes);

// The program's path as /proc/self/exe names it (`procLink`), without the " (deleted)" Linux
// appends once the file was replaced or removed while the process runs.
std::string runningProgramPath(const std::string& procLink);

// The identity of `spec` as run by the executable at `program` (default: this process's own,
// /proc/self/exe). Throws std::runtime_error naming a file that cannot be read.
InputIdentity identifyInputs(const SuiteSpec& spec, const std::filesystem::path& program = {});

}  // namespace hb
