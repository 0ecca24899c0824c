#include "experiment/contender_equilibria.hpp"

#include <algorithm>
#include <tuple>

#include "analysis/equilibria.hpp"
#include "analysis/equilibria_nd.hpp"
#include "construction/map_fields.hpp"  // criticalSearchSeeds
#include "experiment/own_saddles.hpp"   // the 3-D search's seeds

namespace hb {

namespace {

bool clearOf(const std::vector<std::shared_ptr<const TerminalSet>>& hazards, const Vec& y) {
  for (const auto& h : hazards)
    if (h->value(y) <= 0) return false;
  return true;
}

nlohmann::json planarEquilibria(const Problem& problem, const EnvironmentSpec& env) {
  const Controller& c = *problem.workspaceController;
  auto free = [&problem](const Eigen::Vector2d& y) {
    Vec v(2);
    v << y.x(), y.y();
    return clearOf(problem.hazards, v);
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

// 3-D maps: the search of analysis/equilibria_nd.hpp with the own-saddle seeds
// (experiment/own_saddles.hpp), the map's V saddles as hints, in each flowing mode.
nlohmann::json spatialEquilibria(const Problem& problem, const EnvironmentSpec& env) {
  const Controller& c = *problem.workspaceController;
  EquilibriumOptionsNd o;
  o.lo = env.boundsLo;
  o.hi = env.boundsHi;
  o.gridPerAxis = kOwnSaddleGridNd;
  o.randomSeeds = kOwnSaddleRandomSeedsNd;
  if (const auto coarse = criticalSearchSeeds())
    std::tie(o.gridPerAxis, o.randomSeeds) =
        std::make_pair(std::max(2, coarse->first / 2), coarse->second);
  for (const Problem::SaddleBoundary& s : problem.saddles) o.extraSeeds.push_back(s.saddle);
  nlohmann::json out = nlohmann::json::array();
  for (int q = 0; q < std::min(c.numModes(), 8); ++q) {
    const FieldNd u = [&c, q](const Vec& y, Vec& w) {
      c.control(y, q, w);
      return true;
    };
    const DomainNd free = [&](const Vec& y) {
      return clearOf(problem.hazards, y) && c.flowSetValue(y, q) <= 0;
    };
    for (const EquilibriumNd& e : findEquilibriaNd(u, free, o)) {
      std::vector<double> re, im;
      for (const auto& l : e.eigenvalues) re.push_back(l.real()), im.push_back(l.imag());
      out.push_back({{"mode", q + 1},
                     {"position", std::vector<double>(e.position.begin(), e.position.end())},
                     {"kind", toString(e.kind)},
                     {"eigenvalues_real", re},
                     {"eigenvalues_imag", im},
                     {"in_jump_set", c.jumpSetValue(e.position, q) <= 0}});
    }
  }
  return out;
}

}  // namespace

nlohmann::json contenderEquilibria(const Problem& problem, const EnvironmentSpec& env) {
  return env.dimension() == 2 ? planarEquilibria(problem, env) : spatialEquilibria(problem, env);
}

}  // namespace hb
