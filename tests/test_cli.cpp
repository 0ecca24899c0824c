// The hybridbench executable: outputs, determinism and one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using hb::testing::CliRun;
using hb::testing::run;
using hb::testing::slurp;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hb_cli_test_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Cli, HelpListsTheSubcommands) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* sub : {"simulate", "margins", "sets", "tolerance"})
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(Cli, SimulateWritesArcAndSummary) {
  const fs::path d = tempDir("simulate");
  const CliRun r =
      run("simulate --example 5.1 --controller switching --start 0.0005,1 --noise separatrix "
          "--eps 1e-3 --seed 7 --horizon 2 --out " +
          d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string arc = slurp(d / "arc.csv");
  EXPECT_EQ(arc.substr(0, arc.find('\n')), "t,j,x1,x2,q,y1,y2,e1,e2");
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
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
  const fs::path a = tempDir("seed_a"), b = tempDir("seed_b");
  const std::string args =
      "simulate --controller hybrid --start -0.01,1 --noise uniform --eps 0.05 "
      "--seed 11 --horizon 3 --goal-radius 0.1 --out ";
  ASSERT_EQ(run(args + a.string()).code, 0);
  ASSERT_EQ(run(args + b.string()).code, 0);
  EXPECT_EQ(slurp(a / "arc.csv"), slurp(b / "arc.csv"));
  const fs::path c = tempDir("seed_c");
  ASSERT_EQ(run("simulate --controller hybrid --start -0.01,1 --noise uniform --eps 0.05 --seed 12 "
                "--horizon 3 --goal-radius 0.1 --out " +
                c.string())
                .code,
            0);
  EXPECT_NE(slurp(a / "arc.csv"), slurp(c / "arc.csv"));
}

TEST(Cli, MarginsJson) {
  const CliRun r = run("margins --example 5.1 --mu 2 --lambda 0.7 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["existence"]["distance"].get<double>(), 0.106076, 1e-4);
  EXPECT_NEAR(j["jump"]["distance"].get<double>(), 0.130993, 1e-4);
}

std::string mapFile(const std::string& name) {
  const bool fixture = name == "close_pair" || name == "bad_trap";  // refused maps: test fixtures
  return std::string(HB_SOURCE_DIR) + (fixture ? "/tests/maps/" : "/environments/maps/") + name +
         ".yaml";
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
  const fs::path d = tempDir("trap");
  const CliRun sim = run("simulate --env " + mapFile("bad_trap") +
                         " --controller hybrid --start outside --out " + d.string());
  EXPECT_EQ(sim.code, 2) << sim.out;
  EXPECT_NE(sim.out.find("does not apply"), std::string::npos) << sim.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(CliEnv, SimulateOnAMapWithANamedStart) {
  const fs::path d = tempDir("env_sim");
  const CliRun r =
      run("simulate --env " + mapFile("paper_ex52") +
          " --controller single-barrier --start x0_0 --noise zero --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(s["outcome"], "reached");
  EXPECT_GT(s["min_clearance"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s["start"][1].get<double>(), -0.01);
}

TEST(CliEnv, SaddleStartsByNameAndTheAdversaryHoldsTheSingleBarrierThere) {
  const fs::path d = tempDir("saddle_start");
  const CliRun r = run("simulate --env " + mapFile("paper_ex52") +
                       " --controller single-barrier --start saddle0_s1 --noise separatrix "
                       "--eps 1e-3 --horizon 10 --out " +
                       d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
  // saddle0_s1: 5 mm from the saddle (0.6008, 0) along its stable direction (the axis).
  EXPECT_NEAR(std::abs(s["start"][0].get<double>() - 0.6008449465), 0.005, 1e-9);
  EXPECT_NEAR(s["start"][1].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(s["outcome"], "timeout");
  const CliRun bad = run("simulate --env " + mapFile("paper_ex52") + " --start saddle7 --out " +
                         d.string() + "_x");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--start"), std::string::npos);
}

TEST(CliEnv, ClosePairIsRefusedForTheHybridBecauseSupportsMeet) {
  const CliRun r = run("check-env " + mapFile("close_pair"));
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("barrier supports of 'upper' and 'lower' meet"), std::string::npos) << r.out;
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

TEST(CliEnv, BadEnvironmentFilesGetFileLineFieldAndExitTwo) {
  const fs::path dir = tempDir("bad_env");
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
  const fs::path d = tempDir("bad");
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

}  // namespace
