// Khatib's artificial potential field (controllers/potential_field.hpp): attractive
// 1/2 k_att |x - x_g|^2 plus 1/2 eta (1/rho - 1/rho0)^2 per obstacle within rho0; Khatib, "Real-
// time obstacle avoidance for manipulators and mobile robots", IJRR 5(1), 1986.
#include <stdexcept>

#include "contenders/builtin_contenders.hpp"
#include "contenders/obstacle_pieces.hpp"
#include "controllers/potential_field.hpp"

namespace hb {
namespace {

class PotentialFieldContender final : public ContenderType {
 public:
  std::string name() const override { return "potential-field"; }
  std::string summary() const override {
    return "gradient flow of Khatib's attractive plus repulsive artificial potential";
  }
  std::string source() const override {
    return "Khatib, Real-time obstacle avoidance for manipulators and mobile robots, IJRR 1986";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      const PotentialFieldParameters d;
      auto param = [](const char* n, const char* unit, double def, double hi, const char* doc) {
        ParameterSpec s = atMost(above(realParameter(n, unit, def, doc), 0), hi);
        s.grid = true;
        return s;
      };
      return std::vector<ParameterSpec>{
          param("k_att", "1/s", d.kAtt, 1e3, "attractive gain"),
          param("eta", "m^4/s", d.eta, 1e6, "repulsive gain"),
          param("rho0", "m", d.rho0, 1e6, "influence distance of each obstacle")};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return "Example " + c.example + " has no obstacle map";
    return std::nullopt;
  }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    PotentialFieldParameters q;
    q.kAtt = p.number("k_att");
    q.eta = p.number("eta");
    q.rho0 = p.number("rho0");
    ContenderBuild b;
    try {
      q.validate();
      // Every shape of either dimension: one FCL field per obstacle, and the map's. Both of the
      // contender's map (c.map: obstacles inflated by a look-ahead; c.fields are the map's own).
      b.controller =
          makePotentialField(c.map->target, fclObstaclePieces(*c.map), fclObstacleField(*c.map), q);
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
    return b;
  }
};

}  // namespace

std::shared_ptr<const ContenderType> potentialFieldContender() {
  return std::make_shared<PotentialFieldContender>();
}

}  // namespace hb
