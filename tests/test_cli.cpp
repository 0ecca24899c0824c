// The hybridbench executable: outputs, determinism and one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/test_support.hpp"

namespace fs = std::filesystem;
using hb::testing::tempPath;

namespace {

using hb::testing::CliRun;
using hb::testing::readFile;
using hb::testing::run;

TEST(Cli, HelpListsTheSubcommands) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* sub : {"simulate", "margins", "sets", "tolerance"})
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(Cli, SimulateWritesArcAndSummary) {
  const fs::path d = tempPath("cli", "simulate");
  const CliRun r =
      run("simulate --example 5.1 --controller switching --start 0.0005,1 --noise separatrix "
          "--eps 1e-3 --seed 7 --horizon 2 --out " +
          d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string arc = readFile(d / "arc.csv");
  EXPECT_EQ(arc.substr(0, arc.find('\n')), "t,j,x1,x2,q,y1,y2,e1,e2");
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  EXPECT_EQ(s["outcome"], "timeout");
  EXPECT_EQ(s["seed"], 7);
  EXPECT_EQ(s["jumps"], 0);
  EXPECT_DOUBLE_EQ(s["time"].get<double>(), 2.0);
  EXPECT_EQ(s["final_state"].size(), 2u);
  EXPECT_LE(std::abs(s["final_state"][0].get<double>()), 1e-3);
  // No temporary files left behind by the atomic writes.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(Cli, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = tempPath("cli", "seed_a"), b = tempPath("cli", "seed_b");
  const std::string args =
      "simulate --controller hybrid --start -0.01,1 --noise uniform --eps 0.05 "
      "--seed 11 --horizon 3 --goal-radius 0.1 --out ";
  ASSERT_EQ(run(args + a.string()).code, 0);
  ASSERT_EQ(run(args + b.string()).code, 0);
  EXPECT_EQ(readFile(a / "arc.csv"), readFile(b / "arc.csv"));
  const fs::path c = tempPath("cli", "seed_c");
  ASSERT_EQ(run("simulate --controller hybrid --start -0.01,1 --noise uniform --eps 0.05 --seed 12 "
                "--horizon 3 --goal-radius 0.1 --out " +
                c.string())
                .code,
            0);
  EXPECT_NE(readFile(a / "arc.csv"), readFile(c / "arc.csv"));
}

TEST(Cli, MarginsJson) {
  const CliRun r = run("margins --example 5.1 --mu 2 --lambda 0.7 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["existence"]["distance"].get<double>(), 0.106076, 1e-4);
  EXPECT_NEAR(j["jump"]["distance"].get<double>(), 0.130993, 1e-4);
}

std::string mapFile(const std::string& name) {
  const bool fixture =  // test fixtures
      name == "close_pair" || name == "touching_pair" || name == "bad_trap";
  return hb::testing::sourcePath((fixture ? "tests/maps/" : "environments/maps/") + name + ".yaml");
}

TEST(CliEnv, CheckEnvAcceptsThePaperMapAndRefusesTheTrapForTheHybrid) {
  const CliRun ok = run("check-env " + mapFile("paper_ex52"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("saddle"), std::string::npos);
  EXPECT_NE(ok.out.find("hybrid two-region construction: valid"), std::string::npos);
  const CliRun trap = run("check-env " + mapFile("bad_trap"));
  EXPECT_EQ(trap.code, 3) << trap.out;
  EXPECT_NE(trap.out.find("REFUSED"), std::string::npos);
  EXPECT_NE(trap.out.find("has a minimum at (2.03"), std::string::npos) << trap.out;
  // And the controller itself is refused there, with the reason, before anything is written.
  const fs::path d = tempPath("cli", "trap");
  const CliRun sim = run("simulate --env " + mapFile("bad_trap") +
                         " --controller hybrid --start outside --out " + d.string());
  EXPECT_EQ(sim.code, 2) << sim.out;
  EXPECT_NE(sim.out.find("does not apply"), std::string::npos) << sim.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(CliEnv, SimulateOnAMapWithANamedStart) {
  const fs::path d = tempPath("cli", "env_sim");
  const CliRun r =
      run("simulate --env " + mapFile("paper_ex52") +
          " --controller single-barrier --start x0_0 --noise zero --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  EXPECT_EQ(s["outcome"], "reached");
  EXPECT_GT(s["min_clearance"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s["start"][1].get<double>(), -0.01);
}

TEST(CliEnv, SaddleStartsByNameAndTheAdversaryHoldsTheSingleBarrierThere) {
  const fs::path d = tempPath("cli", "saddle_start");
  const CliRun r = run("simulate --env " + mapFile("paper_ex52") +
                       " --controller single-barrier --start saddle0_s1 --noise separatrix "
                       "--eps 1e-3 --horizon 10 --out " +
                       d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  // saddle0_s1: 5 mm from the saddle (0.6008, 0) along its stable direction (the axis).
  EXPECT_NEAR(std::abs(s["start"][0].get<double>() - 0.6008449465), 0.005, 1e-9);
  EXPECT_NEAR(s["start"][1].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(s["outcome"], "timeout");
  const CliRun bad = run("simulate --env " + mapFile("paper_ex52") + " --start saddle7 --out " +
                         d.string() + "_x");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--start"), std::string::npos);
}

TEST(CliEnv, TouchingPairIsRefusedForTheHybridButClosePairGetsPerObstacleWidths) {
  const CliRun r = run("check-env " + mapFile("touching_pair"));
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("barrier supports of 'upper' and 'lower' meet"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("touch or overlap"), std::string::npos) << r.out;
  const CliRun close = run("check-env " + mapFile("close_pair"));  // gap 0.3 < 2 x 0.5
  EXPECT_EQ(close.code, 0) << close.out;
  EXPECT_NE(close.out.find("hybrid two-region construction: valid"), std::string::npos);
}

TEST(CliEnv, CheckEnvReportsPerObstacleWidthsOnlyWhereObstaclesAreClose) {
  const CliRun r = run("check-env " + mapFile("narrow_gap"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("per-obstacle barrier widths, min(width, gap / 2): upper 0.25 lower 0.25"),
            std::string::npos)
      << r.out;
  const CliRun j = run("check-env --json " + mapFile("narrow_gap"));
  ASSERT_EQ(j.code, 0) << j.out;
  const auto env = nlohmann::json::parse(j.out);
  EXPECT_NEAR(env["obstacles"][0]["barrier_width"].get<double>(), 0.25, 1e-8);
  const CliRun forest = run("check-env --json " + mapFile("sphere_world"));
  ASSERT_EQ(forest.code, 0) << forest.out;
  EXPECT_FALSE(nlohmann::json::parse(forest.out)["obstacles"][0].contains("barrier_width"));
}

TEST(CliEnv, SaddlesJsonDescribesEachCriticalPoint) {
  const CliRun r = run("saddles --env " + mapFile("paper_ex52") + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  int saddles = 0;
  for (const auto& c : j) {
    for (const char* k :
         {"kind", "position", "eigenvalues", "stable_direction", "unstable_direction"})
      EXPECT_TRUE(c.contains(k)) << k;
    saddles += c["kind"] == "saddle";
  }
  EXPECT_EQ(saddles, 1);
}

// A contender's equilibria for a speed-bounded vehicle: saddles registers --max-speed alone of
// the vehicle flags, and the others are not looked up.
TEST(CliEnv, SaddlesOfAContenderTakeAVehicleSpeed) {
  const CliRun r =
      run("saddles --env " + mapFile("paper_ex52") + " --contender cbf-qp --max-speed 2 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  int saddles = 0;
  for (const auto& e : nlohmann::json::parse(r.out)) saddles += e["kind"] == "saddle";
  EXPECT_EQ(saddles, 1);
}

// On a 3-D map a contender's equilibria are those of its field in R^3: the potential field's
// saddle behind the ball with one stable and two unstable eigenvalues; --modes stays planar.
TEST(CliEnv, SaddlesOfAContenderOnA3dMap) {
  const CliRun r =
      run("saddles --env " + mapFile("ball_ex52_3d") + " --contender potential-field --json");
  ASSERT_EQ(r.code, 0) << r.out;
  int saddles = 0;
  for (const auto& e : nlohmann::json::parse(r.out)) {
    ASSERT_EQ(e["position"].size(), 3u);
    if (e["kind"] != "saddle") continue;
    ++saddles;
    int unstable = 0;
    for (const auto& l : e["eigenvalues_real"]) unstable += l.get<double>() > 0;
    EXPECT_EQ(unstable, 2);
  }
  EXPECT_EQ(saddles, 1);
  const CliRun m = run("saddles --env " + mapFile("ball_ex52_3d") + " --modes", true);
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.out.find("--modes: 2-D maps only"), std::string::npos) << m.out;
}

TEST(CliEnv, BadEnvironmentFilesGetFileLineFieldAndExitTwo) {
  const fs::path dir = tempPath("cli", "bad_env");
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string base = "name: t\nbounds: {lo: [-1, -1], hi: [4, 1]}\n";
  struct Case {
    std::string text, mentions;
  };
  const std::vector<Case> cases = {
      {base + "target: [3, 0]\ncolour: red\n", ":4: colour"},
      {base + "target: [3, .nan]\n", ":3: target"},
      {base +
           "target: [1, 0]\nobstacles:\n  - {name: d, type: circle, center: [1, 0], radius: 0.2}\n",
       ":3: target: inside obstacle 'd'"},
      {base +
           "target: [3, 0]\nobstacles:\n  - {name: d, type: circle, center: [1, 0], radius: 0.2}\n"
           "starts:\n  - {name: s, position: [1.1, 0]}\n",
       ":7: starts[0]: start 's' inside obstacle 'd'"},
      {base +
           "target: [3, 0]\nobstacles:\n  - {name: d, type: circle, center: [1, 0], radius: -1}\n",
       "radius"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::string name = "m";  // appended piecewise: GCC 12 warns (-Wrestrict) on "m" + to_string
    name += std::to_string(i);
    name += ".yaml";
    const std::string f = write(name, cases[i].text);
    const CliRun r = run("check-env " + f);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(f), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(cases[i].mentions), std::string::npos) << r.out;
  }
}

struct BadInput {
  const char* args;
  const char* mentions;
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineErrorExitTwoNothingWritten) {
  const fs::path d = tempPath("cli", "bad");
  const CliRun r = run(std::string(GetParam().args) + " --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(GetParam().mentions), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d)) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Options, CliBadInput,
    ::testing::Values(
        BadInput{"simulate --bogus 1", "--bogus"}, BadInput{"simulate --mu 1", "--mu"},
        BadInput{"simulate --mu 0.5", "--mu"}, BadInput{"simulate --lambda 0", "--lambda"},
        BadInput{"simulate --lambda -0.2", "--lambda"},
        BadInput{"simulate --mu 1.5 --lambda 0.5", "mu - lambda"},
        BadInput{"simulate --gamma 0", "--gamma"}, BadInput{"simulate --mu nan", "--mu"},
        BadInput{"simulate --eps -0.1", "--eps"}, BadInput{"simulate --eps inf", "--eps"},
        BadInput{"simulate --tau 0", "--tau"}, BadInput{"simulate --tau -1", "--tau"},
        BadInput{"simulate --start 1,nan", "--start"}, BadInput{"simulate --start 1", "--start"},
        BadInput{"simulate --start a,b", "--start"}, BadInput{"simulate --mode 3", "--mode"},
        BadInput{"simulate --noise loud", "--noise"},
        BadInput{"simulate --controller pid", "--controller"},
        BadInput{"simulate --example 9.9", "--example"},
        BadInput{"simulate --eps 0.2 --goal-radius 0.1", "--goal-radius"},
        BadInput{"simulate --horizon 0", "--horizon"},
        BadInput{"simulate --integrator euler", "--integrator"},
        BadInput{"simulate --priority sometimes", "--priority"},
        BadInput{"tolerance --eps-max 0.3 --goal-radius 0.2", "--goal-radius"},
        BadInput{"tolerance --noise zero,loud", "--noise"}));

// ---- limits on work, the promised error form for every option ------------------------

// Runs the binary with stdout discarded; returns the exit code and what it wrote to stderr.
CliRun runStderr(const std::string& args) {
  return hb::testing::run(args, true);
}

// One printable line under 200 characters that names `mentions`.
void expectOneLine(const CliRun& r, const std::string& mentions) {
  EXPECT_EQ(r.code, 2) << r.out;
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.back(), '\n') << r.out;
  EXPECT_LT(r.out.size() - 1, 200u) << r.out;  // without the newline
  for (char c : r.out.substr(0, r.out.size() - 1))
    EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << static_cast<int>(c) << " in " << r.out;
  EXPECT_NE(r.out.find(mentions), std::string::npos) << r.out;
}

std::string paperMap() {
  return hb::testing::sourcePath("environments/maps/paper_ex52.yaml");
}

struct LimitCase {
  std::string args;      // "@OUT" stands for a path that must not exist afterwards
  std::string mentions;  // the option the one line must name
};

class CliLimits : public ::testing::TestWithParam<LimitCase> {};

TEST_P(CliLimits, OneLineNamingTheOptionExitTwoNothingWritten) {
  const fs::path out = tempPath("cli", "limits");
  std::string args = GetParam().args;
  for (std::size_t at; (at = args.find("@OUT")) != std::string::npos;)
    args.replace(at, 4, out.string());
  for (std::size_t at; (at = args.find("@MAP")) != std::string::npos;)
    args.replace(at, 4, paperMap());
  expectOneLine(runStderr(args), GetParam().mentions);
  EXPECT_FALSE(fs::exists(out)) << args;
}

const std::vector<LimitCase>& limitCases() {
  static const std::vector<LimitCase> cases = {
      // Work that grows without bound.
      {"simulate --horizon 1e9 --out @OUT", "--horizon"},
      {"simulate --horizon 2147483647 --out @OUT", "--horizon"},
      {"simulate --noise uniform --eps 0.01 --tau 1e-9 --out @OUT", "--tau"},
      {"simulate --noise uniform --eps 0.01 --tau 5e-324 --out @OUT", "--tau"},
      {"simulate --step 1e-300 --out @OUT", "--step"},
      // The separatrix adversary switches at state events, about every eps / 2 s.
      {"simulate --controller switching --start 0,1 --noise separatrix --eps 1e-7 --out @OUT",
       "--eps"},
      {"tolerance --controller switching --noise separatrix --eps-max 1e-4 --eps-step 1e-7 "
       "--out @OUT",
       "--eps"},
      {"simulate --chatter-window 1e-300 --out @OUT", "--chatter-window"},
      {"simulate --integrator dopri5 --max-step 1e-9 --out @OUT", "--max-step"},
      {"simulate --integrator dopri5 --rtol 1e-300 --out @OUT", "--rtol"},
      {"simulate --integrator dopri5 --atol 1e-300 --out @OUT", "--atol"},
      {"simulate --max-jumps 2000000000 --out @OUT", "--max-jumps"},
      {"simulate --chatter-jumps 2000000000 --out @OUT", "--chatter-jumps"},
      {"simulate --horizon 50000 --chatter-window 1 --out @OUT", "--record-every"},  // 5e6 samples
      {"simulate --env @MAP --controller ompl:RRTConnect --plan-time 1e9 --out @OUT",
       "--plan-time"},
      {"simulate --plan-iterations 2000000000 --out @OUT", "--plan-iterations"},
      {"simulate --plan-resolution 1e-300 --out @OUT", "--plan-resolution"},
      {"simulate --env @MAP --controller ompl:RRTConnect --path-spacing 1e-12 --out @OUT",
       "--path-spacing"},
      {"simulate --env @MAP --controller ompl:RRTConnect --replan-period 0.001 --horizon 1000 "
       "--out @OUT",
       "--replan-period"},
      {"sets --spacing 1e-6 --out @OUT/sets.csv", "--spacing"},
      {"sets --spacing 1e-300 --out @OUT/sets.csv", "--spacing"},
      {"margins --resolution 1e-9 --out @OUT/m.json", "--resolution"},
      {"tolerance --eps-step 1e-9 --out @OUT", "--eps-step"},
      {"tolerance --eps-step 1e-300 --out @OUT", "--eps-step"},
      {"tolerance --seeds-per-start 2000000000 --out @OUT", "--seeds-per-start"},
      {"tolerance --seeds-per-start 1000 --eps-step 0.0001 --goal-radius 0.25 --out @OUT",
       "--seeds-per-start"},  // 1e9 trials in all
      {"tolerance --random-starts 2000000000 --out @OUT", "--random-starts"},
      {"tolerance --threads 100000 --out @OUT", "--threads"},
      {"plan-bench --env @MAP --runs 1000000 --out @OUT", "--runs"},
      {"plan-bench --env @MAP --time 1e9 --out @OUT", "--time"},
      // Values that were accepted silently or named the wrong option (item 6).
      {"simulate --seed -1 --out @OUT", "--seed"},
      {"simulate --seed 99999999999999999999999 --out @OUT", "--seed"},
      {"simulate --seed 18446744073709551616 --out @OUT", "--seed"},
      {"simulate --seed 1e3 --out @OUT", "--seed"},
      {"simulate --seed +5 --out @OUT", "--seed"},
      {"tolerance --seed -1 --out @OUT", "--seed"},
      {"plan-bench --env @MAP --seed -1 --out @OUT", "--seed"},
      {"simulate --noise gaussian --eps 0.01 --sigma -1 --out @OUT", "--sigma"},
      {"simulate --noise gaussian --eps 0.01 --sigma 0 --out @OUT", "--sigma"},
      {"simulate --noise gaussian --eps 0.01 --sigma nan --out @OUT", "--sigma"},
      {"simulate --noise gaussian --eps 0.01 --sigma 1e300 --out @OUT", "--sigma"},
      {"plan-bench --env @MAP --time -1 --out @OUT", "--time:"},
      {"plan-bench --env @MAP --runs 0 --out @OUT", "--runs"},
      {"plan-bench --env @MAP --plan-resolution 1e-300 --out @OUT", "--plan-resolution"},
      // Every numeric option: NaN, infinity, negative.
      {"simulate --horizon nan --out @OUT", "--horizon"},
      {"simulate --horizon inf --out @OUT", "--horizon"},
      {"simulate --horizon -1 --out @OUT", "--horizon"},
      {"simulate --step nan --out @OUT", "--step"},
      {"simulate --step -1 --out @OUT", "--step"},
      {"simulate --goal-radius inf --out @OUT", "--goal-radius"},
      {"simulate --goal-radius -1 --out @OUT", "--goal-radius"},
      {"simulate --event-tol nan --out @OUT", "--event-tol"},
      {"simulate --event-tol -1 --out @OUT", "--event-tol"},
      {"simulate --chatter-window inf --out @OUT", "--chatter-window"},
      {"simulate --chatter-window -1 --out @OUT", "--chatter-window"},
      {"simulate --chatter-jumps -1 --out @OUT", "--chatter-jumps"},
      {"simulate --max-jumps -1 --out @OUT", "--max-jumps"},
      {"simulate --record-every -1 --out @OUT", "--record-every"},
      {"simulate --mode -1 --out @OUT", "--mode"},
      {"simulate --max-step nan --out @OUT", "--max-step"},
      {"simulate --rtol -1 --out @OUT", "--rtol"},
      {"simulate --atol inf --out @OUT", "--atol"},
      {"simulate --tau nan --out @OUT", "--tau"},
      {"simulate --eps nan --out @OUT", "--eps"},
      {"simulate --lambda inf --out @OUT", "--lambda"},
      {"simulate --gamma -1 --out @OUT", "--gamma"},
      {"simulate --max-speed -1 --out @OUT", "--max-speed"},
      {"simulate --max-speed nan --out @OUT", "--max-speed"},
      {"simulate --plan-time -1 --out @OUT", "--plan-time"},
      {"simulate --plan-iterations -1 --out @OUT", "--plan-iterations"},
      {"simulate --clearance-margin -1 --out @OUT", "--clearance-margin"},
      {"simulate --start-repair 1 --out @OUT", "--start-repair"},
      {"simulate --start-repair nan --out @OUT", "--start-repair"},
      {"simulate --path-spacing nan --out @OUT", "--path-spacing"},
      {"simulate --replan-period nan --out @OUT", "--replan-period"},
      {"simulate --lookahead -1 --out @OUT", "--lookahead"},
      {"simulate --track-speed inf --out @OUT", "--track-speed"},
      {"simulate --track-gain -1 --out @OUT", "--track-gain"},
      {"simulate --direction 1,nan --noise binary --eps 0.01 --out @OUT", "--direction"},
      {"sets --spacing nan --out @OUT/sets.csv", "--spacing"},
      {"sets --spacing -1 --out @OUT/sets.csv", "--spacing"},
      {"sets --mu nan --out @OUT/sets.csv", "--mu"},
      {"margins --resolution nan --out @OUT/m.json", "--resolution"},
      {"margins --resolution -1 --out @OUT/m.json", "--resolution"},
      {"margins --env @MAP --out @OUT/m.json", "--env"},
      {"tolerance --eps-max nan --out @OUT", "--eps-max"},
      {"tolerance --eps-step -1 --out @OUT", "--eps-step"},
      {"tolerance --refine nan --out @OUT", "--refine"},
      {"tolerance --threads 0 --out @OUT", "--threads"},
      {"tolerance --random-starts -1 --out @OUT", "--random-starts"},
      {"tolerance --seeds-per-start 0 --out @OUT", "--seeds-per-start"},
      {"tolerance --tau -1 --out @OUT", "--tau"},
      {"plan-bench --env @MAP --time nan --out @OUT", "--time"},
      {"plan-bench --env @MAP --clearance-margin -1 --out @OUT", "--clearance-margin"},
      {"plan-bench --env @MAP --runs -5 --out @OUT", "--runs"},
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Limits, CliLimits, ::testing::ValuesIn(limitCases()));

TEST(CliErrors, PlanBenchNamesItsOwnTimeOption) {
  const CliRun r = runStderr("plan-bench --env " + paperMap() + " --time -1 --out " +
                             tempPath("cli", "pb_time").string());
  expectOneLine(r, "--time:");
  EXPECT_EQ(r.out.find("--plan-time"), std::string::npos) << r.out;
}

TEST(CliErrors, LimitsSayTheLimit) {
  const CliRun r = runStderr("simulate --horizon 1e9 --out " + tempPath("cli", "say").string());
  expectOneLine(r, "1e+07");
}

TEST(CliErrors, AWithinLimitsRunStillWorks) {
  // The bounds refuse absurd inputs, not long honest ones: up to 1e6 steps of 2e-5 s, the
  // recorded arc thinned by --record-every.
  const fs::path d = tempPath("cli", "within");
  const CliRun r = run("simulate --horizon 20 --step 2e-5 --record-every 100 --out " + d.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "arc.csv"));
}

TEST(CliErrors, UnknownCommandIsNamedWithTheValidOnes) {
  const CliRun r = runStderr("rnu smoke.yaml");
  expectOneLine(r, "unknown command 'rnu'");
  for (const char* c : {"run", "merge", "simulate", "plan-bench"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  expectOneLine(runStderr(""), "a command is required; commands: ");
}

TEST(CliErrors, SetsOutExistingDirectoryIsRefusedBeforeComputing) {
  const fs::path d = tempPath("cli", "sets_dir");
  fs::create_directories(d);
  expectOneLine(runStderr("sets --out " + d.string()), "--out");
  EXPECT_TRUE(fs::is_empty(d));  // no .sets.tmp.PID left behind
  const fs::path file = d / "f";
  std::ofstream(file) << "x";
  expectOneLine(runStderr("simulate --out " + file.string()), "--out");
  expectOneLine(runStderr("sets --out " + (file / "s.csv").string()), "--out");
  expectOneLine(runStderr("margins --out " + d.string()), "--out");
  expectOneLine(runStderr("tolerance --out " + file.string()), "--out");
  EXPECT_EQ(readFile(file), "x");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(CliErrors, ControlBytesAndNonUtf8ValuesAreRefusedAndLongMessagesCut) {
  const fs::path d = tempPath("cli", "ctl");
  // ESC [ 3 1 m, a newline and a bell inside an option value: refused before use, and the
  // message does not echo them.
  CliRun r =
      runStderr("simulate --controller \"$(printf 'x\\033[31m\\ny\\a')\" --out " + d.string());
  expectOneLine(r, "--controller: holds a control character");
  EXPECT_EQ(r.out.find('\033'), std::string::npos) << r.out;
  // A 3000-byte value of binary garbage (every byte but NUL): not UTF-8, one short line.
  const fs::path garbage = tempPath("cli", "ctl_value");
  fs::create_directories(garbage);
  {
    std::ofstream f(garbage / "v", std::ios::binary);
    f.put('z');
    for (int i = 0; i < 3000; ++i) f.put(static_cast<char>(1 + (i * 37) % 255));
  }
  r = runStderr("simulate --noise \"$(cat " + (garbage / "v").string() + ")\" --out " + d.string());
  expectOneLine(r, "--noise: not valid UTF-8");
  // A long printable value is echoed cut, so the line stays short.
  r = runStderr("simulate --noise " + std::string(3000, 'z') + " --out " + d.string());
  expectOneLine(r, "--noise");
  EXPECT_EQ(r.out.substr(r.out.size() - 4), "...\n") << r.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(CliErrors, BinaryGarbageAsAMapFileIsOneLine) {
  const fs::path d = tempPath("cli", "garbage");
  fs::create_directories(d);
  {
    std::ofstream f(d / "g.yaml", std::ios::binary);
    for (int i = 0; i < 2048; ++i) f.put(static_cast<char>((i * 131 + 7) % 256));
  }
  const CliRun r = runStderr("check-env " + (d / "g.yaml").string());
  expectOneLine(r, (d / "g.yaml").string());
}

TEST(CliErrors, SeedsAreDecimalIntegersUpTo2To64Minus1) {
  const fs::path d = tempPath("cli", "seed_max");
  const CliRun r =
      run("simulate --noise uniform --eps 0.01 --horizon 0.1 --seed "
          "18446744073709551615 --out " +
          d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  EXPECT_EQ(s["seed"].get<std::uint64_t>(), 18446744073709551615ull);
}

}  // namespace
