#include "experiment/contender_equilibria.hpp"

#include <algorithm>
#include <tuple>

#include "analysis/equilibria.hpp"
#include "construction/map_fields.hpp"  // criticalSearchSeeds

namespace hb {

nlohmann::json contenderEquilibria(const Problem& problem, const EnvironmentSpec& env) {
  const Controller& c = *problem.workspaceController;
  const auto& hazards = problem.hazards;
  auto free = [&hazards](const Eigen::Vector2d& y) {
    Vec v(2);
    v << y.x(), y.y();
    for (const auto& h : hazards)
      if (h->value(v) <= 0) return false;
    return true;
  };
  EquilibriumOptions eo;
  eo.lo = env.boundsLo;
  eo.hi = env.boundsHi;
  if (criticalSearchSeeds()) std::tie(eo.gridPerAxis, eo.randomSeeds) = *criticalSearchSeeds();
  nlohmann::json out = nlohmann::json::array();
  for (int q = 0; q < std::min(c.numModes(), 8); ++q)
    for (const Equilibrium& e : equilibriaOfController(c, q, free, eo))
      out.push_back({{"mode", q + 1},
                     {"position", {e.position.x(), e.position.y()}},
                     {"kind", toString(e.kind)},
                     {"eigenvalues_real", {e.eigenvaluesReal.x(), e.eigenvaluesReal.y()}},
                     {"eigenvalues_imag", {e.eigenvaluesImag.x(), e.eigenvaluesImag.y()}},
                     {"in_jump_set", e.inJumpSet}});
  return out;
}

}  // namespace hb
