// SuitePlan: a suite expanded into what will run - for every environment, contender, start set
// and noise model that apply to each other, a TrialGroup with its Problem and concrete starts -
// and the TrialTasks of a group at one eps, each with its key and the seed derived from it.
//
// A group is the unit of the noise-tolerance search (its success rate at an eps pools all its
// starts and repeats) and of sharding. Combinations that do not apply (the switching rule on a
// map, the mode-aware adversary against a controller without jumps, a hybrid construction the
// map refuses) are listed as skipped with the reason, never silently dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/env_problem.hpp"
#include "experiment/saddle_starts.hpp"
#include "suite/suite_spec.hpp"

namespace hb {

struct SuiteEnvironmentData {
  const SuiteEnvironment* spec = nullptr;
  std::optional<EnvironmentSpec> map;  // of either dimension; empty for a paper example
  std::shared_ptr<const MapFields> fields;
  int dimension() const { return map ? map->dimension() : 2; }
};

struct TrialGroup {
  int index = 0;  // position in the plan (shard_assignment.hpp deals groups to shards)
  const SuiteEnvironmentData* env = nullptr;
  const SuiteContender* contender = nullptr;
  const SuiteStartSet* startSet = nullptr;
  const SuiteNoise* noise = nullptr;
  std::string family;  // hybrid | switching | single-barrier | ompl
  std::shared_ptr<const Problem> problem;
  std::vector<NamedPoint> starts;
  int repeats = 1;  // trials per start at one eps: suite.trials where draws differ, else 1
  bool zeroNoise() const { return noise->spec.kind == "zero"; }
  // The zero-noise group of the same environment, contender and start set, against which this
  // group's noise tolerance is scored (null for a zero-noise group, or when none applies).
  const TrialGroup* nominal = nullptr;
  // The noise entry as this cell's trials run it: its channel bounds (heading_eps, velocity_eps)
  // kept only where the cell's plant has that channel.
  NoiseSpec noiseSpec;
};

struct SkippedCombination {
  std::string env, contender, startSet, noise, reason;
};

struct TrialTask {
  const TrialGroup* group = nullptr;
  int start = 0;  // index into group->starts
  double eps = 0.0;
  int index = 0;  // repeat
  std::string key;
  std::uint64_t seed = 0;
  bool recordArc = false;
};

struct SuitePlan {
  const SuiteSpec* spec = nullptr;
  std::vector<std::unique_ptr<SuiteEnvironmentData>> envs;
  std::vector<TrialGroup> groups;
  std::vector<SkippedCombination> skipped;
};

// Loads the maps, builds every Problem and start set. Throws FileError for a map file or a start
// set that cannot be used (a point in an obstacle or invalid for a contender), naming the suite
// file's line.
SuitePlan planSuite(const SuiteSpec& spec);

// "env|contender|start_set|start|noise|eps|index", eps printed with %.10g.
std::string trialKey(const TrialGroup& g, int start, double eps, int index);

// The tasks of a group at one eps (zero noise: eps = 0), in start-then-repeat order.
std::vector<TrialTask> groupTasks(const SuiteSpec& spec, const TrialGroup& g, double eps);

// 64-bit FNV-1a: a stable hash (std::hash is not) for seeds and the manifest.
std::uint64_t fnv1a64(const std::string& bytes);

}  // namespace hb
