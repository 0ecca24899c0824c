// The `hybridbench` subcommands. Each, in its own file bench/cli/<name>_command.cpp, registers
// its options on a CLI11 app and returns the function to run after parsing; validation errors
// are thrown as UsageError before any file is written. runCli (run_cli.cpp) lists the built-in
// ones and dispatches.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace hb {

using Command = std::function<int()>;

Command addSimulate(CLI::App& app);
Command addMargins(CLI::App& app);
Command addSets(CLI::App& app);
Command addTolerance(CLI::App& app);
Command addSaddles(CLI::App& app);
Command addCheckEnv(CLI::App& app);
Command addPlanBench(CLI::App& app);
Command addPlants(CLI::App& app);
Command addNoise(CLI::App& app);

// Subcommands the executable adds beside the built-in ones: the suite commands (run, merge,
// plot, slurm; bench/cli/suite_commands.hpp).
using ExtraCommands = std::vector<std::pair<std::string, std::function<Command(CLI::App&)>>>;

// Parses and runs; prints one-line errors; returns the process exit code.
int runCli(int argc, char** argv, const ExtraCommands& extra = {});

// Validation-only runs, for the CLI fuzzer (tests/fuzz/fuzz_cli.cpp): when on, each command stops
// at inputsValidated(), the point where its inputs are checked and before it computes, writes or
// spawns anything, and runCli returns 0 there. Off in the executable.
void setValidateOnly(bool on);
// Each command calls this once its inputs are validated; throws ValidationDone when validate-only
// is on. ValidationDone is not a std::exception, so no command's own catch handler takes it.
struct ValidationDone {};
void inputsValidated();

}  // namespace hb
