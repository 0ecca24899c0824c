// A pure planning benchmark of named planners on one map with OMPL's own ompl::tools::Benchmark,
// whose log (saveResultsToFile) `ompl_benchmark_statistics` turns into an SQLite database. The
// same seeded space, validity checker and objective as plan() (planners/ompl_planner.hpp); each
// run stops at its time limit (OMPL's Benchmark knows no iteration budget), so runs of anytime
// planners are not reproducible.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planners/ompl_planner.hpp"

namespace hb {

struct BenchmarkProblem {
  std::string name;  // the experiment's name in the log (the map's name)
  PlanningContext context;
  Vec start;  // size context.dimension()
};

// Runs `runs` runs of each planner with spec.timeBudget seconds each (spec.simplify: OMPL's
// simplification of solutions) and writes the log to `logPath`. Throws std::runtime_error when
// the log cannot be written.
void runOmplBenchmark(const BenchmarkProblem& problem, const std::vector<std::string>& planners,
                      const PlannerSpec& spec, int runs, std::uint64_t seed,
                      const std::string& logPath);

}  // namespace hb
