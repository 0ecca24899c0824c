// Builds the Problem that the command-line options name: a paper example (`--example 5.1`) or an
// environment file (`--env FILE`), with the map's own controller parameters used wherever the
// command line does not set them, and resolves named starts (the map's `starts`, and the saddle
// starts `saddle<i>`, `saddle<i>_s<k>` along the stable direction and `saddle<i>_u<k>` across).
#pragma once

#include <CLI/CLI.hpp>

#include "bench/cli/env_problem.hpp"
#include "bench/cli/options.hpp"

namespace hb {

struct LoadedProblem {
  Problem problem;
  std::optional<EnvironmentSpec> env;
};

LoadedProblem loadProblem(const CLI::App& cmd, CommonOptions& o);

struct NamedPoint {
  std::string name;
  Vec x;
};

// Saddle starts: each saddle, and `count` offsets on each side along the stable and the unstable
// direction, spaced radius / count (metres).
std::vector<NamedPoint> saddleStarts(const Problem& p, double radius = 0.01, int count = 2);

// "X1,X2" or a start name of the map; throws UsageError naming --start.
Vec resolveStart(const LoadedProblem& lp, const std::string& text);

}  // namespace hb
