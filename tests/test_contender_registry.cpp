// The contender registry: a contender added from this file alone (one class plus one add())
// runs in a suite with its parameters expanded into a grid; parameter errors, unknown names and
// inapplicable cells are refused naming contenders[i].FIELD; the shipped baselines' ranges are
// enforced through the suite loader; `hybridbench contenders --json` lists every contender.
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "contenders/contender_registry.hpp"
#include "environments/yaml_fields.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_runner.hpp"
#include "suite/suite_spec.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

namespace fs = std::filesystem;
using hb::testing::readFile;

// u = -gain (y - x_t): drives straight at the target, through any obstacle on the way.
class StraightLine final : public Controller {
 public:
  StraightLine(Vec target, double gain) : target_(std::move(target)), gain_(gain) {}
  std::string name() const override { return "test-straight-line"; }
  void control(const Vec& y, int, Vec& u) const override { u = -gain_ * (y - target_); }

 private:
  Vec target_;
  double gain_;
};

// The contender a user would add: its parameters, where it applies, how it builds.
class StraightLineContender final : public ContenderType {
 public:
  std::string name() const override { return "test-straight-line"; }
  std::string summary() const override { return "straight at the target (a test contender)"; }
  std::string source() const override { return "tests/test_contender_registry.cpp"; }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      ParameterSpec gain = above(realParameter("gain", "1/s", 1.0, "proportional gain"), 0);
      gain.grid = true;
      return std::vector<ParameterSpec>{gain};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return std::string("needs a map");
    return std::nullopt;
  }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    ContenderBuild b;
    b.controller = std::make_shared<StraightLine>(c.targets.front(), p.number("gain"));
    return b;
  }
};

// Registers the test contender for the duration of one test.
struct Registered {
  Registered() { ContenderRegistry::global().add(std::make_shared<StraightLineContender>()); }
  ~Registered() { ContenderRegistry::global().remove("test-straight-line"); }
};

const std::string kMap = hb::testing::sourcePath("environments/maps/paper_ex52.yaml");
const std::string kSphereDisk = hb::testing::sourcePath("environments/maps/sphere_disk.yaml");

std::string suiteText(const std::string& contenders, const std::string& map = kMap,
                      const std::string& extra = "") {
  return "name: reg\nseed: 1\n" + extra + "environments:\n  - {name: m, file: " + map +
         "}\ncontenders:\n" + contenders +
         "start_sets:\n  - {name: named, kind: named}\nnoise:\n  - {kind: zero}\n"
         "eps: [0.01]\ngoal_radius: 0.25\n";
}

std::string loadError(const std::string& text) {
  try {
    parseSuite(text, "reg.yaml");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

std::string planError(const std::string& text) {
  const SuiteSpec s = parseSuite(text, "reg.yaml");
  try {
    planSuite(s);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(ContenderRegistry, AContenderAddedFromATestRunsInASuiteWithItsGrid) {
  const Registered reg;
  const SuiteSpec s = parseSuite(
      suiteText("  - {name: line, controller: test-straight-line, gain: [1, 2]}\n"), "reg.yaml");
  ASSERT_EQ(s.contenders.size(), 2u);
  EXPECT_EQ(s.contenders[0].name, "line_gain1");
  EXPECT_EQ(s.contenders[1].name, "line_gain2");
  const SuitePlan plan = planSuite(s);
  const fs::path dir = hb::testing::tempPath("contender_registry", "suite");
  RunOptions o;
  o.out = dir;
  o.threads = 1;
  o.progress = false;
  runSuite(s, plan, o);
  const std::string trials = readFile(dir / "trials.csv");
  std::set<std::string> contenders;
  int axisCollisions = 0, reached = 0;
  std::istringstream in(trials);
  std::string line;
  std::getline(in, line);  // header: index,env,contender,family,start_set,start,...,outcome
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GT(f.size(), 12u) << line;
    contenders.insert(f[2]);
    EXPECT_EQ(f[3], "test-straight-line") << line;  // the family column: the contender's name
    if (f[5] == "x0_5" && f[12] == "collision") ++axisCollisions;
    if (f[12] == "reached") ++reached;
  }
  EXPECT_EQ(contenders, (std::set<std::string>{"line_gain1", "line_gain2"}));
  // x0_5 = (0.2, 0) lies on the axis through the disk: the straight line hits it, with either
  // gain; the starts far off the axis pass it.
  EXPECT_EQ(axisCollisions, 2) << trials;
  EXPECT_GT(reached, 0) << trials;
  fs::remove_all(dir);
}

TEST(ContenderRegistry, ParameterErrorsNameTheEntryAndTheField) {
  const Registered reg;
  EXPECT_NE(loadError(suiteText("  - {name: l, controller: test-straight-line, gain: 0}\n"))
                .find("reg.yaml:6: contenders[0].gain: must be > 0 (got 0)"),
            std::string::npos);
  const std::string unknown =
      loadError(suiteText("  - {name: l, controller: test-straight-line, speed: 1}\n"));
  EXPECT_NE(unknown.find("contenders[0].speed: not a parameter of contender test-straight-line "
                         "(its parameters: gain)"),
            std::string::npos)
      << unknown;
  const std::string name = loadError(suiteText("  - {name: l, controller: straight}\n"));
  EXPECT_NE(name.find("contenders[0].controller: unknown contender 'straight' (known: hybrid"),
            std::string::npos)
      << name;
  EXPECT_NE(name.find("test-straight-line"), std::string::npos) << name;
}

TEST(ContenderRegistry, BaselineRangesAreEnforcedByTheLoader) {
  struct Case {
    std::string entry, expected;
  };
  const Case cases[] = {
      {"{name: c, controller: navigation-function, kappa: 0}",
       "contenders[0].kappa: must be in (0, 10000] (got 0)"},
      {"{name: c, controller: potential-field, rho0: -1}",
       "contenders[0].rho0: must be in (0, 1000000] (got -1)"},
      {"{name: c, controller: cbf-qp, alpha: 0}", "contenders[0].alpha: must be in (0, 1000]"},
      {"{name: c, controller: cbf-qp, kxx: 1, kxy: 2, kyy: 1}", "must be positive definite"},
      {"{name: c, controller: cbf-qp, kxx: 1}",
       "contenders[0]: kxy: missing (kxx, kxy and kyy come together"},
      {"{name: c, controller: avoidance-hybrid, activation_distance: 0.5, release_distance: 0.3}",
       "release_distance"},
      {"{name: c, controller: hybrid, kappa: 3}", "contenders[0].kappa: not a parameter"},
      // The hybrid's hysteresis takes the ranges a map's controller: block has.
      {"{name: c, controller: hybrid, mu: 2000}", "contenders[0].mu: must be in (1, 1000]"},
      {"{name: c, controller: hybrid, gamma: 1e13}", "contenders[0].gamma: must be in (0, 1e+12]"},
      {"{name: c, controller: cbf-qp, alpha: [1, 2], escape_speed: [1, 2]}",
       "contenders[0].escape_speed: takes one value, not a list"},
  };
  for (const Case& c : cases) {
    const std::string e = loadError(suiteText("  - " + c.entry + "\n"));
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.entry << "\n got: " << e;
  }
}

TEST(ContenderRegistry, AnInapplicableContenderIsRefusedUnlessTheSuiteSkipsIt) {
  const std::string entry = "  - {name: nf, controller: navigation-function}\n";
  const std::string refused = planError(suiteText(entry));
  EXPECT_NE(refused.find("reg.yaml:6: contenders[0].controller: navigation-function does not "
                         "apply to 'm': not a sphere world"),
            std::string::npos)
      << refused;
  // Skipped cells are listed with the reason.
  const SuiteSpec s = parseSuite(suiteText(entry, kMap, "inapplicable: skip\n"), "reg.yaml");
  const SuitePlan plan = planSuite(s);
  EXPECT_TRUE(plan.groups.empty());
  ASSERT_EQ(plan.skipped.size(), 1u);
  EXPECT_NE(plan.skipped[0].reason.find("no workspace disk"), std::string::npos);
  // The entry's own policy wins over the suite's.
  const std::string own = "  - {name: nf, controller: navigation-function, inapplicable: refuse}\n";
  EXPECT_NE(planError(suiteText(own, kMap, "inapplicable: skip\n")).find("does not apply"),
            std::string::npos);
  // On a sphere world it applies.
  EXPECT_FALSE(planSuite(parseSuite(suiteText(entry, kSphereDisk), "reg.yaml")).groups.empty());
}

TEST(ContenderRegistry, TheContendersCommandListsEveryContenderWithItsParameters) {
  const testing::CliRun r = testing::run("contenders --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::set<std::string> names;
  for (const auto& c : j) {
    names.insert(c["name"].get<std::string>());
    EXPECT_FALSE(c["source"].get<std::string>().empty()) << c.dump();
    for (const auto& p : c["parameters"]) {
      EXPECT_FALSE(p["range"].get<std::string>().empty()) << p.dump();
      EXPECT_FALSE(p["doc"].get<std::string>().empty()) << p.dump();
    }
  }
  for (const char* n : {"hybrid", "switching", "single-barrier", "cbf-qp", "navigation-function",
                        "potential-field", "avoidance-hybrid", "ompl:RRTConnect"})
    EXPECT_EQ(names.count(n), 1u) << n;
  // Every registered contender is listed, in registration order.
  ASSERT_EQ(j.size(), ContenderRegistry::global().all().size());
  EXPECT_EQ(j[0]["name"], "hybrid");
}

TEST(ContenderRegistry, CheckEnvSaysWhichContendersApplyAndWhyNot) {
  testing::CliRun r = testing::run("check-env --json " + kMap);
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["contenders"]["cbf-qp"], "applies");
  EXPECT_EQ(j["contenders"]["hybrid"], "applies");
  EXPECT_NE(j["contenders"]["navigation-function"].get<std::string>().find("no workspace disk"),
            std::string::npos);
  EXPECT_NE(j["contenders"]["switching"].get<std::string>().find("Example 5.1 only"),
            std::string::npos);
  // On a sphere world it applies: AnInapplicableContenderIsRefusedUnlessTheSuiteSkipsIt plans it.
}

TEST(ContenderRegistry, TheCommandLineNamesTheOptionOfABadParameter) {
  const fs::path out = hb::testing::tempPath("contender_registry", "cli");
  const std::string map = "--env " + kMap + " --out " + out.string();
  testing::CliRun r = testing::run("simulate " + map + " --controller cbf-qp --param alpha=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--param alpha: must be in (0, 1000] (got -1)"), std::string::npos) << r.out;
  r = testing::run("simulate " + map + " --controller navigation-function");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--controller: contender 'navigation-function' does not apply"),
            std::string::npos)
      << r.out;
  r = testing::run("simulate " + map + " --controller hybrid --param gain");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--param: expected NAME=VALUE"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace hb
