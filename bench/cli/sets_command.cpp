// `hybridbench sets`: V_q, h_C and h_D on a grid, for plots.
#include "bench/cli/commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/cli/options.hpp"
#include "bench/cli/problem_loader.hpp"
#include "core/errors.hpp"
#include "core/limits.hpp"
#include "experiment/output_path.hpp"
#include "experiment/result_writer.hpp"

namespace hb {
namespace fs = std::filesystem;

Command addSets(CLI::App& app) {
  auto* cmd = app.add_subcommand("sets", "Write V_q, h_C and h_D on a grid (sets.csv) for plots");
  auto o = std::make_shared<CommonOptions>();
  auto spacing = std::make_shared<double>(0.02);
  auto out = std::make_shared<std::string>();
  addProblemOptions(*cmd, *o);
  cmd->add_option("--spacing", *spacing, "Grid spacing (at most 1e6 grid points)")
      ->capture_default_str();
  cmd->add_option("--out", *out, "Output CSV file")->required();
  return [cmd, o, spacing, out] {
    requirePositive("--spacing", *spacing);
    checkProblemOptions(*o);
    checkOutputFile(*out);
    o->controller.kind = "hybrid";
    const LoadedProblem lp = loadProblem(*cmd, *o);
    if (lp.env && lp.env->dimension() == 3)
      throw UsageError(
          "--env: sets samples planar maps; for a 3-D map `check-env --json` "
          "reports V, V_1, V_2 on its section through the target and the saddle");
    const Box& b = lp.problem.environment.region;
    // Grid points per axis, counted in floating point: the cast to int comes after the check.
    const double c1 = std::round((b.hi[0] - b.lo[0]) / *spacing);
    const double c2 = std::round((b.hi[1] - b.lo[1]) / *spacing);
    if ((c1 + 1) * (c2 + 1) > limits::kMaxSetsCells)
      throw UsageError("--spacing: " + formatNumber((c1 + 1) * (c2 + 1)) +
                       " grid points, more than the limit " + limits::text(limits::kMaxSetsCells));
    const Controller& c = *lp.problem.workspaceController;
    // V_q by controller type; on maps with K blade pairs, columns 1 and 2 are the two extreme
    // modes (every pair excluding its first blade, and every pair its second).
    if (!c.hasModeLyapunov())
      throw UsageError("--controller: " + c.name() + " has no Lyapunov function V_q per mode");
    auto lyapunov = [&c](const Vec& y, int q) { return c.modeLyapunov(y, q); };
    const int modes[2] = {0, c.numModes() - 1};
    // On maps, also the clearance d and the single-barrier V of eq. (11).
    std::shared_ptr<const LyapunovFunction> single;
    std::shared_ptr<const DistanceField> clearance;
    if (lp.env) {
      const MapFields fields = buildMapFields(*lp.env);
      clearance = fields.obstacles;
      single = std::make_shared<BarrierLyapunov>(lp.env->target, fields.barrierClearance,
                                                 fields.barrier);
    }
    std::string s = single ? "x1,x2,d,V" : "x1,x2";
    for (const char* col : {"V", "hC", "hD"})
      for (int q = 1; q <= 2; ++q) s += "," + std::string(col) + std::to_string(q);
    s += "\n";
    const int n1 = static_cast<int>(c1);
    const int n2 = static_cast<int>(c2);
    char buf[64];
    Vec y(2);
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.8g", v);
      s += buf;
    };
    inputsValidated();
    for (int i2 = 0; i2 <= n2; ++i2)
      for (int i1 = 0; i1 <= n1; ++i1) {
        y << b.lo[0] + i1 * *spacing, b.lo[1] + i2 * *spacing;
        std::snprintf(buf, sizeof buf, "%.6g,%.6g", y[0], y[1]);
        s += buf;
        if (single) {
          put(clearance->clearance(Eigen::Vector2d(y[0], y[1])).distance);
          put(single->value(y));
        }
        for (int q : modes) put(lyapunov(y, q));
        for (int q : modes) put(c.flowSetValue(y, q));
        for (int q : modes) put(c.jumpSetValue(y, q));
        s += "\n";
      }
    const fs::path path(*out);
    if (path.has_parent_path()) createOutputDir(path.parent_path());
    writeFileAtomically(path, s);
    return 0;
  };
}

}  // namespace hb
