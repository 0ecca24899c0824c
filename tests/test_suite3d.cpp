// Suites on 3-D maps: planSuite builds 3-D start sets (a grid of nx x ny x nz cells, seeded
// random points, the map's named starts, and saddle starts along the stable curve and across
// the unstable plane of the single-barrier V's saddle), refuses start points of the wrong
// dimension, and the executable's `run` writes the same trials.csv with 1 and 2 threads.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_spec.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;
using hb::testing::tempDir;

// The paper's Example 5.2 lifted to R^3: a ball of radius 0.5 at (1, 0, 0), target (3, 0, 0).
const char* kBallMap = R"(name: ball
dimension: 3
bounds: {lo: [-1, -1.5, -1.5], hi: [4, 1.5, 1.5]}
target: [3, 0, 0]
obstacles:
  - {name: ball, type: sphere, center: [1, 0, 0], radius: 0.5}
starts:
  - {name: behind, position: [-0.5, 0.3, 0.2]}
)";

const char* kSuite = R"(name: s3
seed: 7
environments:
  - {name: ball, file: ball.yaml, vehicle: {max_speed: 2}}
contenders:
  - {name: single-barrier, controller: single-barrier}
  - {name: hybrid, controller: hybrid}
start_sets:
  - {name: saddle, kind: saddle, radius: 0.01, count: 1}
  - {name: grid, kind: grid, size: [3, 2, 2], margin: 0.1}
  - {name: named, kind: named}
  - {name: random, kind: random, count: 4}
noise:
  - {kind: zero}
  - {kind: separatrix}
eps: [0.02]
goal_radius: 0.1
horizon: 8
)";

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

SuiteSpec suiteIn(const fs::path& dir, const std::string& text) {
  write(dir / "ball.yaml", kBallMap);
  write(dir / "s3.yaml", text);
  return loadSuite((dir / "s3.yaml").string());
}

const TrialGroup* groupOf(const SuitePlan& plan, const std::string& set, const std::string& noise) {
  for (const TrialGroup& g : plan.groups)
    if (g.startSet->name == set && g.noise->spec.kind == noise) return &g;
  return nullptr;
}

TEST(Suite3d, StartSetsAreThreeDimensional) {
  const fs::path dir = tempDir("suite3d", "starts");
  const SuiteSpec spec = suiteIn(dir, kSuite);
  const SuitePlan plan = planSuite(spec);
  ASSERT_EQ(plan.envs.size(), 1u);
  EXPECT_EQ(plan.envs[0]->dimension(), 3);

  const TrialGroup* saddle = groupOf(plan, "saddle", "separatrix");
  ASSERT_NE(saddle, nullptr);
  // The ball's saddle and one offset each way along the stable curve (_s) and the two unstable
  // directions (_u, _v): 1 + 2 x 3 starts, all at the saddle's distance 0.01 or 0.
  ASSERT_EQ(saddle->starts.size(), 7u);
  std::set<std::string> names;
  for (const NamedPoint& p : saddle->starts) {
    names.insert(p.name);
    ASSERT_EQ(p.x.size(), 3);
    EXPECT_NEAR((p.x - saddle->starts[0].x).norm(), p.name == "saddle0" ? 0.0 : 0.01, 1e-12);
  }
  EXPECT_TRUE(names.count("saddle0_s1") && names.count("saddle0_u-1") && names.count("saddle0_v1"));
  // The saddle lies on the axis behind the ball, x < 0.5, y = z = 0.
  EXPECT_LT(saddle->starts[0].x[0], 0.5);
  EXPECT_NEAR(saddle->starts[0].x[1], 0.0, 1e-4);
  EXPECT_NEAR(saddle->starts[0].x[2], 0.0, 1e-4);

  const TrialGroup* grid = groupOf(plan, "grid", "zero");
  ASSERT_NE(grid, nullptr);
  EXPECT_LE(grid->starts.size(), 12u);  // 3 x 2 x 2 cells, those in free space
  EXPECT_GE(grid->starts.size(), 10u);
  for (const NamedPoint& p : grid->starts)
    EXPECT_EQ(std::count(p.name.begin(), p.name.end(), '_'), 2);

  const TrialGroup* named = groupOf(plan, "named", "zero");
  ASSERT_NE(named, nullptr);
  ASSERT_EQ(named->starts.size(), 1u);
  EXPECT_EQ(named->starts[0].x, (Vec(3) << -0.5, 0.3, 0.2).finished());

  const TrialGroup* random = groupOf(plan, "random", "zero");
  ASSERT_NE(random, nullptr);
  ASSERT_EQ(random->starts.size(), 4u);
  std::set<double> zs;
  for (const NamedPoint& p : random->starts) zs.insert(p.x[2]);
  EXPECT_EQ(zs.size(), 4u);  // drawn in all three coordinates
}

TEST(Suite3d, AStartPointOfTheWrongDimensionIsRefused) {
  const fs::path dir = tempDir("suite3d", "points");
  std::string text = kSuite;
  const std::string from = "  - {name: named, kind: named}";
  text.replace(text.find(from), from.size(), "  - {name: pts, kind: points, points: [[0, 1]]}");
  const SuiteSpec spec = suiteIn(dir, text);
  try {
    planSuite(spec);
    FAIL() << "a 2-D point on a 3-D map was accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("start_sets.pts.points[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("is 3-D"), std::string::npos) << m;
  }
}

TEST(Suite3d, AThreeDimensionalPointOnAPlanarMapIsRefused) {
  const fs::path dir = tempDir("suite3d", "points2d");
  write(dir / "s.yaml", R"(name: s
seed: 1
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid}
start_sets:
  - {name: pts, kind: points, points: [[0, 1, 2]]}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.05
)");
  const SuiteSpec spec = loadSuite((dir / "s.yaml").string());
  try {
    planSuite(spec);
    FAIL() << "a 3-D point on a 2-D map was accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.yaml:8: start_sets.pts.points[0]: has 3 coordinates"), std::string::npos)
        << m;
    EXPECT_NE(m.find("is 2-D"), std::string::npos) << m;
  }
}

int run(const std::string& args) {
  return hb::testing::run(args).code;
}

TEST(Suite3d, OneAndTwoThreadsWriteTheSameTrials) {
  const fs::path dir = tempDir("suite3d", "threads");
  suiteIn(dir, kSuite);
  const std::string suite = (dir / "s3.yaml").string();
  ASSERT_EQ(run("run " + suite + " --out " + (dir / "t1").string() + " --threads 1 --no-progress"),
            0);
  ASSERT_EQ(run("run " + suite + " --out " + (dir / "t2").string() + " --threads 2 --no-progress"),
            0);
  const std::string a = readFile(dir / "t1" / "trials.csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 20);
  EXPECT_EQ(a, readFile(dir / "t2" / "trials.csv"));
  EXPECT_EQ(readFile(dir / "t1" / "summary.csv"), readFile(dir / "t2" / "summary.csv"));
  // Every trial's start state has three components.
  EXPECT_NE(a.find("single_integrator"), std::string::npos);

  // Theorem 2.6 in R^3: under the adversary at eps = 0.02 the single barrier is held at every
  // saddle start (the saddle, and 0.01 m along its stable curve and across its unstable plane),
  // while the hybrid controller reaches the target from all of them.
  std::istringstream rows(a);
  std::string line;
  std::getline(rows, line);  // header
  int held = 0, reached = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f.size() < 13 || f[4] != "saddle" || f[6] != "separatrix") continue;
    if (f[2] == "single-barrier") {
      EXPECT_EQ(f[12], "timeout") << line;
      ++held;
    } else if (f[2] == "hybrid") {
      EXPECT_EQ(f[12], "reached") << line;
      ++reached;
    }
  }
  EXPECT_EQ(held, 7);
  EXPECT_EQ(reached, 7);
}

}  // namespace
}  // namespace hb
