// `hybridbench plants [--json]`: every registered plant with its summary, workspace dimensions,
// realisers (the first is the default), noise channels and its own `vehicle:` settings (type,
// default, range, unit, doc), read from the plant registry.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/cli/commands.hpp"
#include "plants/plant_registry.hpp"

namespace hb {
namespace {

nlohmann::json plantJson(const PlantType& t) {
  nlohmann::json settings = nlohmann::json::array();
  for (const ParameterSpec& p : t.parameters())
    settings.push_back({{"name", p.name},
                        {"type", toString(p.type)},
                        {"default", p.defaultText()},
                        {"range", p.rangeText()},
                        {"unit", p.unit},
                        {"doc", p.doc}});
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
  for (const ParameterSpec& p : t.parameters())
    std::printf("    %-17s %-7s default %-12s %s%s%s; %s\n", p.name.c_str(), toString(p.type),
                p.defaultText().c_str(), p.rangeText().c_str(), p.unit.empty() ? "" : " ",
                p.unit.c_str(), p.doc.c_str());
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
