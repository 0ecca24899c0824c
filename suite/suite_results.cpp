// Result files of a suite run (see suite_results.hpp): each file's writer is its own unit here.
#include "suite/suite_results.hpp"

#include <cstdio>

#include "suite/csv_results.hpp"
#include "suite/env_reports.hpp"
#include "suite/manifest.hpp"
#include "suite/markdown_summary.hpp"
#include "suite/ompl_export.hpp"

namespace hb {

namespace fs = std::filesystem;
using namespace results;

long writeSuiteResults(const SuitePlan& plan, const std::vector<const TrialGroup*>& groups,
                       const RecordMap& records, const fs::path& dir, const ResultContext& ctx) {
  const SuiteSpec& spec = *plan.spec;
  const std::vector<GroupRows> all = collect(spec, groups, records);
  const long n = writeTrials(all, dir);
  writeSummary(all, dir);
  writeTagSummary(all, dir);
  const std::vector<ToleranceRow> tol = tolerances(spec, all, records);
  writeTolerance(tol, dir);
  writeMarkdown(plan, all, tol, dir);
  writeOmplLogs(plan, all, dir, ctx);
  writeEnvironments(plan, dir);
  long capped = 0;
  for (const GroupRows& g : all)
    for (const auto& [eps, rows] : g.byEps)
      for (const TrialRecord* r : rows) capped += r->planCapped ? 1 : 0;
  if (capped > 0)
    std::fprintf(stderr,
                 "warning: %ld trial(s) had a plan stopped by its wall-clock cap: their rows "
                 "(plan_capped = 1) may differ in another run; raise plan_time\n",
                 capped);
  writeManifest(plan, n, capped, dir, ctx);
  return n;
}

}  // namespace hb
