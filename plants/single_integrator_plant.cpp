// The single integrator x' = sat(u) of the paper's examples (core/single_integrator.hpp): the
// contender drives it directly.
#include "core/single_integrator.hpp"
#include "plants/builtin_plants.hpp"
#include "plants/direct_realiser.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

class SingleIntegratorPlant final : public PlantType {
 public:
  std::string name() const override { return "single_integrator"; }
  std::string summary() const override {
    return "x' = u in the plane or in space, |u| <= max_speed (radial saturation)";
  }
  std::vector<int> dimensions() const override { return {2, 3}; }
  bool readsRealiser() const override { return false; }
  std::vector<std::string> realisers() const override { return {"direct"}; }
  std::vector<std::string> stateNames() const override { return {"x1", "x2"}; }
  std::shared_ptr<const Plant> plant(const VehicleSpec& v, int dimension) const override {
    return std::make_shared<SingleIntegrator>(dimension, v.maxSpeed);
  }
  std::shared_ptr<const Realiser> realiser(const VehicleSpec&) const override {
    return std::make_shared<DirectRealiser>();
  }
};

}  // namespace

void registerSingleIntegrator(PlantRegistry& r) {
  r.add(std::make_shared<SingleIntegratorPlant>());
}

}  // namespace hb
