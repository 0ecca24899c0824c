#include "bench/cli/contenders_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/cli/parameter_listing.hpp"
#include "contenders/contender_registry.hpp"

namespace hb {
namespace {

nlohmann::json contenderJson(const ContenderType& t) {
  nlohmann::json params = nlohmann::json::array();
  for (const ParameterSpec& p : t.parameters()) params.push_back(parameterJson(p));
  nlohmann::json j = {{"name", t.name()},
                      {"family", t.family()},
                      {"summary", t.summary()},
                      {"source", t.source()},
                      {"parameters", params}};
  if (const std::string why = t.irreproducible(); !why.empty()) j["irreproducible"] = why;
  return j;
}

void printContender(const ContenderType& t) {
  std::printf("%s  [%s]\n  %s\n  source: %s\n", t.name().c_str(), t.family().c_str(),
              t.summary().c_str(), t.source().c_str());
  for (const ParameterSpec& p : t.parameters()) printParameter(p);
}

}  // namespace

Command addContenders(CLI::App& app) {
  auto* cmd = app.add_subcommand("contenders", "List the registered contenders and parameters");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "As JSON");
  return [json] {
    inputsValidated();
    const auto& all = ContenderRegistry::global().all();
    if (*json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& t : all) j.push_back(contenderJson(*t));
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    for (const auto& t : all) printContender(*t);
    return 0;
  };
}

std::string contendersHelp() {
  std::string s =
      "Contenders (--controller NAME; parameters by their flags or --param NAME=VALUE;"
      " `hybridbench contenders` for ranges and defaults):";
  for (const auto& t : ContenderRegistry::global().all()) {
    if (t->family() == "ompl" && t->name() != "ompl:RRTConnect") continue;
    s += "\n  " + (t->family() == "ompl" ? std::string("ompl:<planner>") : t->name()) + ":";
    std::string names;
    for (const ParameterSpec& p : t->parameters()) names += " " + p.name;
    s += names.empty() ? " (no parameters)" : names;
  }
  return s;
}

}  // namespace hb
