// The hybrid controller of Sanfelice et al.: on Example 5.1 the two-target controller of
// Section III (modes = targets, V_q = |x - A_q|^2); on maps the two-region barrier construction
// of Section IV / Example 5.2 with blocking blades at every saddle (contenders/
// hybrid_construction.hpp); on 3-D maps the two-mode construction with blocking walls
// (construction/hybrid_construction3d.hpp). Hysteresis parameters mu, lambda, gamma as in the
// paper.
#include <stdexcept>

#include "construction/hybrid_construction.hpp"
#include "construction/hybrid_construction3d.hpp"
#include "contenders/builtin_contenders.hpp"
#include "controllers/hybrid_lyapunov_controller.hpp"
#include "environments/map_limits.hpp"

namespace hb {
namespace {

// The same ranges as a map's `controller:` block (environments/map_limits.hpp): a value a map
// may not give is not accepted from a suite or the command line either.
ParameterSpec hysteresisParameter(const char* name, double def, double lo, double hi,
                                  const char* doc) {
  ParameterSpec p = atMost(above(realParameter(name, "", def, doc), lo), hi);
  p.grid = true;
  p.defaultNote = std::string("the map's controller.") + name + ", else " + formatNumber(def);
  return p;
}

class HybridContender final : public ContenderType {
 public:
  std::string name() const override { return "hybrid"; }
  std::string summary() const override {
    return "hybrid controller with logic mode q, Lyapunov functions V_q and hysteresis sets";
  }
  std::string source() const override {
    return "Sanfelice, Messina, Tuna, Teel, Sections III-IV, Examples 5.1 and 5.2";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = {
        hysteresisParameter("mu", 2.0, 1.0, map_limits::kMaxMu,
                            "jump when mu V_q(y) >= min V_p(y) + ... (mu > 1)"),
        hysteresisParameter("lambda", 0.7, 0.0, map_limits::kMaxMu,
                            "hysteresis margin; mu - lambda > 1"),
        hysteresisParameter("gamma", 0.5, 0.0, map_limits::kMaxGamma,
                            "flow-set level (Assumption 4.2)")};
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return std::nullopt;
    if (c.dimension() == 3) {
      const HybridValidity3d v = checkHybridConstruction3d(*c.map, *c.fields);
      if (!v.valid)
        return "the two-region construction does not apply to " + c.map->file + ": " +
               v.reasons.front();
      return std::nullopt;
    }
    const HybridValidity v = checkHybridConstruction(*c.map, *c.fields);
    if (!v.trap.empty()) return c.map->file + ": " + v.trap;
    if (!v.valid)
      return "the two-region construction does not apply to " + c.map->file + ": " +
             v.reasons.front();
    return std::nullopt;
  }
  void validate(const Parameters& p) const override { check(resolve(p, nullptr)); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    const HysteresisParameters h = resolve(p, c.map);
    check(h);
    ContenderBuild b;
    b.resolved = {{"mu", formatNumber(h.mu)},
                  {"lambda", formatNumber(h.lambda)},
                  {"gamma", formatNumber(h.gamma)}};
    if (c.map && c.dimension() == 3) {  // the two-region construction with blocking walls
      b.controller = makeHybrid3d(*c.map, *c.fields, h);
      return b;
    }
    if (c.map) {
      try {
        b.controller = makeBladeHybrid(*c.map, *c.fields, h);
      } catch (const std::invalid_argument& e) {
        throw fieldError(e);
      }
      return b;
    }
    std::vector<std::shared_ptr<const LyapunovFunction>> v;
    for (const Vec& a : c.targets) v.push_back(std::make_shared<QuadraticLyapunov>(a));
    b.controller = std::make_shared<HybridLyapunovController>(v, h);
    return b;
  }

 private:
  // Given values over the map's `controller:` block over the defaults.
  static HysteresisParameters resolve(const Parameters& p, const EnvironmentSpec* map) {
    HysteresisParameters h;
    if (map) h = mapHysteresis(*map, h);
    if (p.given("mu")) h.mu = p.number("mu");
    if (p.given("lambda")) h.lambda = p.number("lambda");
    if (p.given("gamma")) h.gamma = p.number("gamma");
    return h;
  }
  static void check(const HysteresisParameters& h) {
    try {
      hb::validate(h);
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
  }
};

}  // namespace

std::shared_ptr<const ContenderType> hybridContender() {
  return std::make_shared<HybridContender>();
}

}  // namespace hb
