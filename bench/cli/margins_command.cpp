// `hybridbench margins`: the hybrid controller's existence and jump margins.
#include "bench/cli/commands.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/robustness_margins.hpp"
#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "experiment/output_path.hpp"
#include "experiment/result_writer.hpp"

namespace hb {

namespace {

MarginOptions marginOptionsFor(const Problem& p, double resolution) {
  MarginOptions m;
  m.region = p.environment.region;
  m.resolution = resolution;
  return m;
}

nlohmann::json distanceJson(const BoundaryDistance& d) {
  return {{"distance", d.distance},
          {"a", vecJson(d.a)},
          {"b", vecJson(d.b)},
          {"mode_a", d.modeA + 1},
          {"mode_b", d.modeB + 1}};
}

}  // namespace

Command addMargins(CLI::App& app) {
  auto* cmd = app.add_subcommand("margins", "Existence and jump margins of the hybrid controller");
  auto o = std::make_shared<CommonOptions>();
  auto json = std::make_shared<bool>(false);
  auto resolution = std::make_shared<double>(2e-3);
  auto out = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->add_option("--resolution", *resolution, "Contour grid spacing")->capture_default_str();
  cmd->add_option("--out", *out, "Also write the JSON to this file");
  return [cmd, o, json, resolution, out] {
    requirePositive("--resolution", *resolution);
    checkProblemOptions(*o);
    if (cmd->count("--env") > 0)
      throw UsageError("--env: margins computes the paper examples' margins only (--example)");
    o->controller.kind = "hybrid";
    contenderSpec(*cmd, *o);
    Problem problem;
    try {
      problem = makeExample(o->example, o->controller);
    } catch (const UsageError&) {
      rethrowForCommandLine(std::current_exception());
    }
    const Box& region = problem.environment.region;
    double nodes = 1;
    for (int i = 0; i < region.lo.size(); ++i)
      nodes *= std::ceil((region.hi[i] - region.lo[i]) / *resolution) + 1;
    if (nodes > limits::kMaxMarginNodes)
      throw UsageError("--resolution: " + formatNumber(nodes) +
                       " contour grid nodes, more than the limit " +
                       limits::text(limits::kMaxMarginNodes));
    if (!out->empty()) checkOutputFile(*out);
    inputsValidated();
    const RobustnessMargins m =
        computeMargins(*problem.workspaceController, marginOptionsFor(problem, *resolution));
    const HysteresisParameters& h = o->hysteresis;
    nlohmann::json j = {{"example", o->example},
                        {"mu", h.mu},
                        {"lambda", h.lambda},
                        {"gamma", h.gamma},
                        {"existence", distanceJson(m.existence)},
                        {"jump", distanceJson(m.jump)}};
    if (o->example == "5.1") j["paper"] = {{"existence", 0.1}, {"jump", 0.12}};
    if (!out->empty()) writeFileAtomically(*out, j.dump(2) + "\n");
    if (*json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("existence margin %.6f  (between the boundaries of C_c^%d and D_c^%d)\n",
                  m.existence.distance, m.existence.modeA + 1, m.existence.modeB + 1);
      std::printf("jump margin      %.6f  (between the boundaries of D_c^%d and D_c^%d)\n",
                  m.jump.distance, m.jump.modeA + 1, m.jump.modeB + 1);
    }
    return 0;
  };
}

}  // namespace hb
