// The `hybridbench` subcommands. Each registers its options on a CLI11 app and returns the
// function to run after parsing; validation errors are thrown as UsageError before any file is
// written.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace hb {

using Command = std::function<int()>;

Command addSimulate(CLI::App& app);
Command addMargins(CLI::App& app);
Command addSets(CLI::App& app);
Command addTolerance(CLI::App& app);
Command addSaddles(CLI::App& app);
Command addCheckEnv(CLI::App& app);

// Parses and runs; prints one-line errors; returns the process exit code.
int runCli(int argc, char** argv);

}  // namespace hb
