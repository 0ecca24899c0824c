// The suite runner's overhead per trial: the same trials of bench/suites/smoke.yaml run bare
// (runTrial) and as the runner runs them (runSuiteTrial: the record, its CSV row, a journal
// append every 64 trials). Target: the runner within 5 % of the bare simulation.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "experiment/trial.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_runner.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;

struct SmokePlan {
  SuiteSpec spec;
  SuitePlan plan;
  std::vector<TrialTask> tasks;  // paper_ex52, hybrid, uniform noise at the largest eps
};

const SmokePlan& smoke() {
  static const SmokePlan* p = [] {
    auto* s = new SmokePlan;
    s->spec = loadSuite(std::string(HB_SOURCE_DIR) + "/bench/suites/smoke.yaml");
    s->plan = planSuite(s->spec);
    for (const TrialGroup& g : s->plan.groups)
      if (g.env->spec->name == "paper_ex52" && g.contender->name == "hybrid" &&
          g.noise->spec.kind == "uniform")
        for (TrialTask& t : groupTasks(s->spec, g, s->spec.eps.back())) s->tasks.push_back(t);
    return s;
  }();
  return *p;
}

void BM_Suite_BareTrial(benchmark::State& state) {
  const SmokePlan& s = smoke();
  std::size_t i = 0;
  for (auto _ : state) {
    const TrialTask& t = s.tasks[i++ % s.tasks.size()];
    TrialSpec ts;
    ts.start = t.group->starts[static_cast<std::size_t>(t.start)].x;
    ts.noise = t.group->noiseSpec;
    ts.noise.eps = t.eps;
    ts.simulation = s.spec.simulation;
    ts.goalRadius = s.spec.goalRadius;
    ts.seed = t.seed;
    benchmark::DoNotOptimize(runTrial(*t.group->problem, ts));
  }
}
BENCHMARK(BM_Suite_BareTrial)->Unit(benchmark::kMillisecond);

void BM_Suite_RunnerTrial(benchmark::State& state) {
  const SmokePlan& s = smoke();
  const fs::path dir = fs::temp_directory_path() / "hb_bench_suite";
  fs::remove_all(dir);
  fs::create_directories(dir);
  TrialJournal journal(dir / "journal.csv");
  std::vector<TrialRecord> batch;
  std::size_t i = 0;
  for (auto _ : state) {
    const TrialTask& t = s.tasks[i % s.tasks.size()];
    TrialRecord r = runSuiteTrial(s.spec, t, dir);
    r.index = static_cast<int>(i++);  // a fresh key, so every append writes
    batch.push_back(std::move(r));
    if (batch.size() == 64) {
      journal.append(batch);
      batch.clear();
    }
  }
  journal.append(batch);
  fs::remove_all(dir);
}
BENCHMARK(BM_Suite_RunnerTrial)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb
