// runCli: the dispatcher of the `hybridbench` subcommands. The built-in commands are listed
// once, in builtInCommands (one file each: bench/cli/<name>_command.cpp); the executable adds the
// suite commands (ExtraCommands). Validate-only mode for the CLI fuzzer lives here too.
#include "bench/cli/commands.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "bench/cli/contenders_command.hpp"
#include "bench/cli/options.hpp"
#include "core/errors.hpp"

namespace hb {

namespace {
bool validateOnly = false;
}  // namespace

void setValidateOnly(bool on) {
  validateOnly = on;
}

void inputsValidated() {
  if (validateOnly) throw ValidationDone{};
}

namespace {

// The built-in subcommands, in the order `--help` lists them: one line each (the command's own
// file is bench/cli/<name>_command.cpp).
const ExtraCommands& builtInCommands() {
  static const ExtraCommands commands = {
      {"simulate", addSimulate},    {"margins", addMargins},       {"sets", addSets},
      {"tolerance", addTolerance},  {"saddles", addSaddles},       {"check-env", addCheckEnv},
      {"plan-bench", addPlanBench}, {"contenders", addContenders}, {"plants", addPlants},
      {"noise", addNoise}};
  return commands;
}

// Prints one error line (see printableLine) to stderr.
void printError(const std::string& command, const std::string& message) {
  const std::string head =
      command.empty() ? "hybridbench: error: " : "hybridbench " + command + ": error: ";
  std::fprintf(stderr, "%s\n", printableLine(head + message).c_str());
}

// CLI11 would say "A subcommand is required" for a typo'd command: name it and list the valid
// ones instead. Returns the message, or "" when argv names a known command (or only options).
std::string commandProblem(int argc, char** argv,
                           const std::vector<std::pair<std::string, Command>>& commands) {
  std::string list;
  for (const auto& [n, run] : commands) list += (list.empty() ? "" : ", ") + n;
  if (argc < 2) return "a command is required; commands: " + list;
  const std::string first = argv[1];
  if (!first.empty() && first[0] == '-') return "";
  for (const auto& [n, run] : commands)
    if (n == first) return "";
  return "unknown command '" + first + "'; commands: " + list;
}

}  // namespace

int runCli(int argc, char** argv, const ExtraCommands& extra) {
  CLI::App app{
      "hybridbench: obstacle avoidance and multi-target regulation under measurement noise\n"
      "(reproduces Sanfelice, Messina, Tuna, Teel: robust hybrid controllers)"};
  app.require_subcommand(1);
  std::vector<std::pair<std::string, Command>> commands;
  for (const auto& [n, add] : builtInCommands()) commands.emplace_back(n, add(app));
  for (const auto& [n, add] : extra) commands.emplace_back(n, add(app));
  refuseUnusableValues(app);
  if (const std::string problem = commandProblem(argc, argv, commands); !problem.empty()) {
    printError("", problem);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError("", e.what());
    return 2;
  }
  std::string name;
  try {
    for (const auto& [n, run] : commands) {
      if (!app.get_subcommand(n)->parsed()) continue;
      name = n;
      return run();
    }
  } catch (const ValidationDone&) {
    return 0;
  } catch (const UsageError& e) {
    printError(name, e.what());
    return 2;
  } catch (const std::exception& e) {
    printError("", e.what());
    return 1;
  }
  return 2;
}

}  // namespace hb
