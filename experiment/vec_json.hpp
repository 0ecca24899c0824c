// vecJson: a point or vector (Vec, any dimension) as a JSON array of its coordinates, the one
// form every result and report file writes them in.
#pragma once

#include <nlohmann/json.hpp>

#include "core/vec.hpp"

namespace hb {

nlohmann::json vecJson(const Vec& v);

}  // namespace hb
