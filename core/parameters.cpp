#include "core/parameters.hpp"

#include <stdexcept>
#include <utility>

#include "core/parameter_error.hpp"

namespace hb {

Parameters::Parameters(const std::vector<ParameterSpec>& specs, ParameterValues given)
    : specs_(&specs), given_(std::move(given)) {
  auto declared = [&](const std::string& name) -> const ParameterSpec* {
    for (const ParameterSpec& s : specs)
      if (s.name == name) return &s;
    return nullptr;
  };
  auto known = [&] {
    std::string k;
    for (const ParameterSpec& s : specs) k += (k.empty() ? "" : ", ") + s.name;
    return k.empty() ? std::string("none") : k;
  };
  for (const auto& [name, v] : given_.numbers()) {
    const ParameterSpec* s = declared(name);
    if (!s)
      throw ParameterError(name,
                           "not a parameter of this contender (its parameters: " + known() + ")");
    if (s->type == ParameterType::kChoice)
      throw ParameterError(name, "expects " + s->rangeText() + ", not a number");
    if (auto why = s->check(v)) throw ParameterError(name, *why);
  }
  for (const auto& [name, v] : given_.choices()) {
    const ParameterSpec* s = declared(name);
    if (!s)
      throw ParameterError(name,
                           "not a parameter of this contender (its parameters: " + known() + ")");
    if (s->type != ParameterType::kChoice)
      throw ParameterError(name, "expects a number " + s->rangeText() + " (got '" + v + "')");
    if (auto why = s->checkChoice(v)) throw ParameterError(name, *why);
  }
}

const ParameterSpec& Parameters::spec(const std::string& name) const {
  for (const ParameterSpec& s : *specs_)
    if (s.name == name) return s;
  throw std::logic_error("undeclared contender parameter '" + name + "'");
}

double Parameters::number(const std::string& name) const {
  const ParameterSpec& s = spec(name);
  const auto it = given_.numbers().find(name);
  return it != given_.numbers().end() ? it->second : s.defaultValue;
}

const std::string& Parameters::choice(const std::string& name) const {
  const ParameterSpec& s = spec(name);
  const auto it = given_.choices().find(name);
  return it != given_.choices().end() ? it->second : s.defaultChoice;
}

}  // namespace hb
