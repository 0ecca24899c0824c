#include "bench/cli/problem_loader.hpp"

#include <cctype>

#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "experiment/env_problem.hpp"

namespace hb {

LoadedProblem loadProblem(const CLI::App& cmd, CommonOptions& o) {
  LoadedProblem lp;
  contenderSpec(cmd, o);
  try {
    if (o.env.empty()) {
      lp.problem =
          makeExample(o.example, o.controller, resolveVehicle(cmd, o, {}).value_or(VehicleSpec{}));
      return lp;
    }
    try {
      lp.env = loadEnvironment(o.env);
    } catch (const EnvironmentError& e) {
      throw UsageError(e.what());
    }
    MapFields fields = buildMapFields(*lp.env);
    if (lp.env->dimension() == 2) checkFreeSpace(*lp.env, fields);  // 3-D: by its loader
    const std::optional<VehicleSpec> vehicle = resolveVehicle(cmd, o, lp.env->vehicle);
    // A look-ahead realiser's contender sees the map with inflated obstacles.
    const EnvironmentSpec seen = contenderMap(*lp.env, vehicle.value_or(lp.env->vehicle));
    if (seen.vehicleRadius != lp.env->vehicleRadius) fields = buildMapFields(seen);
    lp.problem = makeMapProblem(*lp.env, fields, o.controller, vehicle);
  } catch (const UsageError&) {
    rethrowForCommandLine(std::current_exception());
    throw;
  }
  return lp;
}

Vec resolveStart(const LoadedProblem& lp, const std::string& text) {
  if (!text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' ||
                        text[0] == '.' || text[0] == '+'))
    return parseVector("--start", text);
  if (lp.env)
    for (const NamedStart& s : lp.env->starts)
      if (s.name == text) return lp.problem.startState(s.position);
  for (const NamedPoint& s : saddleStarts(lp.problem))
    if (s.name == text) return lp.problem.startState(s.x);
  throw UsageError("--start: '" + text + "' is neither the plant's state (" +
                   std::to_string(lp.problem.plant->stateDim()) +
                   " comma-separated numbers) nor a start of this map");
}

}  // namespace hb
