// `hybridbench plants [--json]`: every registered plant with its summary, workspace dimensions,
// realisers (the first is the default), noise channels and its own `vehicle:` settings (type,
// default, range, unit, doc), read from the plant registry.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/cli/commands.hpp"
#include "bench/cli/parameter_listing.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

nlohmann::json plantJson(const PlantType& t) {
  nlohmann::json settings = nlohmann::json::array();
  for (const ParameterSpec& p : t.parameters()) settings.push_back(parameterJson(p));
  nlohmann::json channels = nlohmann::json::array();
  for (const NoiseChannel& c : t.noiseChannels())
    channels.push_back({{"name", c.name}, {"unit", c.unit}, {"components", c.count}});
  return {{"name", t.name()},        {"summary", t.summary()},     {"dimensions", t.dimensions()},
          {"state", t.stateNames()}, {"realisers", t.realisers()}, {"noise_channels", channels},
          {"settings", settings}};
}

void printPlant(const PlantType& t) {
  std::string realisers;
  for (const std::string& r : t.realisers()) realisers += (realisers.empty() ? "" : ", ") + r;
  std::printf("%s\n  %s\n  realisers: %s\n", t.name().c_str(), t.summary().c_str(),
              realisers.c_str());
  for (const ParameterSpec& p : t.parameters()) printParameter(p);
}

}  // namespace

Command addPlants(CLI::App& app) {
  auto* cmd = app.add_subcommand("plants", "List the registered plants and their settings");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "As JSON");
  return [json] {
    inputsValidated();
    const PlantRegistry& r = PlantRegistry::global();
    if (*json) {
      nlohmann::json j = nlohmann::json::array();
      for (const std::string& n : r.names()) j.push_back(plantJson(*r.find(n)));
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    for (const std::string& n : r.names()) printPlant(*r.find(n));
    return 0;
  };
}

}  // namespace hb
