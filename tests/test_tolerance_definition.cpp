// What eps* means in a suite (suite/result_aggregation.hpp, suite_loader.cpp): scored over the
// starts a contender reaches without noise, with that count beside it; bisected to the declared
// resolution (a max_steps that cannot deliver it is refused); log-spaced grids; the zero-noise
// trials every cell needs; the least eps* over a cell's worst-case models; a cell's groups kept
// in one shard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "environments/yaml_fields.hpp"
#include "suite/shard_assignment.hpp"
#include "suite/suite_plan.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::suiteRefusal;

const std::string kMaps = hb::testing::sourcePath("environments/maps/");

std::string suiteWith(const std::string& eps, const std::string& tolerance) {
  return "name: t\nseed: 3\nenvironments:\n  - {name: ex51, example: \"5.1\"}\n"
         "contenders:\n  - {name: hybrid, controller: hybrid}\n"
         "start_sets:\n  - {name: pts, kind: points, points: [[0, 1]]}\n"
         "noise:\n  - {kind: separatrix}\neps: " +
         eps + "\ngoal_radius: 0.3\n" + tolerance;
}

TEST(ToleranceDefinition, ALogGridHasThreeDigitsAndEndsAtStop) {
  const SuiteSpec s = parseSuite(suiteWith("{start: 0.001, stop: 0.2, per_decade: 3}", ""), "t");
  EXPECT_EQ(s.eps, (std::vector<double>{0.001, 0.00215, 0.00464, 0.01, 0.0215, 0.0464, 0.1, 0.2}));
  EXPECT_NE(
      suiteRefusal(suiteWith("{start: 0.001, stop: 0.2, step: 0.1, per_decade: 3}", ""), "t.yaml"),
      "");
}

TEST(ToleranceDefinition, MaxStepsDefaultsToWhatTheResolutionNeedsAndLessIsRefused) {
  const SuiteSpec s =
      parseSuite(suiteWith("[0.005, 0.02, 0.05, 0.2]", "tolerance: {resolution: 0.002}\n"), "t");
  EXPECT_EQ(s.toleranceMaxSteps, 7);  // 0.15 / 2^7 <= 0.002 < 0.15 / 2^6
  const std::string e = suiteRefusal(
      suiteWith("[0.005, 0.02, 0.05, 0.2]", "tolerance: {resolution: 0.002, max_steps: 4}\n"),
      "t.yaml");
  EXPECT_NE(e.find("t.yaml:13: tolerance.max_steps: 4 steps cannot refine"), std::string::npos)
      << e;
  EXPECT_NE(e.find("needs 7"), std::string::npos) << e;
}

TEST(ToleranceDefinition, ASuiteWithoutZeroNoiseGetsItsNominalTrials) {
  const SuiteSpec s = parseSuite(suiteWith("[0.01]", ""), "t");
  ASSERT_EQ(s.noise.size(), 2u);
  EXPECT_EQ(s.noise[0].spec.kind, "separatrix");  // the listed model keeps its index
  EXPECT_EQ(s.noise[1].spec.kind, "zero");
  const SuitePlan plan = planSuite(s);
  for (const TrialGroup& g : plan.groups)
    if (!g.zeroNoise()) {
      ASSERT_NE(g.nominal, nullptr);
      EXPECT_TRUE(g.nominal->zeroNoise());
      EXPECT_EQ(g.nominal->startSet, g.startSet);
    }
}

// One directory per test, removed at the end.
class ToleranceRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = hb::testing::tempDir("tolerance_definition",
                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `suite` and returns tolerance.csv as rows of column -> value.
  std::vector<std::map<std::string, std::string>> run(const std::string& suite) {
    std::ofstream(dir_ / "s.yaml") << suite;
    const auto r = testing::run("run " + (dir_ / "s.yaml").string() + " --no-progress --out " +
                                (dir_ / "out").string());
    EXPECT_EQ(r.code, 0) << r.out;
    std::ifstream in(dir_ / "out" / "tolerance.csv");
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      if (line.back() == ',') f.push_back("");
      if (header.empty()) {
        header = f;
        continue;
      }
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
      rows.push_back(row);
    }
    return rows;
  }
  fs::path dir_;
};

// u_trap: the single barrier's V has a minimum inside the U's pocket, so a start there fails
// without noise. Scored over the start it reaches, its tolerance is that start's; the trapped
// start is counted out (nominal_starts 1 of 2) instead of making eps* 0.
std::string trapSuite(const std::string& points) {
  return "name: trap\nseed: 4\nvehicle: {max_speed: 2}\nenvironments:\n  - {name: u, file: " +
         kMaps +
         "u_trap.yaml}\ncontenders:\n  - {name: sb, controller: single-barrier}\n"
         "start_sets:\n  - {name: pts, kind: points, points: " +
         points +
         "}\nnoise:\n  - {kind: zero}\n  - {kind: uniform, tau: 0.05}\n"
         "eps: [0.002, 0.01]\ntrials: 2\nhorizon: 6\ngoal_radius: 0.3\n";
}

TEST_F(ToleranceRun, AStartFailedWithoutNoiseIsCountedOutNotScored) {
  const auto rows = run(trapSuite("[[5.0, 0], [8, 3]]"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("starts"), "2");
  EXPECT_EQ(rows[0].at("nominal_starts"), "1");
  EXPECT_EQ(rows[0].at("status"), "all_pass");
  EXPECT_EQ(rows[0].at("reported"), ">=0.01");
  EXPECT_EQ(rows[0].at("pass_trials"), "2");  // the nominal start's two repeats at eps_pass
}

TEST_F(ToleranceRun, ACellWithoutNominalStartsHasNoTolerance) {
  const auto rows = run(trapSuite("[[5.0, 0]]"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "no_nominal");
  EXPECT_EQ(rows[0].at("nominal_starts"), "0");
  EXPECT_EQ(rows[0].at("eps_star"), "");
}

// paper_ex52 from 0.5 mm around the single barrier's saddle: its own adversary holds it at the
// first grid eps (eps* below the grid, reported as "<0.001"); the cell's worst case is the least
// of its deterministic models' and names one that has it. Bisected rows end within the declared
// resolution.
TEST_F(ToleranceRun, TheWorstCaseIsTheLeastOverTheDeterministicModels) {
  const auto rows = run(
      "name: w\nseed: 5\nvehicle: {max_speed: 2}\nenvironments:\n  - {name: ex52, file: " + kMaps +
      "paper_ex52.yaml}\ncontenders:\n  - {name: sb, controller: single-barrier}\n"
      "  - {name: hybrid, controller: hybrid}\n"
      "start_sets:\n  - {name: saddle, kind: saddle, radius: 0.0005, count: 1}\n"
      "noise:\n  - {kind: zero}\n  - {kind: binary, tau: 0.1}\n  - {kind: separatrix}\n"
      "  - {kind: uniform, tau: 0.05}\n"
      "eps: {start: 0.001, stop: 0.1, per_decade: 1}\ntrials: 2\nhorizon: 5\ngoal_radius: 0.25\n"
      "tolerance: {resolution: 0.02}\n");
  std::map<std::string, std::map<std::string, std::string>> by;
  for (const auto& r : rows) by[r.at("contender") + "|" + r.at("noise")] = r;
  ASSERT_TRUE(by.count("sb|separatrix"));
  EXPECT_EQ(by["sb|separatrix"].at("reported"), "<0.001");
  for (const char* noise : {"separatrix", "binary", "uniform"}) {
    const auto& r = by["sb|" + std::string(noise)];
    EXPECT_EQ(r.at("worst_case"), "<0.001") << noise;
    ASSERT_TRUE(r.at("worst_case_model") == "separatrix" || r.at("worst_case_model") == "binary");
    EXPECT_EQ(by["sb|" + r.at("worst_case_model")].at("reported"), "<0.001");
  }
  // A random model never sets the worst case, but carries the cell's.
  EXPECT_NE(by["hybrid|uniform"].at("worst_case_model"), "uniform");
  for (const auto& r : rows) {
    if (r.at("status") != "bisected") continue;
    const double width = std::stod(r.at("eps_fail")) - std::stod(r.at("eps_pass"));
    EXPECT_LE(width, 0.02 * (1 + 1e-9)) << r.at("contender") << " " << r.at("noise");
    EXPECT_EQ(r.at("fail_trials"), r.at("pass_trials"));
  }
}

// A cell's zero-noise group and its noisy groups run in one shard: each noisy group's
// tolerance is scored over its twin's results.
TEST(ToleranceDefinition, ACellsGroupsShareAShard) {
  const SuiteSpec spec = parseSuite(
      "name: s\nseed: 1\nvehicle: {max_speed: 2}\nenvironments:\n  - {name: ex52, file: " + kMaps +
          "paper_ex52.yaml}\n  - {name: sw, file: " + kMaps +
          "sphere_world.yaml}\ncontenders:\n  - {name: sb, controller: single-barrier}\n"
          "  - {name: pf, controller: potential-field}\n"
          "start_sets:\n  - {name: saddle, kind: saddle, count: 1}\n"
          "  - {name: grid, kind: grid, size: [2, 2], margin: 0.5}\n"
          "noise:\n  - {kind: zero}\n  - {kind: separatrix}\n  - {kind: uniform}\n"
          "eps: [0.01, 0.1]\ngoal_radius: 0.3\n",
      "s.yaml");
  const SuitePlan plan = planSuite(spec);
  int noisy = 0;
  for (int k = 0; k < 3; ++k)
    for (const TrialGroup* g : shardGroups(spec, plan, k, 3)) {
      if (g->zeroNoise()) continue;
      ++noisy;
      ASSERT_NE(g->nominal, nullptr);
      const auto mine = shardGroups(spec, plan, k, 3);
      EXPECT_NE(std::find(mine.begin(), mine.end(), g->nominal), mine.end());
    }
  EXPECT_GE(noisy, 8);
}

}  // namespace
}  // namespace hb
