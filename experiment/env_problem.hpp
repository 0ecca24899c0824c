// Problems on obstacle maps (environment files): any registered contender on the map's vehicle,
// with the goal ball, collision and left-workspace terminal sets, and the decision boundaries of
// the Theorem 2.6 adversary at the single-barrier V's saddles.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "contenders/hybrid_construction.hpp"
#include "contenders/map_fields.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/problem.hpp"

namespace hb {

// The problem of contender `spec` on a map: the vehicle (`vehicle` when given, else the map's
// own), the contender built by the registry (contenders/), the goal, collision and
// left-workspace terminal sets, and one decision boundary per saddle of the single-barrier V.
// Throws ParameterError for a bad parameter and NotApplicable where the contender does not
// apply (both UsageErrors).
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
