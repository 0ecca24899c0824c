// The trap search of the hybrid construction (construction/trap_search.hpp): a planted kink-valley
// trap (tests/maps/notch_trap.yaml: a notch facing away from the target, where grad V never
// vanishes) is found by simulation and refused with its position, through the library and the
// executable; every shipped map passes.
#include "construction/trap_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

const std::string kNotch = hb::testing::sourcePath("tests/maps/notch_trap.yaml");

TEST(TrapSearch, FindsTheNotchTrapWithoutACriticalPoint) {
  const EnvironmentSpec env = loadEnvironment(kNotch);
  const MapFields f = buildMapFields(env);
  const HybridValidity v = checkHybridConstruction(env, f);
  // The extremes' critical-point search sees nothing besides the target ...
  for (const auto& points : v.critical)
    for (const CriticalPoint& c : points)
      EXPECT_LT((c.position - env.target).norm(), 1e-6) << toString(c.kind);
  // ... the simulation finds the vehicle held in the notch, on its axis, before the apex (2.2, 0).
  EXPECT_FALSE(v.valid);
  ASSERT_TRUE(v.traps);
  const TrapRun* t = v.traps->firstTrap();
  ASSERT_NE(t, nullptr);
  EXPECT_GT(t->final.x(), 1.5);
  EXPECT_LT(t->final.x(), 2.2);
  EXPECT_LT(std::abs(t->final.y()), 0.05);
  EXPECT_GT(v.traps->kinkPoints, 0);
  EXPECT_EQ(v.trap.rfind("hybrid: trap at (1.", 0), 0u) << v.trap;
  EXPECT_EQ(v.reasons.front(), v.trap);
}

TEST(TrapSearch, TheExecutableRefusesTheTrapInOneLine) {
  const auto check = testing::run("check-env " + kNotch);
  EXPECT_EQ(check.code, 3) << check.out;
  EXPECT_NE(check.out.find("TRAP: from"), std::string::npos) << check.out;
  const std::filesystem::path d = hb::testing::tempPath("trap_search", "refused");
  const auto sim = testing::run("simulate --env " + kNotch +
                                " --controller hybrid --start outside --out " + d.string());
  EXPECT_EQ(sim.code, 2) << sim.out;
  EXPECT_EQ(sim.out.rfind(
                "hybridbench simulate: error: --controller: contender 'hybrid' does not apply: " +
                    kNotch + ": hybrid: trap at (1.",
                0),
            0u)
      << sim.out;
  EXPECT_EQ(sim.out.find('\n'), sim.out.size() - 1) << sim.out;
  EXPECT_FALSE(std::filesystem::exists(d));
}

// forest20 holds traps the search finds. With blades crossing the whole map they were kink
// valleys on the far side of obstacles a blade crossed, e.g. at (5.08, -3.57) in mode 2^22 - 1;
// with blades ending inside the first obstacle they meet those are gone, and held runs remain
// next to tree10 (about (4.55, 3.59)) and tree16 (about (6.84, 4.06)) in mode 0. It is listed
// here, and must be refused, until the construction removes them; every other map must pass.
// u_trap (a U opening away from the target, for the potential field) is refused before any
// search: V has a minimum in its pocket (tests/test_blade_hybrid.cpp).
const std::set<std::string> kKnownTrapped = {"forest20"};
const std::set<std::string> kRefusedBeforeTheSearch = {"u_trap"};

// Under the sanitizers (tests/sanitizer_build.hpp) on paper_ex52 (one pair), sphere_world (several
// pairs, double flips), forest20 (the known traps) and u_trap (skipped): every branch of the loop.
TEST(TrapSearch, EveryShippedMapPasses) {
  testing::noteReducedSweep("maps paper_ex52, sphere_world, forest20, u_trap");
  int maps = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(hb::testing::sourcePath("environments/maps"))) {
    if (entry.path().extension() != ".yaml") continue;
    if (loadEnvironment(entry.path().string()).dimension() != 2)
      continue;  // 3-D maps: their own tests
    ++maps;
    if (!testing::sweptHere(entry.path().stem().string(),
                            {"paper_ex52", "sphere_world", "forest20", "u_trap"}))
      continue;
    const EnvironmentSpec env = loadEnvironment(entry.path().string());
    if (kRefusedBeforeTheSearch.count(env.name)) continue;
    const MapFields f = buildMapFields(env);
    const TrapSearchReport r = searchTraps(env, f);
    if (kKnownTrapped.count(env.name)) {
      ASSERT_NE(r.firstTrap(), nullptr) << env.name << ": fixed? drop it from kKnownTrapped";
      continue;
    }
    EXPECT_EQ(r.firstTrap(), nullptr) << env.name;
    EXPECT_TRUE(r.critical.empty()) << env.name;
    EXPECT_GT(r.simulations, 0) << env.name;
    EXPECT_GE(r.modes.size(), 2u) << env.name;
  }
  EXPECT_GE(maps, 5);
}

// The searched modes: both extremes, every single flip, and for pairs whose blades come near
// each other the double flips.
TEST(TrapSearch, ModesCoverExtremesAndFlips) {
  const EnvironmentSpec env = hb::testing::shippedMap("sphere_world");
  const MapFields f = buildMapFields(env);
  bool truncated = true;
  const std::vector<int> modes = trapSearchModes(env, f, &truncated);
  const int K = static_cast<int>(f.wedges[0].size());
  ASSERT_GE(K, 2);
  auto has = [&](int q) { return std::find(modes.begin(), modes.end(), q) != modes.end(); };
  EXPECT_TRUE(has(0));
  EXPECT_TRUE(has((1 << K) - 1));
  for (int k = 0; k < K; ++k) EXPECT_TRUE(has(1 << k)) << k;
  EXPECT_FALSE(truncated);
}

}  // namespace
}  // namespace hb
