// The plant registry: a plant added from this file alone (one Plant, one PlantType with its
// declared setting, one add()) is read from a map's `vehicle:` block with its setting, refused
// with the field named when the setting is out of range or given to a plant that does not
// declare it, drives a whole trial with the setting in its dynamics, gets a command-line flag
// from its declaration, and is named in result files by its own describe().
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/cli/commands.hpp"
#include "core/errors.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"
#include "plants/direct_realiser.hpp"
#include "plants/plant_registry.hpp"
#include "suite/suite_plan.hpp"
#include "suite/suite_runner.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

// x' = s u in the plane: the single integrator slowed by a factor s in (0, 1] (m/s per m/s).
class SlowedIntegrator final : public Plant {
 public:
  explicit SlowedIntegrator(double s) : s_(s) {}
  int stateDim() const override { return 2; }
  int inputDim() const override { return 2; }
  void dynamics(const Vec& /*x*/, const Vec& u, Vec& xdot) const override { xdot = s_ * u; }

 private:
  double s_;
};

// The plant type a user would add: its setting, its checks, how it builds.
class SlowedIntegratorPlant final : public PlantType {
 public:
  std::string name() const override { return "test_slowed"; }
  std::string summary() const override { return "x' = slowdown u (a test plant)"; }
  bool readsRealiser() const override { return false; }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = {
        atMost(above(realParameter("slowdown", "", 1.0, "input scale s in (0, 1]"), 0), 1)};
    return p;
  }
  std::string describe(const VehicleSpec& v) const override {
    return ", slowdown " + formatNumber(vehicleNumber(*this, v, "slowdown"));
  }
  std::vector<std::string> realisers() const override { return {"direct"}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2"}; }
  VehicleProblem check(const VehicleSpec& v) const override {
    if (auto p = PlantType::check(v)) return p;
    if (auto why = parameters().front().check(vehicleNumber(*this, v, "slowdown")))
      return std::make_pair(std::string("slowdown"), *why);
    return std::nullopt;
  }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int) const override {
    return std::make_shared<SlowedIntegrator>(vehicleNumber(*this, v, "slowdown"));
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec&) const override {
    return std::make_shared<DirectRealiser>();
  }
};

// Registers the test plant for the duration of one test.
struct Registered {
  Registered() { PlantRegistry::global().add(std::make_shared<SlowedIntegratorPlant>()); }
  ~Registered() { PlantRegistry::global().remove("test_slowed"); }
};

std::string mapText(const std::string& vehicle) {
  return "name: slowed\nbounds: {lo: [-3, -3], hi: [3, 3]}\ntarget: [2, 0]\n"
         "obstacles:\n  - {name: o, type: circle, center: [0, 2], radius: 0.5}\n"
         "vehicle: " +
         vehicle + "\n";
}

std::string loadError(const std::string& text) {
  try {
    parseEnvironment(text, "slowed.yaml");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

double timeToReach(const EnvironmentSpec& env) {
  ControllerSpec c;
  c.kind = "single-barrier";
  const Problem p = makeMapProblem(env, buildMapFields(env), c, std::nullopt);
  TrialSpec t;
  t.start = hb::testing::v2(-2, 0);
  t.simulation.horizon = 30;
  t.simulation.recordArc = false;
  const TrialResult r = runTrial(p, t);
  EXPECT_EQ(r.sim.outcome, Outcome::kReached) << toString(r.sim.outcome);
  return r.sim.t;
}

TEST(PlantRegistry, APlantAddedFromATestIsReadFromAMapWithItsSetting) {
  const Registered reg;
  const EnvironmentSpec env =
      parseEnvironment(mapText("{plant: test_slowed, max_speed: 2, slowdown: 0.5}"), "s.yaml");
  EXPECT_EQ(env.vehicle.plant, "test_slowed");
  EXPECT_EQ(env.vehicle.settings.numbers().at("slowdown"), 0.5);
  EXPECT_EQ(describe(env.vehicle), "test_slowed, max_speed 2 m/s, slowdown 0.5");
  const std::string range = loadError(mapText("{plant: test_slowed, max_speed: 2, slowdown: 2}"));
  EXPECT_NE(range.find("vehicle.slowdown"), std::string::npos) << range;
  EXPECT_NE(range.find("(got 2)"), std::string::npos) << range;
  const std::string foreign = loadError(mapText("{plant: unicycle, max_speed: 2, slowdown: 0.5}"));
  EXPECT_NE(foreign.find("vehicle.slowdown"), std::string::npos) << foreign;
  EXPECT_NE(foreign.find("no such setting"), std::string::npos) << foreign;
  const std::string unknownKey =
      loadError(mapText("{plant: test_slowed, max_speed: 2, slow_down: 0.5}"));
  EXPECT_NE(unknownKey.find("slowdown"), std::string::npos) << unknownKey;  // listed as known
}

TEST(PlantRegistry, TheSettingReachesTheDynamicsOfATrial) {
  const Registered reg;
  const double full = timeToReach(
      parseEnvironment(mapText("{plant: test_slowed, max_speed: 2, slowdown: 1}"), "s.yaml"));
  const double half = timeToReach(
      parseEnvironment(mapText("{plant: test_slowed, max_speed: 2, slowdown: 0.5}"), "s.yaml"));
  // Half the speed along the same path (the controller sees the state, not the input's scale):
  // the time to the goal ball nearly doubles (the ball is entered at a different phase).
  EXPECT_GT(half / full, 1.8) << full << " " << half;
  EXPECT_LT(half / full, 2.2) << full << " " << half;
}

TEST(PlantRegistry, TheCommandLineHasAFlagPerDeclaredSetting) {
  const Registered reg;
  const std::string map = hb::testing::tempPath("plant_registry", "slowed.yaml").string();
  hb::testing::writeFile(map, mapText("{plant: test_slowed, max_speed: 2}"));
  const auto cli = [&](std::vector<std::string> extra) {
    const std::string out = hb::testing::tempPath("plant_registry", "out").string();
    std::vector<std::string> args = {"hybridbench",    "simulate", "--env", map,     "--controller",
                                     "single-barrier", "--start",  "-2,0",  "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    setValidateOnly(true);
    const int code = runCli(static_cast<int>(argv.size()), argv.data());
    setValidateOnly(false);
    return code;
  };
  EXPECT_EQ(cli({"--slowdown", "0.5"}), 0);
  EXPECT_EQ(cli({"--slowdown", "1.5"}), 2);                                  // out of its range
  EXPECT_EQ(cli({"--plant", "single_integrator", "--slowdown", "0.5"}), 2);  // not its setting
}

TEST(PlantRegistry, ThePlantsCommandListsEveryPlantWithItsSettings) {
  const hb::testing::CliRun r = hb::testing::run("plants --json", /*stderrOnly=*/false);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::map<std::string, std::vector<std::string>> settings;
  for (const auto& plant : j) {
    auto& names = settings[plant.at("name").get<std::string>()];
    for (const auto& s : plant.at("settings")) names.push_back(s.at("name").get<std::string>());
  }
  using Names = std::vector<std::string>;
  EXPECT_EQ(settings.at("single_integrator"), Names{});
  EXPECT_EQ(settings.at("unicycle"),
            (Names{"max_turn_rate", "reverse", "look_ahead", "heading_gain", "initial_heading"}));
  EXPECT_EQ(settings.at("double_integrator"), (Names{"max_accel", "velocity_gain"}));
}

TEST(PlantRegistry, ASuiteOnTheAddedPlantNamesItInTheResultFiles) {
  const Registered reg;
  const auto map = hb::testing::tempPath("plant_registry", "suite_map.yaml");
  hb::testing::writeFile(map, mapText("{plant: test_slowed, max_speed: 2, slowdown: 0.5}"));
  const SuiteSpec s =
      parseSuite("name: slowed\nseed: 1\nenvironments:\n  - {name: m, file: " + map.string() +
                     "}\ncontenders:\n  - {name: c, controller: single-barrier}\n"
                     "start_sets:\n  - {name: p, kind: points, points: [[-2, 0]]}\n"
                     "noise:\n  - {kind: zero}\neps: [0.01]\ngoal_radius: 0.05\n",
                 "slowed.yaml");
  const auto dir = hb::testing::tempPath("plant_registry", "suite");
  RunOptions o;
  o.out = dir;
  o.threads = 1;
  o.progress = false;
  runSuite(s, planSuite(s), o);
  const std::string manifest = hb::testing::readFile(dir / "manifest.json");
  EXPECT_NE(manifest.find("\"plant\": \"test_slowed\""), std::string::npos) << manifest;
  const std::string summary = hb::testing::readFile(dir / "summary.md");
  EXPECT_NE(summary.find("test_slowed, max_speed 2 m/s, slowdown 0.5"), std::string::npos)
      << summary;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb
