#include "bench/cli/problem_loader.hpp"

#include <cctype>

#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "environments/environment_loader3d.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/env_problem3d.hpp"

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
      if (mapDimension(o.env) == 3) {
        lp.env3d = loadEnvironment3d(o.env);
        const MapFields3d fields3d = buildMapFields3d(*lp.env3d);
        lp.problem = makeMap3dProblem(*lp.env3d, fields3d, o.controller,
                                      resolveVehicle(cmd, o, lp.env3d->vehicle));
        return lp;
      }
      lp.env = loadEnvironment(o.env);
    } catch (const EnvironmentError& e) {
      throw UsageError(e.what());
    }
    MapFields fields = buildMapFields(*lp.env);
    checkFreeSpace(*lp.env, fields);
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
  if (lp.env3d)
    for (const NamedStart3d& s : lp.env3d->starts)
      if (s.name == text) return Vec(s.position);
  if (lp.env)
    for (const NamedStart& s : lp.env->starts)
      if (s.name == text) {
        Vec v(2);
        v << s.position.x(), s.position.y();
        return lp.problem.startState(v);
      }
  for (const NamedPoint& s : saddleStarts(lp.problem))
    if (s.name == text) return lp.problem.startState(s.x);
  throw UsageError("--start: '" + text + "' is neither the plant's state (" +
                   std::to_string(lp.problem.plant->stateDim()) +
                   " comma-separated numbers) nor a start of this map");
}

}  // namespace hb
