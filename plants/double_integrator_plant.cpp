// The planar double integrator (core/double_integrator.hpp), realised by velocity tracking.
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
  std::vector<std::string> keys() const override {
    return {"max_accel", "realiser", "velocity_gain"};
  }
  std::vector<std::string> realisers() const override { return {"velocity_tracking"}; }
  std::vector<NoiseChannel> noiseChannels() const override { return {{"velocity", "m/s", 2, 2}}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2", "v1", "v2"}; }
  VehicleProblem check(const VehicleSpec& v) const override {
    if (auto p = PlantType::check(v)) return p;
    if (auto p = checkVehicleNumber("max_speed", v.maxSpeed, true)) return p;
    if (auto p = checkVehicleNumber("max_accel", v.maxAccel, true)) return p;
    if (auto p = checkVehicleNumber("velocity_gain", v.velocityGain, false)) return p;
    return std::nullopt;
  }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int /*dimension*/) const override {
    return std::make_shared<DoubleIntegrator>(v.maxAccel, v.maxSpeed);
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec& v) const override {
    const DoubleIntegrator d(v.maxAccel, v.maxSpeed);
    return std::make_shared<VelocityTrackingRealiser>(v.velocityGain, d.maxSpeed());
  }
};

}  // namespace

void registerDoubleIntegrator(PlantRegistry& r) {
  r.add(std::make_shared<DoubleIntegratorPlant>());
}

}  // namespace hb
