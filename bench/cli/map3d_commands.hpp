// The 3-D branches of `check-env` and `saddles`: for a `dimension: 3` map they report what the
// map holds (obstacles, free space at the target and the starts, the single-barrier V's critical
// points in R^3 with their stable and unstable subspaces, the blocking walls, which contenders
// apply) as text or as the JSON of experiment/env_report3d.hpp.
#pragma once

#include "construction/map_fields.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// `check-env FILE` on a 3-D map (loaded, with its fields): exit 0, or 3 when the two-region
// hybrid construction refuses it (as for 2-D maps).
int checkEnv3d(const EnvironmentSpec& env, const MapFields& fields, bool json);

// `saddles --env FILE` on a 3-D map.
int saddles3d(const MapFields& fields, bool json);

}  // namespace hb
