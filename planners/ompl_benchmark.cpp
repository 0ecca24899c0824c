#include "planners/ompl_benchmark.hpp"

#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "core/rng.hpp"

namespace hb {
namespace ob = ompl::base;
namespace og = ompl::geometric;

void runOmplBenchmark(const BenchmarkProblem& problem, const std::vector<std::string>& planners,
                      const PlannerSpec& spec, int runs, std::uint64_t seed,
                      const std::string& logPath) {
  // The problem of plan() (seeded space, validity, objective), handed to a SimpleSetup.
  const OmplSetup o = makeOmplSetup(problem.context, spec, problem.start, seed);
  og::SimpleSetup ss(o.si);
  const auto* goal = o.pdef->getGoal()->as<ob::GoalState>();
  const ob::ScopedState<> s(o.si->getStateSpace(), o.pdef->getStartState(0));
  const ob::ScopedState<> g(o.si->getStateSpace(), goal->getState());
  ss.setStartAndGoalStates(s, g, goal->getThreshold());
  ss.setOptimizationObjective(o.pdef->getOptimizationObjective());
  ss.setup();
  ompl::tools::Benchmark b(ss, problem.name);
  // Without progress properties: OMPL's Benchmark reads them from another thread during solve(),
  // a data race that crashed BIT* (in NearestNeighborsGNATNoThreadSafety) about one run in ten.
  for (std::size_t i = 0; i < planners.size(); ++i)
    b.addPlanner(makePlanner(planners[i], o.si, deriveSeed(seed, 500 + i), false));
  ompl::tools::Benchmark::Request req(spec.timeBudget, 4096.0, static_cast<unsigned>(runs), 0.05,
                                      false, false, spec.simplify);
  b.benchmark(req);
  if (!b.saveResultsToFile(logPath.c_str())) throw std::runtime_error("cannot write " + logPath);
}

}  // namespace hb
