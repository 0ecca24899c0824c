// The test-support helpers that need the experiment layer (tests/test_support.hpp).
#include "tests/test_support.hpp"

#include "construction/map_fields.hpp"
#include "experiment/env_problem.hpp"
#include "experiment/trial.hpp"

namespace hb::testing {

Problem shippedMapProblem(const std::string& map, const std::string& contender,
                          const std::vector<std::pair<const char*, double>>& params,
                          const VehicleSpec& vehicle) {
  return mapProblem(shippedMap(map), contender, params, vehicle);
}

Problem mapProblem(const EnvironmentSpec& env, const std::string& contender,
                   const std::vector<std::pair<const char*, double>>& params,
                   const VehicleSpec& vehicle) {
  const MapFields fields = buildMapFields(contenderMap(env, vehicle));
  ControllerSpec cs;
  cs.kind = contender;
  for (const auto& [name, value] : params) cs.params.set(name, value);
  return makeMapProblem(env, fields, cs, vehicle);
}

TrialResult trialFrom(const Problem& p, const Vec& z0, const std::string& noise, double eps,
                      double horizon) {
  return trialFromState(p, p.startState(z0), noise, eps, horizon);
}

TrialResult trialFromState(const Problem& p, const Vec& x0, const std::string& noise, double eps,
                           double horizon) {
  TrialSpec t;
  t.start = x0;
  t.noise.kind = noise;
  t.noise.eps = eps;
  t.goalRadius = 0.25;
  t.simulation.horizon = horizon;
  t.simulation.recordArc = false;
  validate(p, t);
  return runTrial(p, t);
}

}  // namespace hb::testing
