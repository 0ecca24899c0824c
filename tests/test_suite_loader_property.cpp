// A property of the suite loader: what it accepts (and planSuite plans, both before `run` writes
// anything) runs. Random valid-looking suites are drawn from a fixed seed: maps, contenders,
// noise models, eps lists (some that print alike), seeds (some past 2^53), goal radii (some not
// above eps), start points (some inside an obstacle). Each is either refused by the loader or
// the planner with a one-line FileError or UsageError, or every cell runs one trial without an
// exception and every trial key of the plan is distinct.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "environments/yaml_fields.hpp"
#include "sanitizer_build.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_runner.hpp"
#include "suite/suite_spec.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;

const std::string kMaps = hb::testing::sourcePath("environments/maps/");

class SuiteDraw {
 public:
  explicit SuiteDraw(std::uint32_t seed) : rng_(seed) {}

  std::string text() {
    std::string s = "name: drawn\nseed: " + seed() + "\ninapplicable: skip\n";
    s += "environments:\n" + pickSome({"  - {name: ex51, example: \"5.1\"}\n",
                                       "  - {name: ex52, file: " + kMaps + "paper_ex52.yaml}\n",
                                       "  - {name: sd, file: " + kMaps + "sphere_disk.yaml}\n"});
    s += "contenders:\n" + pickSome({"  - {name: hybrid, controller: hybrid}\n",
                                     "  - {name: single, controller: single-barrier}\n",
                                     "  - {name: cbf, controller: cbf-qp}\n",
                                     "  - {name: nav, controller: navigation-function}\n",
                                     "  - {name: pf, controller: potential-field}\n",
                                     "  - {name: sw, controller: switching}\n"});
    s += "start_sets:\n  - {name: pts, kind: points, points: [" + point() + ", " + point() + "]}\n";
    s += "noise:\n" + pickSome({"  - {kind: zero}\n", "  - {kind: uniform, tau: 0.05}\n",
                                "  - {kind: binary, tau: 0.1}\n", "  - {kind: separatrix}\n",
                                "  - {kind: gaussian, tau: 0.05}\n"});
    const std::vector<double> eps = epsList();
    s += "eps: [";
    for (std::size_t i = 0; i < eps.size(); ++i) s += (i ? ", " : "") + number(eps[i], 17);
    s += "]\ntrials: " + std::to_string(uniformInt(1, 2)) +
         "\nhorizon: " + std::to_string(uniformInt(1, 4)) +
         "\ngoal_radius: " + number(std::uniform_real_distribution<double>(0.005, 0.2)(rng_), 6) +
         "\n";
    return s;
  }

 private:
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin(double p) { return std::bernoulli_distribution(p)(rng_); }
  static std::string number(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
  }
  std::string seed() {
    if (coin(0.15)) return std::to_string((std::uint64_t{1} << 53) + uniformInt(0, 3));
    return std::to_string(uniformInt(0, 1000000));
  }
  // One to three entries; at least one.
  std::string pickSome(const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& i : items)
      if (coin(0.4)) s += i;
    return s.empty()
               ? items[static_cast<std::size_t>(uniformInt(0, static_cast<int>(items.size()) - 1))]
               : s;
  }
  std::string point() {
    std::uniform_real_distribution<double> x(-0.5, 3.0), y(-1.0, 1.0);
    return "[" + number(x(rng_), 4) + ", " + number(y(rng_), 4) + "]";
  }
  // Increasing eps; sometimes a second value that differs from the first only past the 10th
  // significant digit (results name eps by 10 digits).
  std::vector<double> epsList() {
    std::vector<double> eps = {std::uniform_real_distribution<double>(1e-4, 0.02)(rng_)};
    if (coin(0.2)) eps.push_back(eps[0] * (1 + 1e-12));
    if (coin(0.5)) eps.push_back(eps.back() * 1.5);
    return eps;
  }

  std::mt19937 rng_;
};

TEST(SuiteLoaderProperty, WhatTheLoaderAndPlannerAcceptRunsOneTrialPerCell) {
  const int draws = testing::sweepSize(40, 10);
  testing::noteReducedSweep("random suites");
  const fs::path dir = hb::testing::tempDir("suite_loader_property");
  int refused = 0, ran = 0;
  for (int d = 0; d < draws; ++d) {
    const std::string text = SuiteDraw(static_cast<std::uint32_t>(d)).text();
    SuiteSpec spec;
    SuitePlan plan;
    try {
      spec = parseSuite(text, (dir / "drawn.yaml").string());
      plan = planSuite(spec);
    } catch (const FileError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      ++refused;
      continue;
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      ++refused;
      continue;
    }
    std::set<std::string> keys;
    for (const TrialGroup& g : plan.groups) {
      for (const double eps : g.zeroNoise() ? std::vector<double>{0.0} : spec.eps)
        for (const TrialTask& t : groupTasks(spec, g, eps))
          EXPECT_TRUE(keys.insert(t.key).second) << "two trials share the key " << t.key;
      const std::vector<TrialTask> tasks = groupTasks(spec, g, g.zeroNoise() ? 0.0 : spec.eps[0]);
      ASSERT_FALSE(tasks.empty());
      EXPECT_NO_THROW(runSuiteTrial(spec, tasks.front(), dir)) << text;
      ++ran;
    }
  }
  fs::remove_all(dir);
  std::printf("%d suites drawn: %d refused, %d cells ran one trial\n", draws, refused, ran);
  EXPECT_GT(refused, 0);      // the draws reach the refusals ...
  EXPECT_LT(refused, draws);  // ... and accepted suites, ...
  EXPECT_GT(ran, 0);          // ... whose cells ran
}

}  // namespace
}  // namespace hb
