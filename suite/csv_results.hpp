// The CSV result files of a suite: trials.csv and timings.csv (one row a trial, in group, eps,
// task order, ids from 0), summary.csv (per cell: rate, 95 % Wilson interval, outcome counts,
// means), summary_by_tag.csv (the rate per start tag - whose saddle a start is - in the groups
// whose start set holds tagged starts) and tolerance.csv (per noisy group: eps*, status, final
// bracket). Written atomically.
#pragma once

#include <filesystem>
#include <vector>

#include "suite/result_aggregation.hpp"

namespace hb::results {

// Writes trials.csv and timings.csv; returns the number of trials written.
long writeTrials(const std::vector<GroupRows>& all, const std::filesystem::path& dir);
void writeSummary(const std::vector<GroupRows>& all, const std::filesystem::path& dir);
void writeTagSummary(const std::vector<GroupRows>& all, const std::filesystem::path& dir);
void writeTolerance(const std::vector<ToleranceRow>& rows, const std::filesystem::path& dir);

}  // namespace hb::results
