// A second hybrid design (controllers/avoidance_hybrid_controller.hpp): go-to-target and
// go-round modes with hysteresis between an activation and a release distance, after Berkane,
// Bisoffi, Dimarogonas, "A hybrid controller for obstacle avoidance in an n-dimensional
// Euclidean space", ECC 2019 (and their several-obstacle journal version); our construction
// for disks and spheres, see controllers/README.md for what is theirs and what is ours.
#include <stdexcept>

#include "contenders/builtin_contenders.hpp"
#include "controllers/avoidance_hybrid_controller.hpp"

namespace hb {
namespace {

class AvoidanceHybridContender final : public ContenderType {
 public:
  std::string name() const override { return "avoidance-hybrid"; }
  std::string summary() const override {
    return "hybrid go-to-target / go-round-obstacle feedback with hysteresis (disk obstacles)";
  }
  std::string source() const override {
    return "after Berkane, Bisoffi, Dimarogonas, ECC 2019 (arXiv 1903.04392)";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      const AvoidanceHybridParameters d;
      auto positive = [](const char* n, const char* unit, double def, const char* doc) {
        ParameterSpec s = above(realParameter(n, unit, def, doc), 0);
        s.grid = true;
        return s;
      };
      ParameterSpec exitCos = below(
          positive("exit_cosine", "", d.exitCosine, "leave going round when cos b >= this"), 1);
      return std::vector<ParameterSpec>{
          positive("gain", "1/s", d.gain, "u = -gain (y - x_goal) in the go-to-target mode"),
          positive("activation_distance", "m", d.activationDistance,
                   "start going round within this clearance"),
          positive("release_distance", "m", d.releaseDistance,
                   "stop going round beyond this clearance (> activation_distance)"),
          exitCos,
          positive("escape_speed", "m/s", d.escapeSpeed,
                   "speed out of an obstacle a noisy measurement falls into"),
          auxiliaryAngle()};
    }();
    return p;
  }
  std::optional<std::string> applies(const ContenderContext& c) const override {
    if (!c.map) return "Example " + c.example + " has no obstacle map";
    return avoidanceHybridApplies(*c.map);
  }
  void validate(const Parameters& p) const override { check(parameters(p)); }
  ContenderBuild build(const ContenderContext& c, const Parameters& p) const override {
    const AvoidanceHybridParameters q = parameters(p);
    check(q);
    // applies() used the default distances; the given ones may not fit the map.
    if (auto why = avoidanceHybridApplies(*c.map, q)) throw NotApplicable(name(), *why);
    ContenderBuild b;
    // The field of the contender's map (c.map: inflated by a look-ahead; c.fields are the map's).
    b.controller = makeAvoidanceHybrid(*c.map, q);
    return b;
  }

 private:
  static ParameterSpec auxiliaryAngle() {
    ParameterSpec s = below(above(realParameter("auxiliary_angle", "deg", 30.0,
                                                "3-D maps: angle of the avoidance modes' "
                                                "auxiliary points from the target, seen from "
                                                "the obstacle's centre"),
                                  0),
                            90);
    s.grid = true;
    return s;
  }
  static AvoidanceHybridParameters parameters(const Parameters& p) {
    AvoidanceHybridParameters q;
    q.gain = p.number("gain");
    q.activationDistance = p.number("activation_distance");
    q.releaseDistance = p.number("release_distance");
    q.exitCosine = p.number("exit_cosine");
    q.escapeSpeed = p.number("escape_speed");
    q.auxiliaryAngle = p.number("auxiliary_angle");
    return q;
  }
  static void check(const AvoidanceHybridParameters& q) {
    try {
      hb::validate(q);
    } catch (const std::invalid_argument& e) {
      throw fieldError(e);
    }
  }
};

}  // namespace

std::shared_ptr<const ContenderType> avoidanceHybridContender() {
  return std::make_shared<AvoidanceHybridContender>();
}

}  // namespace hb
