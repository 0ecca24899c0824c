// Problems on obstacle maps (map files of either dimension): any registered contender on the
// map's vehicle, with the goal ball, collision and left-workspace terminal sets, and the decision
// boundaries of the Theorem 2.6 adversary at the single-barrier V's saddles (in R^3 each with its
// unstable plane, which the adversary attacks across the stable curve).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "construction/hybrid_construction.hpp"
#include "construction/map_fields.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/problem.hpp"

namespace hb {

// The problem of contender `spec` on a map: the vehicle (`vehicle` when given, else the map's
// own), the contender built by the registry (contenders/), the goal, collision and
// left-workspace terminal sets, and one decision boundary per saddle of the single-barrier V.
// Throws ParameterError for a bad parameter, NotApplicable where the contender does not apply
// (or has no construction in the map's dimension), UsageError for a vehicle the plant registry
// refuses (a plant without a workspace of the map's dimension, impossible bounds).
//
// `fields` are those of the map as the contender sees it, buildMapFields(contenderMap(env,
// vehicle)): with a look-ahead realiser its obstacles are inflated by the look-ahead distance l,
// and the contender (its barrier, saddles, blades, planner) works on the inflated map, while the
// collision and left-workspace sets are the body's on `env` itself.
Problem makeMapProblem(const EnvironmentSpec& env, const MapFields& fields,
                       const ControllerSpec& spec,
                       const std::optional<VehicleSpec>& vehicle = std::nullopt);

// The map as a contender on `vehicle` sees it: vehicle_radius grown by the realiser's
// inflation (the look-ahead distance), the map itself otherwise. Throws UsageError for a vehicle
// the plant registry refuses.
EnvironmentSpec contenderMap(const EnvironmentSpec& env, const VehicleSpec& vehicle);

}  // namespace hb
