// Problems on 3-D maps (`dimension: 3` map files): a registered contender that has a 3-D
// construction, on the single integrator x' = sat(u) in R^3 (the only plant with a 3-D
// workspace so far: the unicycle is planar, and the realisers read planar decision points),
// with the goal ball, the collision and left-workspace terminal sets, and one saddle per saddle
// of the single-barrier V, each with its unstable plane (what the Theorem 2.6 adversary attacks
// in R^3). The 3-D counterpart of experiment/env_problem.hpp.
#pragma once

#include <optional>

#include "contenders/map_fields3d.hpp"
#include "environments/environment_spec3d.hpp"
#include "experiment/problem.hpp"

namespace hb {

// Throws ParameterError for a bad parameter, NotApplicable where the contender has no 3-D
// construction (or its construction refuses the map), UsageError for a vehicle that is not a
// single integrator or whose bounds the plant registry refuses.
Problem makeMap3dProblem(const EnvironmentSpec3d& env, const MapFields3d& fields,
                         const ControllerSpec& spec,
                         const std::optional<VehicleSpec>& vehicle = std::nullopt);

}  // namespace hb
