// One declared parameter (core/parameter_spec.hpp) as the listing commands show it: a JSON
// object (name, type, default, range, unit, grid, doc) and a text row. `hybridbench contenders`
// lists contender parameters with them, `hybridbench plants` the plants' vehicle settings.
#pragma once

#include <nlohmann/json.hpp>

#include "core/parameter_spec.hpp"

namespace hb {

nlohmann::json parameterJson(const ParameterSpec& p);
// "    name   type   default D   RANGE UNIT; doc" on stdout.
void printParameter(const ParameterSpec& p);

}  // namespace hb
