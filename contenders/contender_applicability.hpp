// contenderApplicability: which registered contenders apply to a map of either dimension, as
// check-env lists them (text and JSON): one entry per contender ("" when it applies, else the
// reason), the plan-and-track planners as one `ompl:<planner>` entry, the hybrid's from the
// construction check check-env has already made (its validity is that check, not a second one).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "construction/map_fields.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// hybridReason: why the two-region construction refuses the map, "" when it is valid.
std::vector<std::pair<std::string, std::string>> contenderApplicability(
    const EnvironmentSpec& env, const MapFields& fields, const std::string& hybridReason);

}  // namespace hb
