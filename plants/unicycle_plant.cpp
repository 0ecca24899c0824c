// The kinematic unicycle (core/unicycle.hpp), realised by the look-ahead point (default) or by
// heading alignment.
#include <cmath>
#include <cstdio>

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
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = [] {
      ParameterSpec heading = realParameter("initial_heading", "rad", 0.0,
                                            "heading at t = 0 of named and saddle starts");
      heading.defaultNote = "facing the target (`target`)";
      return std::vector<ParameterSpec>{
          atLeast(realParameter("max_turn_rate", "rad/s", 0.0, "|omega| bound; 0 = unbounded"), 0),
          boolParameter("reverse", true, "v in [-max_speed, max_speed]; false: v >= 0"),
          above(realParameter("look_ahead", "m", 0.1, "look_ahead realiser: the steered point's l"),
                0),
          above(realParameter("heading_gain", "1/s", 4.0, "heading realiser: k_omega"), 0),
          heading};
    }();
    return p;
  }
  std::string describe(const VehicleSpec& v) const override {
    const double w = vehicleNumber(*this, v, "max_turn_rate");
    char buf[64];
    std::snprintf(buf, sizeof buf, "max_turn_rate %.6g rad/s", w);
    std::string s = ", " + (w > 0 ? std::string(buf) : std::string("turn rate unbounded"));
    if (!reverse(v)) s += ", forward only";
    return s;
  }
  std::vector<std::string> realisers() const override { return {"look_ahead", "heading"}; }
  std::vector<NoiseChannel> noiseChannels() const override { return {{"heading", "rad", 2, 1}}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2", "theta"}; }
  VehicleProblem check(const VehicleSpec& v) const override {
    if (auto p = PlantType::check(v)) return p;
    if (auto p = checkVehicleNumber("max_speed", v.maxSpeed, true)) return p;
    if (auto p =
            checkVehicleNumber("max_turn_rate", vehicleNumber(*this, v, "max_turn_rate"), true))
      return p;
    for (const char* gain : {"look_ahead", "heading_gain"})
      if (auto p = checkVehicleNumber(gain, vehicleNumber(*this, v, gain), false)) return p;
    const auto heading = v.settings.numbers().find("initial_heading");
    if (heading != v.settings.numbers().end() && !std::isfinite(heading->second))
      return std::make_pair(std::string("initial_heading"), std::string("must be finite (rad)"));
    return std::nullopt;
  }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int /*dimension*/) const override {
    return std::make_shared<Unicycle>(unicycle(v));
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec& v) const override {
    const Unicycle u = unicycle(v);
    if (v.realiser == "heading")
      return std::make_shared<HeadingRealiser>(vehicleNumber(*this, v, "heading_gain"),
                                               u.maxSpeed(), u.minSpeed(), u.maxTurnRate());
    return std::make_shared<LookAheadRealiser>(vehicleNumber(*this, v, "look_ahead"), u.maxSpeed(),
                                               u.minSpeed(), u.maxTurnRate());
  }

 private:
  bool reverse(const VehicleSpec& v) const { return vehicleNumber(*this, v, "reverse") != 0; }
  Unicycle unicycle(const VehicleSpec& v) const {
    return Unicycle(v.maxSpeed, vehicleNumber(*this, v, "max_turn_rate"), reverse(v));
  }
};

}  // namespace

void registerUnicycle(PlantRegistry& r) {
  r.add(std::make_shared<UnicyclePlant>());
}

}  // namespace hb
