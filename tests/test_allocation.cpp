// The step loop allocates nothing: the number of heap allocations of a trial (arc not recorded)
// does not depend on how many steps, events and noise changes it takes.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/trial.hpp"
#include "test_systems.hpp"

#include "allocation_counter.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

// One trial without a goal set (it runs to the horizon), from the noise model's construction
// to the result.
long allocationsOfTrial(const Problem& p, const std::string& noise, double eps, double horizon,
                        const Vec& x0 = testing::v2(0.0005, 1.0)) {
  NoiseSpec n;
  n.kind = noise;
  n.eps = eps;
  n.tau = 0.01;
  SimulationOptions o;
  o.horizon = horizon;
  o.recordArc = false;
  NoiseRegistry::global();  // built on first use, once per process: not a trial's allocation
  const long before = hb::testing::allocationCount();
  auto model = makeNoise(n, NoiseContext{p.boundary, x0, {}, {}});
  const SimulationResult r = Simulator(o).run(*p.system, *model, x0, 0, {}, 3);
  const long used = hb::testing::allocationCount() - before;
  EXPECT_GE(r.stats.steps, 100 * horizon);
  return used;
}

TEST(Allocation, TrialAllocationsDoNotGrowWithItsLength) {
  for (const char* kind : {"hybrid", "switching"}) {
    ControllerSpec spec;
    spec.kind = kind;
    const Problem p = makeExample51(spec);
    for (const char* noise : {"uniform", "separatrix", "mode-aware", "binary"}) {
      const long shortRun = allocationsOfTrial(p, noise, 0.001, 2.0);
      const long longRun = allocationsOfTrial(p, noise, 0.001, 20.0);
      EXPECT_EQ(shortRun, longRun) << kind << " " << noise;
      EXPECT_LT(shortRun, 20) << kind << " " << noise;
    }
  }
}

// The hybrid controller on a map (FCL queries, its per-thread evaluation cache) from near a
// saddle of the forest, where blades are nearest and the flip query runs.
TEST(Allocation, MapHybridTrialAllocationsDoNotGrowWithItsLength) {
  const EnvironmentSpec env = hb::testing::shippedMap("sphere_world");
  const MapFields f = buildMapFields(env);
  ControllerSpec spec;
  spec.kind = "hybrid";
  const Problem p = makeMapProblem(env, f, spec);
  const auto& s = p.saddles.front();
  const Vec x0 = s.saddle + 0.05 * s.boundary->normal(s.saddle);
  for (const char* noise : {"uniform", "binary"}) {
    const long shortRun = allocationsOfTrial(p, noise, 0.001, 2.0, x0);
    const long longRun = allocationsOfTrial(p, noise, 0.001, 20.0, x0);
    EXPECT_EQ(shortRun, longRun) << noise;
    EXPECT_LT(shortRun, 20) << noise;
  }
}

// A pure feedback with several saddles: the trial's noise (experiment/trial.hpp) is one model per
// saddle, the nearest in force; its handover event runs every step.
TEST(Allocation, NearestSaddleNoiseAllocationsDoNotGrowWithItsLength) {
  const EnvironmentSpec env = hb::testing::shippedMap("sphere_world");
  ControllerSpec spec;
  spec.kind = "single-barrier";
  const Problem p = makeMapProblem(env, buildMapFields(env), spec);
  ASSERT_GE(p.attackSaddles.size(), 2u);
  const auto& s = p.attackSaddles.front();
  const Vec x0 = s.saddle + 2e-4 * s.boundary->normal(s.saddle);
  for (const char* noise : {"separatrix", "binary"}) {
    auto allocations = [&](double horizon) {
      TrialSpec t;
      t.start = x0;
      t.noise.kind = noise;
      t.noise.eps = 0.001;
      t.noise.tau = 0.01;
      t.simulation.horizon = horizon;
      t.simulation.recordArc = false;
      NoiseRegistry::global();
      const long before = hb::testing::allocationCount();
      auto model = makeTrialNoise(p, t);
      const SimulationResult r = Simulator(t.simulation).run(*p.system, *model, x0, 0, {}, 3);
      EXPECT_GE(r.stats.steps, 10 * horizon) << noise;
      return hb::testing::allocationCount() - before;
    };
    const long shortRun = allocations(2.0);
    EXPECT_EQ(shortRun, allocations(20.0)) << noise;
    EXPECT_LT(shortRun, 60) << noise;
  }
}

}  // namespace
}  // namespace hb
