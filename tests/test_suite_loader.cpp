// The suite loader and planner against inputs that would overflow, allocate without bound or put
// files outside the result directory: every one is a FileError
// `FILE:LINE: FIELD: reason` naming the limit, and through `hybridbench run` one line on stderr,
// exit code 2 and no result directory.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "environments/yaml_fields.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_spec.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = hb::testing::sourcePath("tests/suites/");

// A minimal valid suite; the cases below replace one of its lines.
const char* kBase = R"(name: t
seed: 1
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid}
start_sets:
  - {name: pts, kind: points, points: [[0, 1]]}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.05
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

struct LoaderCase {
  std::string text;
  int line;
  std::string field, mentions;
};

// The error of parsing `text`, or an empty FileError message when it parsed.
void expectRefused(const LoaderCase& c) {
  try {
    parseSuite(c.text, "case.yaml");
    ADD_FAILURE() << "accepted:\n" << c.text;
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST(SuiteLoaderLimits, TheBaseSuiteReads) {
  EXPECT_NO_THROW(parseSuite(kBase, "base.yaml"));
}

TEST(SuiteLoaderLimits, CountsThatSizeWorkAreBounded) {
  const std::string grid = "  - {name: pts, kind: points, points: [[0, 1]]}";
  const std::vector<LoaderCase> cases = {
      {with(grid, "  - {name: r, kind: random, count: 3000000}"), 8, "start_sets[0].count",
       "<= 10000"},
      {with(grid, "  - {name: g, kind: grid, size: [100000, 100000]}"), 8, "start_sets[0].size",
       "more than the limit 100000"},
      {with(grid, "  - {name: g, kind: grid, size: [1000000, 1]}"), 8, "start_sets[0].size[0]",
       "<= 100000"},
      {with(grid, "  - {name: s, kind: saddle, count: 5000}"), 8, "start_sets[0].count", "<= 1000"},
      {std::string(kBase) + "trials: 2000000000\n", 13, "trials", "<= 10000"},
      {std::string(kBase) + "max_jumps: 2000000000\n", 13, "max_jumps", "<= 10000000"},
      {std::string(kBase) + "chattering: {jumps: 2000000000}\n", 13, "chattering.jumps",
       "<= 100000"},
      {std::string(kBase) + "tolerance: {max_steps: 1000000}\n", 13, "tolerance.max_steps",
       "[0, 60]"},
      {with("eps: [0.01]", "eps: {start: 0.001, stop: 0.01, step: 1e-300}"), 11, "eps",
       "more than the limit 10000"},
      {with("  - {name: hybrid, controller: hybrid}",
            "  - {name: hybrid, controller: hybrid, mu: [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], "
            "lambda: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99], "
            "gamma: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1]}"),
       6, "contenders[0]", "1331 contenders"},
      {with("  - {kind: zero}", "  - {kind: gaussian, sigma: 1e300}"), 10, "noise[0].sigma",
       "<= 1e+100"},
  };
  for (const LoaderCase& c : cases) expectRefused(c);
}

TEST(SuiteLoaderLimits, AnEpsListIsBoundedToo) {
  std::string eps = "eps: [";
  for (int i = 1; i <= 10001; ++i) eps += (i > 1 ? ", " : "") + std::to_string(i) + "e-7";
  eps += "]";
  expectRefused({with("eps: [0.01]", eps), 11, "eps", "10001 values"});
}

TEST(SuiteLoaderLimits, WorkPerTrialIsBoundedAsAProduct) {
  const std::vector<LoaderCase> cases = {
      {std::string(kBase) + "horizon: 2147483647\n", 13, "horizon", "integration steps"},
      {std::string(kBase) + "horizon: 1e6\n", 13, "horizon", "more than the limit 1e+07"},
      // The step bound counts the suite's own RK4 step: 20 s at 1e-6 s is 2e7 steps.
      {std::string(kBase) + "step: 1e-6\n", 13, "step", "integration steps"},
      {std::string(kBase) + "step: 0\n", 13, "step", "must be > 0"},
      {with("  - {kind: zero}", "  - {kind: uniform, tau: 1e-9}"), 10, "noise[0].tau",
       "noise switches"},
      {with("  - {kind: zero}", "  - {kind: mode-aware, tau: 5e-324}"), 10, "noise[0].tau",
       "noise switches"},
      // 1e4 s at 0.01 s is within the step limit; its kept arc, 1e6 steps, is not.
      {std::string(kBase) + "horizon: 10000\nchattering: {window: 1}\narcs: {start_sets: [pts]}\n",
       15, "arcs", "raise every"},
      // The separatrix adversary switches about every eps / 2 s: 4e8 times in 20 s at 1e-7.
      {with("  - {kind: zero}\neps: [0.01]", "  - {kind: separatrix}\neps: [1e-7]"), 10, "noise[0]",
       "adversary switches"},
      // More than 50 events in 1e-300 s never happens: the chattering limit bounds nothing.
      {std::string(kBase) + "chattering: {window: 1e-300}\n", 13, "chattering",
       "jumps and restarts"},
  };
  for (const LoaderCase& c : cases) expectRefused(c);
  EXPECT_EQ(parseSuite(std::string(kBase) + "step: 0.005\n", "ok.yaml").simulation.integrator.step,
            0.005);
  // The same arc thinned to every 10th step fits.
  EXPECT_NO_THROW(parseSuite(std::string(kBase) + "horizon: 10000\nchattering: {window: 1}\n"
                                                  "arcs: {start_sets: [pts], every: 10}\n",
                             "ok.yaml"));
}

TEST(SuiteLoaderLimits, PlannerBudgetsAreBounded) {
  const std::string planner =
      "  - {name: rrt, controller: \"ompl:RRTConnect\", plan_iterations: 100, ";
  const std::string hybrid = "  - {name: hybrid, controller: hybrid}";
  const std::vector<LoaderCase> cases = {
      {with(hybrid, planner + "plan_time: 1e9}"), 6, "contenders[0].plan_time", "in (0, 3600]"},
      {with(hybrid,
            "  - {name: rrt, controller: \"ompl:RRTConnect\", plan_iterations: "
            "2000000}"),
       6, "contenders[0].plan_iterations", "in [0, 1000000]"},
      {with(hybrid, planner + "resolution: 1e-300}"), 6, "contenders[0].resolution",
       "in [1e-06, 1)"},
      {with(hybrid, planner + "replan_period: 0.001}") + "horizon: 1000\n", 6,
       "contenders[0].replan_period", "plans per trial"},
  };
  for (const LoaderCase& c : cases) expectRefused(c);
}

TEST(SuiteLoaderNames, NamesThatCouldLeaveTheResultDirectoryAreRefused) {
  const std::string set = "  - {name: pts, kind: points, points: [[0, 1]]}";
  auto setNamed = [&](const std::string& n) {
    return with(set, "  - {name: \"" + n + "\", kind: points, points: [[0, 1]]}");
  };
  const std::vector<LoaderCase> cases = {
      {setNamed(".."), 8, "start_sets[0].name", "starting with a letter or digit"},
      {setNamed(".hidden"), 8, "start_sets[0].name", "starting with a letter or digit"},
      {setNamed("a/b"), 8, "start_sets[0].name", "letters, digits"},
      {setNamed("a\\x01b"), 8, "start_sets[0].name", "letters, digits"},
      {setNamed(std::string(65, 'a')), 8, "start_sets[0].name", "1-64 letters"},
      {with("  - {name: hybrid, controller: hybrid}", "  - {name: .., controller: hybrid}"), 6,
       "contenders[0].name", "starting with a letter or digit"},
      {with("  - {name: ex51, example: \"5.1\"}", "  - {name: ..., example: \"5.1\"}"), 4,
       "environments[0].name", "starting with a letter or digit"},
      {with("name: t", "name: .."), 1, "name", "starting with a letter or digit"},
  };
  for (const LoaderCase& c : cases) expectRefused(c);
  // Plain names with dots and dashes inside still read.
  EXPECT_NO_THROW(parseSuite(setNamed("hyst_mu1.5-b"), "ok.yaml"));
}

TEST(SuitePlanLimits, ARandomSetAtItsLimitHasEveryPoint) {
  // 1000 * count overflowed a signed int for count = 3000000 and left one start; at the new
  // limit every requested point is drawn.
  const SuiteSpec spec = parseSuite(with("  - {name: pts, kind: points, points: [[0, 1]]}",
                                         "  - {name: r, kind: random, count: 10000}"),
                                    "random.yaml");
  const SuitePlan plan = planSuite(spec);
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.groups[0].starts.size(), 10000u);
}

TEST(SuitePlanLimits, TheTrialsOfTheWholeSuiteAreBounded) {
  const SuiteSpec spec = loadSuite(kFixtures + "total_trials_huge.yaml");
  try {
    planSuite(spec);
    ADD_FAILURE() << "planned";
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 10) << e.what();
    EXPECT_EQ(e.field(), "start_sets.random") << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 1e+06 trials"), std::string::npos) << e.what();
  }
}

TEST(SuitePlanLimits, APathSpacingTooFineForTheMapIsTheSuitesError) {
  const std::string map = hb::testing::sourcePath("environments/maps/paper_ex52.yaml");
  std::string text = with("  - {name: ex51, example: \"5.1\"}", "  - {name: m, file: " + map + "}");
  const std::string hybrid = "  - {name: hybrid, controller: hybrid}";
  text.replace(text.find(hybrid), hybrid.size(),
               "  - {name: rrt, controller: \"ompl:RRTConnect\", plan_iterations: 100, "
               "path_spacing: 1e-9}");
  const SuiteSpec s = parseSuite(text, "spacing.yaml");
  try {
    planSuite(s);
    ADD_FAILURE() << "planned";
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 6) << e.what();
    EXPECT_EQ(e.field(), "contenders[0].path_spacing") << e.what();
  }
}

// Every shipped suite plans: its every start validates as a trial of its every contender (what
// `run` checks before it writes anything), so the main command cannot stop at a refusal. Under
// the sanitizers (tests/sanitizer_build.hpp) the smoke suite only: the others run the same
// loader and planner on every shipped map (the full critical-point searches are their cost).
TEST(SuitePlanLimits, TheShippedSuitesAreWithinTheLimits) {
  testing::noteReducedSweep("smoke.yaml only");
  for (const char* name :
       {"smoke.yaml", "paper.yaml", "baselines.yaml", "plants.yaml", "3d.yaml"}) {
    if (!testing::sweptHere(name, {"smoke.yaml"})) continue;
    const SuiteSpec spec = loadSuite(hb::testing::sourcePath("bench/suites/") + name);
    const SuitePlan plan = planSuite(spec);
    EXPECT_FALSE(plan.groups.empty()) << name;
  }
}

// ---- through the executable -------------------------------------------------------------------

struct RunOutput {
  int code;
  std::string err;
};

RunOutput runSuite(const std::string& suite, const fs::path& out) {
  const hb::testing::CliRun r =
      hb::testing::run("run " + suite + " --no-progress --out " + out.string(), true);
  return {r.code, r.out};
}

class SuiteFixture : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

// Test names from the fixture file (random_count_overflow.yaml -> random_count_overflow): ctest
// names that stay the same from run to run (the default printer would print the pointers).
std::string fixtureName(const ::testing::TestParamInfo<SuiteFixture::ParamType>& info) {
  const std::string f = info.param.first;
  return f.substr(0, f.find('.'));
}

TEST_P(SuiteFixture, OneLineExitTwoNoResultDirectory) {
  const std::string file = kFixtures + GetParam().first;
  const fs::path out = hb::testing::tempPath("suite_loader", GetParam().first);
  const RunOutput r = runSuite(file, out);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_LT(r.err.size() - 1, 200u) << r.err;  // without the newline
  EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(GetParam().second), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Limits, SuiteFixture,
    ::testing::Values(std::pair{"random_count_overflow.yaml", ":13: start_sets[0].count"},
                      std::pair{"trials_huge.yaml", ":14: trials"},
                      std::pair{"grid_huge.yaml", ":13: start_sets[0].size"},
                      std::pair{"horizon_huge.yaml", ":14: horizon"},
                      std::pair{"name_dotdot.yaml", ":13: start_sets[0].name"},
                      std::pair{"total_trials_huge.yaml", ":10: start_sets.random"}),
    fixtureName);

// A result directory whose journal an older hybridbench wrote (other columns): refused as a
// change of inputs, and with --on-change restart discarded before it is read, not an error.
TEST(SuiteResultDirectory, AnOlderJournalIsRefusedThenRestarted) {
  const fs::path out = hb::testing::tempDir("suite_loader", "old_journal");
  {
    std::ofstream j(out / "journal.csv");
    j << "env,contender,family,start_set,start,noise,eps,index,seed,x0_1,x0_2,outcome\n"
      << "ex51,hybrid,hybrid,pts,p0,zero,0,0,1,0.5,1,reached\n";
  }
  const std::string suite = kFixtures + "tiny_ex51.yaml";
  const RunOutput refused = runSuite(suite, out);
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("without an inputs.json"), std::string::npos) << refused.err;
  EXPECT_EQ(
      hb::testing::run("run " + suite + " --no-progress --on-change restart --out " + out.string())
          .code,
      0);
  std::istringstream t(hb::testing::readFile(out / "trials.csv"));
  std::string header, row;
  std::getline(t, header);
  std::getline(t, row);
  EXPECT_NE(header.find("plant,start_state,final_state"), std::string::npos) << header;
  EXPECT_NE(row.find("single_integrator"), std::string::npos) << row;
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Plants, SuiteFixture,
    ::testing::Values(std::pair{"plant_unknown.yaml",
                                ":5: environments[0].vehicle.plant: unknown plant 'car'"},
                      std::pair{"plant_wrong_key.yaml", ":5: environments[0].vehicle.max_accel"},
                      std::pair{"plant_look_ahead_zero.yaml", "vehicle.look_ahead: must be > 0"},
                      std::pair{"plant_turn_rate_nan.yaml", "vehicle.max_turn_rate"},
                      std::pair{"plant_heading_noise_on_di.yaml", ":9: noise[0].heading_eps"},
                      std::pair{"plant_negative_accel.yaml", "vehicle.max_accel"}),
    fixtureName);

}  // namespace
}  // namespace hb
