#include "core/parameter_spec.hpp"

#include <cmath>
#include <utility>

#include "core/errors.hpp"

namespace hb {

const char* toString(ParameterType t) {
  switch (t) {
    case ParameterType::kReal:
      return "real";
    case ParameterType::kInteger:
      return "integer";
    case ParameterType::kBool:
      return "bool";
    case ParameterType::kChoice:
      return "choice";
  }
  return "real";
}

std::string ParameterSpec::rangeText() const {
  if (type == ParameterType::kBool) return "true or false";
  if (type == ParameterType::kChoice) {
    std::string s = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
  std::string s;
  if (hasLo && hasHi)
    s = std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
        (hiOpen ? ")" : "]");
  else if (hasLo)
    s = (loOpen ? "> " : ">= ") + formatNumber(lo);
  else if (hasHi)
    s = (hiOpen ? "< " : "<= ") + formatNumber(hi);
  else
    s = "any finite number";
  if (type == ParameterType::kInteger) s += " (an integer)";
  return s;
}

std::string ParameterSpec::defaultText() const {
  if (!defaultNote.empty()) return defaultNote;
  if (type == ParameterType::kChoice) return defaultChoice;
  if (type == ParameterType::kBool) return defaultValue != 0 ? "true" : "false";
  return formatNumber(defaultValue);
}

std::optional<std::string> ParameterSpec::check(double v) const {
  const std::string got = " (got " + formatNumber(v) + ")";
  if (!std::isfinite(v)) return "must be a finite number" + got;
  const bool low = loOpen ? !(v > lo) : !(v >= lo);
  const bool high = hiOpen ? !(v < hi) : !(v <= hi);
  if (type == ParameterType::kInteger && v != std::floor(v))
    return "must be an integer " + rangeText() + got;
  if (low || high) return "must be " + rangeText() + got;
  return std::nullopt;
}

std::optional<std::string> ParameterSpec::checkChoice(const std::string& v) const {
  for (const std::string& c : choices)
    if (c == v) return std::nullopt;
  return "unknown value '" + v + "' (" + rangeText() + ")";
}

ParameterSpec realParameter(std::string name, std::string unit, double defaultValue,
                            std::string doc) {
  ParameterSpec p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.defaultValue = defaultValue;
  p.doc = std::move(doc);
  return p;
}

ParameterSpec integerParameter(std::string name, double defaultValue, std::string doc) {
  ParameterSpec p = realParameter(std::move(name), "", defaultValue, std::move(doc));
  p.type = ParameterType::kInteger;
  return p;
}

ParameterSpec boolParameter(std::string name, bool defaultValue, std::string doc) {
  ParameterSpec p = realParameter(std::move(name), "", defaultValue ? 1.0 : 0.0, std::move(doc));
  p.type = ParameterType::kBool;
  return p;
}

ParameterSpec choiceParameter(std::string name, std::vector<std::string> choices,
                              std::string defaultChoice, std::string doc) {
  ParameterSpec p = realParameter(std::move(name), "", 0.0, std::move(doc));
  p.type = ParameterType::kChoice;
  p.choices = std::move(choices);
  p.defaultChoice = std::move(defaultChoice);
  return p;
}

ParameterSpec above(ParameterSpec p, double lo) {
  p.lo = lo;
  p.loOpen = true;
  return p;
}
ParameterSpec atLeast(ParameterSpec p, double lo) {
  p.lo = lo;
  p.loOpen = false;
  return p;
}
ParameterSpec below(ParameterSpec p, double hi) {
  p.hi = hi;
  p.hiOpen = true;
  return p;
}
ParameterSpec atMost(ParameterSpec p, double hi) {
  p.hi = hi;
  p.hiOpen = false;
  return p;
}

}  // namespace hb
