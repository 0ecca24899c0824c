// The tolerance targets as a suite-level test: `hybridbench run` on paper_ex52 and
// sphere_world (the vehicle at 2 m/s, as in the paper suite), saddle starts, the Theorem 2.6
// adversary and the mode-aware adversary, then tolerance.csv against the margins the same run
// wrote into envs/<map>.json. What it asserts:
//   - Theorem 2.6 adversary: the single barrier is held (eps* = 0) and the hybrid controller is
//     not (eps* > 0): the paper's claim, from the saddle starts of every map;
//   - mode-aware adversary: the hybrid's eps* is at least half its computed jump margin (the
//     least over its saddles, away from the apex band), as Example 5.1's 0.0654 = 0.1308 / 2,
//     within the tolerance search's resolution.
// The binary and uniform models do not attack the single barrier's saddle, and there it keeps
// eps* = 0.2 (the grid's top) while the hybrid stops at its hysteresis (results/README.md shows
// the numbers); that target is not met and is not asserted here.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;

// tolerance.csv as {env|contender|noise: eps*}.
std::map<std::string, double> tolerances(const fs::path& csv) {
  std::map<std::string, double> t;
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);  // header: env,contender,family,start_set,noise,threshold,eps_star,...
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (f.size() < 7 || f[6].empty()) continue;
    t[f[0] + "|" + f[1] + "|" + f[4]] = std::stod(f[6]);
  }
  return t;
}

// The least jump margin over the map's saddles (outside the apex band), from envs/<map>.json.
double leastJumpMargin(const fs::path& json) {
  const auto env = nlohmann::json::parse(readFile(json));
  double least = INFINITY;
  for (const auto& site : env.at("hybrid").at("margins")) {
    const auto& d = site.at("jump_away").at("distance");
    if (d.is_number()) least = std::min(least, d.get<double>());
  }
  return least;
}

TEST(ToleranceTargets, HybridSurvivesTheAdversariesUpToItsMargins) {
  const fs::path dir = hb::testing::tempDir("tolerance_targets");
  const std::string maps = hb::testing::sourcePath("environments/maps/");
  std::ofstream(dir / "targets.yaml")
      << "name: targets\nseed: 9\nenvironments:\n"
      << "  - {name: paper_ex52, file: " << maps << "paper_ex52.yaml, vehicle: {max_speed: 2}}\n"
      << "  - {name: sphere_world, file: " << maps
      << "sphere_world.yaml, vehicle: {max_speed: 2}}\n"
      << R"(contenders:
  - {name: hybrid, controller: hybrid}
  - {name: single-barrier, controller: single-barrier}
start_sets:
  - {name: saddle, kind: saddle, radius: 0.01, count: 1, saddles: 4}
noise:
  - {kind: separatrix}
  - {kind: mode-aware, tau: 0.01}
eps: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
horizon: 20
goal_radius: 0.25
tolerance: {threshold: 1.0, resolution: 0.001}
)";
  const hb::testing::CliRun r =
      hb::testing::run("run " + (dir / "targets.yaml").string() + " --out " +
                       (dir / "out").string() + " --no-progress");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto eps = tolerances(dir / "out" / "tolerance.csv");
  for (const char* map : {"paper_ex52", "sphere_world"}) {
    const std::string m = map;
    ASSERT_TRUE(eps.count(m + "|hybrid|separatrix")) << m;
    EXPECT_EQ(eps.at(m + "|single-barrier|separatrix"), 0.0) << m << ": Theorem 2.6 holds it";
    EXPECT_GT(eps.at(m + "|hybrid|separatrix"), 0.0) << m;
    const double margin = leastJumpMargin(dir / "out" / "envs" / (m + ".json"));
    ASSERT_TRUE(std::isfinite(margin)) << m;
    EXPECT_GE(eps.at(m + "|hybrid|mode-aware"), 0.5 * margin - 1e-3)
        << m << ": jump margin " << margin;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hb
