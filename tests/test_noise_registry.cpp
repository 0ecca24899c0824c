// The noise registry: a noise model added from this file alone (one NoiseModel, one NoiseType,
// one add()) is validated, built for a trial, named by a suite, planned with the properties its
// type declares (a jump set it needs, its randomness) and written to the trial table; unknown
// names list every registered type, and the built-in types keep the properties the planner and
// the work limits read.
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/trial.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_runner.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

// e = eps * d for a fixed unit vector d: a constant bias of the position sensor.
class ConstantOffsetNoise final : public NoiseModel {
 public:
  explicit ConstantOffsetNoise(double eps) : NoiseModel(eps) {}
  std::string name() const override { return "test-offset"; }
  void reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) override {
    e_ = Vec::Zero(x0.size());
    e_[1] = eps_;
  }
};

// The type a user would add: what the planner must know about it, and how it builds.
class ConstantOffsetType final : public NoiseType {
 public:
  explicit ConstantOffsetType(bool needsJumps = false) : needsJumps_(needsJumps) {}
  std::string name() const override { return "test-offset"; }
  std::string summary() const override { return "a constant bias eps along x2 (a test model)"; }
  bool needsJumpSet() const override { return needsJumps_; }
  std::unique_ptr<NoiseModel> make(const NoiseSpec& s, const NoiseContext&) const override {
    return std::make_unique<ConstantOffsetNoise>(s.eps);
  }

 private:
  bool needsJumps_;
};

// Registers the test type for the duration of one test.
struct Registered {
  explicit Registered(bool needsJumps = false) {
    NoiseRegistry::global().add(std::make_shared<ConstantOffsetType>(needsJumps));
  }
  ~Registered() { NoiseRegistry::global().remove("test-offset"); }
};

const std::string kMap = hb::testing::sourcePath("environments/maps/paper_ex52.yaml");

std::string suiteText(const std::string& contender) {
  return "name: noise-reg\nseed: 1\nenvironments:\n  - {name: m, file: " + kMap +
         "}\ncontenders:\n  - {name: c, controller: " + contender +
         "}\nstart_sets:\n  - {name: named, kind: named}\nnoise:\n  - {kind: test-offset}\n"
         "eps: [0.02]\ngoal_radius: 0.25\n";
}

TEST(NoiseRegistry, ANoiseModelAddedFromATestDrivesTheMeasurementOfATrial) {
  const Registered reg;
  const EnvironmentSpec env = hb::testing::shippedMap("paper_ex52");
  ControllerSpec c;
  c.kind = "single-barrier";
  const Problem p = makeMapProblem(env, buildMapFields(env), c, std::nullopt);
  TrialSpec t;
  t.start = hb::testing::v2(-2.0, 0.5);
  t.noise.kind = "test-offset";
  t.noise.eps = 0.03;
  t.simulation.horizon = 2.0;
  t.simulation.recordArc = false;
  ASSERT_NO_THROW(validate(p, t));
  const TrialResult r = runTrial(p, t);
  // The controller saw y = x + (0, eps) throughout, and the result records that offset.
  EXPECT_EQ(r.sim.e, hb::testing::v2(0.0, 0.03));
  EXPECT_NEAR((r.sim.y - r.sim.x - hb::testing::v2(0.0, 0.03)).norm(), 0.0, 1e-12);
  // Neither held nor an adversary with state events: no switch is counted or budgeted.
  EXPECT_EQ(noiseSwitchBound(t.simulation, t.noise), 0.0);
  EXPECT_FALSE(holdsNoise(t.noise));
}

TEST(NoiseRegistry, ASuiteNamesTheAddedModelAndWritesItToTheTrialTable) {
  const Registered reg;
  const SuiteSpec s = parseSuite(suiteText("single-barrier"), "noise-reg.yaml");
  ASSERT_EQ(s.noise.size(), 2u);  // the zero-noise baseline is added to every suite
  const SuitePlan plan = planSuite(s);
  const auto dir = hb::testing::tempPath("noise_registry", "suite");
  RunOptions o;
  o.out = dir;
  o.threads = 1;
  o.progress = false;
  runSuite(s, plan, o);
  std::istringstream in(hb::testing::readFile(dir / "trials.csv"));
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> columns;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) columns.push_back(c);
  const auto noiseColumn = std::find(columns.begin(), columns.end(), "noise") - columns.begin();
  ASSERT_LT(noiseColumn, static_cast<long>(columns.size())) << header;
  std::multiset<std::string> kinds;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GT(f.size(), static_cast<std::size_t>(noiseColumn)) << line;
    kinds.insert(f[noiseColumn]);
  }
  // Not random: one trial a start, as many as the zero-noise baseline.
  EXPECT_GT(kinds.count("test-offset"), 0u);
  EXPECT_EQ(kinds.count("test-offset"), kinds.count("zero"));
  std::filesystem::remove_all(dir);
}

TEST(NoiseRegistry, TheTypesDeclaredNeedsDecideWhichCellsTheSuiteSkips) {
  const Registered reg(/*needsJumps=*/true);
  const SuitePlan plan = planSuite(parseSuite(suiteText("single-barrier"), "noise-reg.yaml"));
  bool skipped = false;
  for (const auto& s : plan.skipped)
    if (s.noise == "test-offset") {
      skipped = true;
      EXPECT_NE(s.reason.find("test-offset adversary attacks a jump set"), std::string::npos)
          << s.reason;
    }
  EXPECT_TRUE(skipped);
}

TEST(NoiseRegistry, UnknownNamesListEveryRegisteredTypeAndDuplicatesAreRefused) {
  const Registered reg;
  NoiseSpec n;
  n.kind = "no-such-noise";
  try {
    validate(n);
    FAIL() << "an unknown kind was accepted";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'no-such-noise'"), std::string::npos) << m;
    EXPECT_NE(m.find("zero, uniform, gaussian, binary, separatrix, mode-aware, test-offset"),
              std::string::npos)
        << m;
  }
  const std::string suite = hb::testing::suiteRefusal(
      "name: x\nseed: 1\nenvironments:\n  - {name: m, file: " + kMap +
          "}\ncontenders:\n  - {name: c, controller: single-barrier}\n"
          "start_sets:\n  - {name: named, kind: named}\nnoise:\n  - {kind: nope}\neps: [0.01]\n",
      "x.yaml");
  EXPECT_NE(suite.find("noise[0].kind"), std::string::npos) << suite;
  EXPECT_NE(suite.find("test-offset"), std::string::npos) << suite;
  EXPECT_THROW(NoiseRegistry::global().add(std::make_shared<ConstantOffsetType>()),
               std::invalid_argument);
}

TEST(NoiseRegistry, TheBuiltInTypesDeclareWhatThePlannerAndTheLimitsRead) {
  const NoiseRegistry& r = NoiseRegistry::global();
  std::vector<std::string> names;
  for (const auto& t : r.all()) names.push_back(t->name());
  EXPECT_EQ(names, (std::vector<std::string>{"zero", "uniform", "gaussian", "binary", "separatrix",
                                             "mode-aware"}));
  std::set<std::string> random, held, boundary;
  NoiseSpec withDirection;
  withDirection.direction = hb::testing::v2(1, 0);
  for (const auto& t : r.all()) {
    if (t->random()) random.insert(t->name());
    if (t->held()) held.insert(t->name());
    if (t->needsBoundary(NoiseSpec{})) boundary.insert(t->name());
    EXPECT_FALSE(t->name() == "binary" ? t->needsBoundary(withDirection) : false);
  }
  EXPECT_EQ(random, (std::set<std::string>{"uniform", "gaussian"}));
  EXPECT_EQ(held, (std::set<std::string>{"uniform", "gaussian", "binary", "mode-aware"}));
  EXPECT_EQ(boundary, (std::set<std::string>{"binary", "separatrix"}));
  EXPECT_TRUE(r.get("mode-aware").needsJumpSet());
  NoiseSpec sep;
  sep.kind = "separatrix";
  sep.eps = 1e-3;
  EXPECT_DOUBLE_EQ(r.get("separatrix").switchBound(sep, 2.0), 4000.0);
}

TEST(NoiseRegistry, TheNoiseCommandListsEveryModelWithWhatThePlannerReads) {
  const hb::testing::CliRun r = hb::testing::run("noise --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 6u) << r.out;
  std::set<std::string> random;
  for (const auto& n : j)
    if (n.at("random").get<bool>()) random.insert(n.at("name").get<std::string>());
  EXPECT_EQ(random, (std::set<std::string>{"uniform", "gaussian"}));
  EXPECT_EQ(j[5].at("name"), "mode-aware");
  EXPECT_TRUE(j[5].at("needs_jump_set").get<bool>());
}

}  // namespace
}  // namespace hb
