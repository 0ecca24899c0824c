// printMapSummary: the first lines of check-env's text report, the same for a map of either
// dimension: name and file, workspace box, target, vehicle radius, barrier width, the obstacles
// of its shape table (with close obstacles' own barrier widths), and the clearance at the target
// and at each named start. Coordinates in metres, as %g.
#pragma once

#include "construction/map_fields.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

void printMapSummary(const EnvironmentSpec& env, const MapFields& fields);

// One line "LABEL: N critical point(s)", then one per point: kind, position, value, Hessian
// eigenvalues and the stable and unstable directions (planar maps).
void printCritical(const char* label, const std::vector<CriticalPoint>& points);

}  // namespace hb
