// Cost-balanced shard assignment: every group in exactly one shard, deterministic, within
// Graham's LPT bound on synthetic costs (where index mod N is far off), and cost estimates that
// follow the plan (more trials cost more, a planner trial costs more than a controller's).
#include <algorithm>
#include <numeric>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "suite/shard_assignment.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

double maxLoad(const std::vector<double>& costs, const std::vector<int>& shardOf, int shards,
               double* minLoad = nullptr) {
  std::vector<double> load(static_cast<std::size_t>(shards), 0.0);
  for (std::size_t i = 0; i < costs.size(); ++i)
    load[static_cast<std::size_t>(shardOf[i])] += costs[i];
  if (minLoad) *minLoad = *std::min_element(load.begin(), load.end());
  return *std::max_element(load.begin(), load.end());
}

// Costs shaped like a suite: an expensive group (a planner) every 4th position, cheap ones
// between, sizes varying.
std::vector<double> syntheticCosts(int n) {
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back(i % 4 == 0 ? 50.0 + (i * 7) % 13 : 1.0 + (i * 5) % 3);
  return c;
}

TEST(ShardAssignment, EveryGroupGoesToExactlyOneShardInRange) {
  const std::vector<double> costs = syntheticCosts(37);
  for (int shards : {1, 2, 3, 4, 7, 37, 50}) {
    const std::vector<int> s = assignShards(costs, shards);
    ASSERT_EQ(s.size(), costs.size());
    for (int k : s) {
      EXPECT_GE(k, 0);
      EXPECT_LT(k, shards);
    }
    // With at least as many groups as shards, no shard is left empty.
    if (shards <= static_cast<int>(costs.size())) {
      EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), static_cast<std::size_t>(shards));
    }
  }
}

TEST(ShardAssignment, IsDeterministicAndBreaksTiesByIndex) {
  const std::vector<double> costs = syntheticCosts(40);
  EXPECT_EQ(assignShards(costs, 4), assignShards(costs, 4));
  // Equal costs: dealt round robin in index order.
  EXPECT_EQ(assignShards({1, 1, 1, 1, 1}, 2), (std::vector<int>{0, 1, 0, 1, 0}));
}

TEST(ShardAssignment, StaysWithinGrahamsBoundWhereIndexModNDoesNot) {
  const std::vector<double> costs = syntheticCosts(40);
  const int shards = 4;
  const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
  const double best = std::max(total / shards, *std::max_element(costs.begin(), costs.end()));
  double lo = 0.0;
  const double hi = maxLoad(costs, assignShards(costs, shards), shards, &lo);
  EXPECT_LE(hi, (4.0 / 3.0) * best);
  EXPECT_LT(hi / lo, 1.2) << hi << " / " << lo;
  // Index mod 4 puts every expensive group on shard 0.
  std::vector<int> mod;
  for (std::size_t i = 0; i < costs.size(); ++i) mod.push_back(static_cast<int>(i % shards));
  double modLo = 0.0;
  const double modHi = maxLoad(costs, mod, shards, &modLo);
  EXPECT_GT(modHi / modLo, 5.0);
}

const char* kPlan = R"(name: t
seed: 3
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid, mu: [2, 3], lambda: 0.4}
  - {name: switching, controller: switching}
start_sets:
  - {name: pts, kind: points, points: [[0, 1], [0.5, 0.5], [0.2, -0.3]]}
  - {name: one, kind: points, points: [[0, 0.5]]}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
  - {kind: separatrix}
eps: [0.01, 0.02]
trials: 3
goal_radius: 0.05
)";

TEST(ShardAssignment, ShardsOfAPlanPartitionItsGroupsInPlanOrder) {
  const SuiteSpec spec = parseSuite(kPlan, "t.yaml");
  const SuitePlan plan = planSuite(spec);
  ASSERT_GT(plan.groups.size(), 10u);
  for (int shards : {1, 2, 3, 5}) {
    std::vector<int> seen(plan.groups.size(), 0);
    for (int s = 0; s < shards; ++s) {
      const std::vector<const TrialGroup*> mine = shardGroups(spec, plan, s, shards);
      EXPECT_FALSE(mine.empty());
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end(),
                                 [](auto* a, auto* b) { return a->index < b->index; }));
      for (const TrialGroup* g : mine) ++seen[static_cast<std::size_t>(g->index)];
      // The same plan gives the same shard, whichever process computes it.
      const SuitePlan again = planSuite(spec);
      std::vector<int> a, b;
      for (const TrialGroup* g : mine) a.push_back(g->index);
      for (const TrialGroup* g : shardGroups(spec, again, s, shards)) b.push_back(g->index);
      EXPECT_EQ(a, b);
    }
    for (int n : seen) EXPECT_EQ(n, 1) << shards << " shards";
  }
  const ShardBalance b = shardBalance(spec, plan, 3);
  EXPECT_EQ(b.load.size(), 3u);
  EXPECT_LT(b.maxOverMin, 1.5);
}

TEST(ShardAssignment, CostGrowsWithTrialsEpsLevelsAndHorizon) {
  const SuiteSpec spec = parseSuite(kPlan, "t.yaml");
  const SuitePlan plan = planSuite(spec);
  const TrialGroup* zero = nullptr;
  const TrialGroup* uniform = nullptr;
  const TrialGroup* small = nullptr;
  for (const TrialGroup& g : plan.groups) {
    if (g.contender->name != plan.groups[0].contender->name) continue;
    if (g.startSet->name == "pts" && g.zeroNoise()) zero = &g;
    if (g.startSet->name == "pts" && g.noise->spec.kind == "uniform") uniform = &g;
    if (g.startSet->name == "one" && g.noise->spec.kind == "uniform") small = &g;
  }
  ASSERT_TRUE(zero && uniform && small);
  // Three starts x three repeats over the eps grid and bisection cost more than one start, and
  // more than a single zero-noise run of three starts.
  EXPECT_GT(estimatedGroupCost(spec, *uniform), 2.5 * estimatedGroupCost(spec, *small));
  EXPECT_GT(estimatedGroupCost(spec, *uniform), estimatedGroupCost(spec, *zero));
  std::string longer = kPlan;
  longer += "horizon: 40\n";
  const SuiteSpec spec40 = parseSuite(longer, "t.yaml");
  const SuitePlan plan40 = planSuite(spec40);
  EXPECT_GT(estimatedGroupCost(spec40, plan40.groups[0]),
            1.5 * estimatedGroupCost(spec, plan.groups[0]));
}

TEST(ShardAssignment, PlannersCostMoreThanControllersAndOptimizingOnesFarMore) {
  const std::string suite = R"(name: p
seed: 1
environments:
  - {name: m, file: )" + hb::testing::sourcePath("environments/maps/paper_ex52.yaml") +
                            R"(}
contenders:
  - {name: hybrid, controller: hybrid}
  - {name: barrier, controller: single-barrier}
  - {name: rrtc, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 5000}
  - {name: replan, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 5000,
     replan_period: 0.5}
  - {name: rrtstar, controller: "ompl:RRTstar", plan_time: 2, plan_iterations: 1500}
start_sets:
  - {name: grid, kind: grid, size: [3, 2], margin: 0.2}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.05
)";
  const SuiteSpec spec = parseSuite(suite, "p.yaml");
  const SuitePlan plan = planSuite(spec);
  auto perTrial = [&](const std::string& contender) {
    for (const TrialGroup& g : plan.groups)
      if (g.contender->name == contender)
        return estimatedGroupCost(spec, g) / (static_cast<double>(g.starts.size()) * g.repeats);
    ADD_FAILURE() << "no group of " << contender;
    return 0.0;
  };
  EXPECT_GT(perTrial("rrtc"), perTrial("hybrid"));
  EXPECT_GT(perTrial("rrtc"), perTrial("barrier"));
  EXPECT_GT(perTrial("replan"), 1.2 * perTrial("rrtc"));  // a plan every 0.5 s
  // RRT* spends its whole iteration budget on every plan.
  EXPECT_GT(perTrial("rrtstar"), 50.0 * perTrial("hybrid"));
  EXPECT_GT(perTrial("rrtstar"), 10.0 * perTrial("replan"));
}

}  // namespace
}  // namespace hb
