#include "suite/env_reports.hpp"

#include <nlohmann/json.hpp>

#include "experiment/env_report.hpp"
#include "experiment/env_report3d.hpp"
#include "experiment/result_writer.hpp"

namespace hb::results {

namespace fs = std::filesystem;

namespace {

// A paper example in the shape of a map report: its region, its targets, no obstacles.
nlohmann::json exampleJson(const SuiteEnvironment& e) {
  const MultiTargetEnvironment m = example51();
  nlohmann::json targets = nlohmann::json::array();
  for (const Vec& t : m.targets) targets.push_back({t[0], t[1]});
  return {{"name", e.name},
          {"example", e.example},
          {"bounds",
           {{"lo", {m.region.lo[0], m.region.lo[1]}}, {"hi", {m.region.hi[0], m.region.hi[1]}}}},
          {"target", targets[0]},
          {"targets", targets},
          {"obstacles", nlohmann::json::array()},
          {"wedges", {{"1", nlohmann::json::array()}, {"2", nlohmann::json::array()}}},
          {"critical_points", nlohmann::json::object()},
          {"hybrid", {{"valid", true}, {"reasons", nlohmann::json::array()}}}};
}

}  // namespace

void writeEnvironments(const SuitePlan& plan, const fs::path& dir) {
  fs::create_directories(dir / "envs");
  for (const auto& env : plan.envs) {
    if (env->map && env->map->dimension() == 3) {
      writeFileAtomically(
          dir / "envs" / (env->spec->name + ".json"),
          envJson3d(*env->map, *env->fields, mapHysteresis(*env->map, HysteresisParameters{}))
                  .dump(2) +
              "\n");
      continue;
    }
    if (!env->map) {
      writeFileAtomically(dir / "envs" / (env->spec->name + ".json"),
                          exampleJson(*env->spec).dump(2) + "\n");
      continue;
    }
    const HybridValidity h = checkHybridConstruction(*env->map, *env->fields);
    writeFileAtomically(dir / "envs" / (env->spec->name + ".json"),
                        envJson(*env->map, *env->fields, h).dump(2) + "\n");
  }
}

}  // namespace hb::results
