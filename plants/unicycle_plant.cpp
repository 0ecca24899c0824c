// The kinematic unicycle (core/unicycle.hpp), realised by the look-ahead point (default) or by
// heading alignment.
#include <cmath>

#include "core/unicycle.hpp"
#include "plants/builtin_plants.hpp"
#include "plants/heading_realiser.hpp"
#include "plants/look_ahead_realiser.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

class UnicyclePlant final : public PlantType {
 public:
  std::string name() const override { return "unicycle"; }
  std::string summary() const override {
    return "x' = v cos(theta), y' = v sin(theta), theta' = omega; |v| <= max_speed (v >= 0 "
           "without reverse), |omega| <= max_turn_rate";
  }
  std::vector<std::string> keys() const override {
    return {"max_turn_rate", "reverse",      "realiser",
            "look_ahead",    "heading_gain", "initial_heading"};
  }
  std::vector<std::string> realisers() const override { return {"look_ahead", "heading"}; }
  std::vector<NoiseChannel> noiseChannels() const override { return {{"heading", "rad", 2, 1}}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2", "theta"}; }
  VehicleProblem check(const VehicleSpec& v) const override {
    if (auto p = PlantType::check(v)) return p;
    if (auto p = checkVehicleNumber("max_speed", v.maxSpeed, true)) return p;
    if (auto p = checkVehicleNumber("max_turn_rate", v.maxTurnRate, true)) return p;
    if (auto p = checkVehicleNumber("look_ahead", v.lookAhead, false)) return p;
    if (auto p = checkVehicleNumber("heading_gain", v.headingGain, false)) return p;
    if (v.initialHeading && !std::isfinite(*v.initialHeading))
      return std::make_pair(std::string("initial_heading"), std::string("must be finite (rad)"));
    return std::nullopt;
  }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int /*dimension*/) const override {
    return std::make_shared<Unicycle>(v.maxSpeed, v.maxTurnRate, v.reverse);
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec& v) const override {
    const Unicycle u(v.maxSpeed, v.maxTurnRate, v.reverse);
    if (v.realiser == "heading")
      return std::make_shared<HeadingRealiser>(v.headingGain, u.maxSpeed(), u.minSpeed(),
                                               u.maxTurnRate());
    return std::make_shared<LookAheadRealiser>(v.lookAhead, u.maxSpeed(), u.minSpeed(),
                                               u.maxTurnRate());
  }
};

}  // namespace

void registerUnicycle(PlantRegistry& r) {
  r.add(std::make_shared<UnicyclePlant>());
}

}  // namespace hb
