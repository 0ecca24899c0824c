// The planar double integrator (core/double_integrator.hpp), realised by velocity tracking.
#include <cstdio>

#include "core/double_integrator.hpp"
#include "plants/builtin_plants.hpp"
#include "plants/plant_registry.hpp"
#include "plants/velocity_tracking_realiser.hpp"

namespace hb {
namespace {

class DoubleIntegratorPlant final : public PlantType {
 public:
  std::string name() const override { return "double_integrator"; }
  std::string summary() const override {
    return "p'' = a in the plane, |a| <= max_accel, optional |v| <= max_speed";
  }
  const std::vector<ParameterSpec>& parameters() const override {
    static const std::vector<ParameterSpec> p = {
        atLeast(realParameter("max_accel", "m/s^2", 0.0, "|a| bound; 0 = unbounded"), 0),
        above(realParameter("velocity_gain", "1/s", 5.0, "velocity tracking: k_v"), 0)};
    return p;
  }
  std::string describe(const VehicleSpec& v) const override {
    const double a = vehicleNumber(*this, v, "max_accel");
    char buf[64];
    std::snprintf(buf, sizeof buf, "max_accel %.6g m/s^2", a);
    return ", " + (a > 0 ? std::string(buf) : std::string("acceleration unbounded"));
  }
  std::vector<std::string> realisers() const override { return {"velocity_tracking"}; }
  std::vector<NoiseChannel> noiseChannels() const override { return {{"velocity", "m/s", 2, 2}}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2", "v1", "v2"}; }
  VehicleProblem check(const VehicleSpec& v) const override {
    if (auto p = PlantType::check(v)) return p;
    if (auto p = checkVehicleNumber("max_speed", v.maxSpeed, true)) return p;
    if (auto p = checkVehicleNumber("max_accel", vehicleNumber(*this, v, "max_accel"), true))
      return p;
    if (auto p =
            checkVehicleNumber("velocity_gain", vehicleNumber(*this, v, "velocity_gain"), false))
      return p;
    return std::nullopt;
  }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int /*dimension*/) const override {
    return std::make_shared<DoubleIntegrator>(vehicleNumber(*this, v, "max_accel"), v.maxSpeed);
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec& v) const override {
    const DoubleIntegrator d(vehicleNumber(*this, v, "max_accel"), v.maxSpeed);
    return std::make_shared<VelocityTrackingRealiser>(vehicleNumber(*this, v, "velocity_gain"),
                                                      d.maxSpeed());
  }
};

}  // namespace

void registerDoubleIntegrator(PlantRegistry& r) {
  r.add(std::make_shared<DoubleIntegratorPlant>());
}

}  // namespace hb
