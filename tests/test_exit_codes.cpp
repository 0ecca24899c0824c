// The exit-code table of docs/command_line.md ("Exit codes and bad input") held for every command
// the executable lists: --help is 0, an unknown option and a missing required value are 2 with one
// line, and check-env gives 0 on a map every contender can use and 3 on one the hybrid refuses.
// The commands are read from `hybridbench --help`, so a new command is held to the table too.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace hb {
namespace {

std::vector<std::string> listedCommands() {
  const testing::MeasuredRun help = testing::runMeasured({"--help"});
  EXPECT_EQ(help.code, 0) << help.out;
  std::vector<std::string> commands;
  std::istringstream in(help.out);
  bool inList = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Subcommands:", 0) == 0) {
      inList = true;
      continue;
    }
    if (!inList || line.size() < 3 || line[0] != ' ') continue;
    std::istringstream words(line);
    std::string name;
    words >> name;
    commands.push_back(name);
  }
  return commands;
}

void expectOneLineRefusal(const testing::MeasuredRun& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << what << ": " << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << what << ": " << r.out;
  EXPECT_EQ(r.out.rfind("hybridbench", 0), 0u) << what << ": " << r.out;
}

TEST(ExitCodes, EveryCommandHelpsWith0AndRefusesBadOptionsWith2) {
  const std::vector<std::string> commands = listedCommands();
  ASSERT_GE(commands.size(), 12u);
  for (const std::string& c : commands) {
    const testing::MeasuredRun help = testing::runMeasured({c, "--help"});
    EXPECT_EQ(help.code, 0) << c << ": " << help.out;
    EXPECT_NE(help.out.find("Usage:"), std::string::npos) << c;
    expectOneLineRefusal(testing::runMeasured({c, "--no-such-option", "1"}),
                         c + " --no-such-option");
  }
  expectOneLineRefusal(testing::runMeasured({"no-such-command"}), "no-such-command");
  expectOneLineRefusal(testing::runMeasured({}), "no command");
}

TEST(ExitCodes, CommandsWithRequiredValuesRefuseTheirAbsenceWith2) {
  for (const char* c : {"simulate", "run", "merge", "plot", "slurm", "check-env", "sets",
                        "tolerance", "plan-bench"})
    expectOneLineRefusal(testing::runMeasured({c}), c);
}

TEST(ExitCodes, CheckEnvIs0OnAUsableMapAnd3WhenTheHybridIsRefused) {
  const std::string dir = testing::sourcePath("");
  EXPECT_EQ(testing::runMeasured({"check-env", dir + "environments/maps/paper_ex52.yaml"}).code, 0);
  // Two disks whose barrier supports meet: valid, but the hybrid construction is refused.
  EXPECT_EQ(testing::runMeasured({"check-env", dir + "tests/maps/touching_pair.yaml"}).code, 3);
}

}  // namespace
}  // namespace hb
