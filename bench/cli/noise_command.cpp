// `hybridbench noise [--json]`: every registered noise model with its summary and what the suite
// planner reads from its type (draws from the seed, holds for tau, needs a decision boundary or
// a jump set), read from the noise registry.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/cli/commands.hpp"
#include "experiment/noise_registry.hpp"

namespace hb {
namespace {

nlohmann::json noiseJson(const NoiseType& t) {
  return {{"name", t.name()},
          {"summary", t.summary()},
          {"random", t.random()},
          {"held", t.held()},
          {"needs_boundary", t.needsBoundary(NoiseSpec{})},
          {"needs_jump_set", t.needsJumpSet()}};
}

}  // namespace

Command addNoise(CLI::App& app) {
  auto* cmd = app.add_subcommand("noise", "List the registered noise models");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "As JSON");
  return [json] {
    inputsValidated();
    const auto& all = NoiseRegistry::global().all();
    if (*json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& t : all) j.push_back(noiseJson(*t));
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    for (const auto& t : all)
      std::printf("%-11s %s%s%s\n", t->name().c_str(), t->summary().c_str(),
                  t->random() ? " [random]" : "",
                  t->needsBoundary(NoiseSpec{}) ? " [needs a decision boundary]"
                  : t->needsJumpSet()           ? " [needs a jump set]"
                                                : "");
    return 0;
  };
}

}  // namespace hb
