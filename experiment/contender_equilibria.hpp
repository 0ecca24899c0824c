// contenderEquilibria: the equilibria of a contender's closed-loop field u(y) on a map, in each
// of its modes (at most 8), found by the equilibrium search over the map's bounds
// (analysis/equilibria.hpp in the plane, analysis/equilibria_nd.hpp on 3-D maps, seeded as the
// own-saddle search is) and classified by the Jacobian: CBF-QP boundary equilibria,
// potential-field minima, navigation-function saddles. As JSON: mode (1-based), position (m,
// world frame), kind, eigenvalues (real and imaginary parts, one per coordinate), and whether the
// mode's jump set holds the point. `hybridbench saddles --contender NAME` prints it.
#pragma once

#include <nlohmann/json.hpp>

#include "environments/environment_spec.hpp"
#include "experiment/problem.hpp"

namespace hb {

nlohmann::json contenderEquilibria(const Problem& problem, const EnvironmentSpec& env);

}  // namespace hb
