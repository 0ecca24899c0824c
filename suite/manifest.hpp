// manifest.json of a suite: the schema version, the suite file and its FNV-1a hash, seed, commit,
// library and compiler versions, machine, threads and shards, times (s), trial counts, peak memory
// (MB), the tolerance search's grid, resolution and steps, the skipped combinations and the vehicle
// of each environment (m/s).
#pragma once

#include <filesystem>

#include "suite/result_context.hpp"
#include "suite/suite_plan.hpp"

namespace hb::results {

// The version of the result files' meaning, written to manifest.json. 2: a noise tolerance is
// scored over the starts a contender reaches without noise (tolerance.csv's nominal_starts),
// bisected to the declared resolution, with its reported bound, the counts at the bracket's
// ends, a recovery above the first failure and the cell's worst case.
inline constexpr int kResultSchemaVersion = 2;

// `trials`: rows written; `capped`: trials whose plan was stopped by its wall-clock cap.
void writeManifest(const SuitePlan& plan, long trials, long capped,
                   const std::filesystem::path& dir, const ResultContext& ctx);

}  // namespace hb::results
