// The `hybridbench` subcommands. Each registers its options on a CLI11 app and returns the
// function to run after parsing; validation errors are thrown as UsageError before any file is
// written.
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

// Subcommands that live above hb_app (the suite runner), added by the executable.
using ExtraCommands = std::vector<std::pair<std::string, std::function<Command(CLI::App&)>>>;

// Parses and runs; prints one-line errors; returns the process exit code.
int runCli(int argc, char** argv, const ExtraCommands& extra = {});

}  // namespace hb
