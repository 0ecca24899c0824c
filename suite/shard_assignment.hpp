// Shard assignment: which trial groups shard I of N (`run --shard I/N`) runs. A cell (one
// environment, contender and start set) stays whole: its noisy groups are the units of the
// noise-tolerance search, each scored over the starts its zero-noise group reaches. A shard's
// load is the sum of its cells' estimated costs, and cells are dealt
// longest-processing-time-first: by decreasing cost (ties: lower plan index first), each to the
// shard with the smallest load so far (ties: the lower shard). That keeps the largest shard within
// 4/3 of the best possible split (Graham's bound) and, unlike index mod N, does not put several
// expensive planner groups on one shard.
//
// The cost is estimated from the plan alone, never from timings, so every shard (and merge)
// computes the same assignment on any machine: trials per eps level (starts x repeats) x eps
// levels (the grid plus the expected bisection rounds) x the cost of one trial, which grows
// with the horizon, the map's obstacle count, the noise's switching rate and, for planner
// contenders, the planner's iteration budget and replanning period (constants in the .cpp,
// calibrated on the paper suite's per-trial wall times), in arbitrary units.
#pragma once

#include <vector>

#include "suite/suite_plan.hpp"

namespace hb {

// Estimated cost of one group, > 0 (arbitrary units: only ratios matter).
double estimatedGroupCost(const SuiteSpec& spec, const TrialGroup& g);

// Longest-processing-time-first: the shard (0..shards-1) of each cost, in input order.
// Deterministic for given costs; shards >= 1.
std::vector<int> assignShards(const std::vector<double>& costs, int shards);

// The groups of shard I of N, in plan order.
std::vector<const TrialGroup*> shardGroups(const SuiteSpec& spec, const SuitePlan& plan, int shard,
                                           int shards);

// The estimated load of every shard and the ratio of the largest to the smallest (inf when a
// shard is empty).
struct ShardBalance {
  std::vector<double> load;
  double maxOverMin = 1.0;
};
ShardBalance shardBalance(const SuiteSpec& spec, const SuitePlan& plan, int shards);

}  // namespace hb
