#include "suite/manifest.hpp"

#include <Eigen/Core>
#include <cstdio>
#include <string>
#include <thread>

#include <fcl/config.h>
#include <nlohmann/json.hpp>

#include "experiment/result_writer.hpp"
#include "hb_git_commit.hpp"  // HB_GIT_COMMIT, generated at build time
#include "plants/plant_registry.hpp"
#include "suite/platform_probe.hpp"
#include "suite/result_aggregation.hpp"

namespace hb::results {

namespace fs = std::filesystem;

void writeManifest(const SuitePlan& plan, long trials, long capped, const fs::path& dir,
                   const ResultContext& ctx) {
  const SuiteSpec& spec = *plan.spec;
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(spec.text)));
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedCombination& s : plan.skipped)
    skipped.push_back({{"env", s.env},
                       {"contender", s.contender},
                       {"start_set", s.startSet},
                       {"noise", s.noise},
                       {"reason", s.reason}});
  nlohmann::json m = {
      {"schema_version", kResultSchemaVersion},
      {"suite", spec.name},
      {"suite_file", spec.file},
      {"suite_fnv1a64", hash},
      {"seed", spec.seed},
      {"commit", HB_GIT_COMMIT},
      {"versions",
       {{"ompl", omplVersion()},
        {"fcl", FCL_VERSION},
        {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                      "." + std::to_string(EIGEN_MINOR_VERSION)},
        {"compiler", __VERSION__}}},
      {"machine",
       {{"host", hostName()},
        {"cpu", cpuModel()},
        {"hardware_threads", std::thread::hardware_concurrency()}}},
      {"threads", ctx.threads},
      {"shards", ctx.shards},
      {"finished", utcNow()},
      {"wall_time", ctx.wallSeconds},
      {"trials", trials},
      {"trials_run", ctx.trialsRun},
      {"trials_plan_capped", capped},
      {"trials_per_second", ctx.wallSeconds > 0 ? ctx.trialsRun / ctx.wallSeconds : 0.0},
      {"groups", plan.groups.size()},
      {"peak_rss_mb", peakRssMegabytes()},
      {"tolerance",
       {{"eps", spec.eps},
        {"resolution", spec.toleranceResolution},
        {"max_steps", spec.toleranceMaxSteps}}},
      {"skipped", skipped}};
  nlohmann::json v = nlohmann::json::object();
  for (const auto& [env, vehicle] : vehicles(plan))
    v[env] = {{"max_speed", vehicle.bounded() ? nlohmann::json(vehicle.maxSpeed) : nullptr},
              {"plant", vehicle.plant},
              {"vehicle", describe(vehicle)}};
  m["vehicles"] = v;
  writeFileAtomically(dir / "manifest.json", m.dump(2) + "\n");
}

}  // namespace hb::results
