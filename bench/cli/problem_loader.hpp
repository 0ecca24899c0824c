// Builds the Problem that the command-line options name: a paper example (`--example 5.1`) or an
// environment file (`--env FILE`), with the map's own controller parameters used wherever the
// command line does not set them, and resolves named starts (the map's `starts`, and the saddle
// starts `saddle<i>`, `saddle<i>_s<k>` along the stable direction and `saddle<i>_u<k>` across).
#pragma once

#include <CLI/CLI.hpp>

#include "bench/cli/options.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/saddle_starts.hpp"

namespace hb {

struct LoadedProblem {
  Problem problem;
  std::optional<EnvironmentSpec> env;  // the map, of either dimension; empty for an example
};

LoadedProblem loadProblem(const CLI::App& cmd, CommonOptions& o);

// "X1,X2" or a start name of the map; throws UsageError naming --start.
Vec resolveStart(const LoadedProblem& lp, const std::string& text);

}  // namespace hb
