// ParameterSpec: one parameter a contender declares - its name (the suite key, and the field an
// error names), type, default, allowed range, unit and a one-line doc. The registry's
// declarations are the only place a contender's parameters are described: `hybridbench
// contenders`, `--help`, the suite loader and every error message read them.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hb {

enum class ParameterType { kReal, kInteger, kBool, kChoice };

struct ParameterSpec {
  std::string name;  // suite key: lower case, '_' between words
  ParameterType type = ParameterType::kReal;
  std::string unit;                  // "m", "1/s", "" for dimensionless
  std::string doc;                   // one line
  double defaultValue = 0.0;         // real, integer, bool (0 or 1)
  std::string defaultChoice;         // choice
  std::vector<std::string> choices;  // choice
  std::string defaultNote;  // when the default is not a constant ("the map's controller.mu")
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;  // (lo, ...) rather than [lo, ...
  bool grid = false;                    // a suite may give a list; each value makes one contender
  // Suites must set it, with this reason (e.g. a planner's iteration budget: a plan cut by the
  // wall clock depends on the machine's load).
  std::string requiredInSuites;

  // "> 0", "in (0, 1)", ">= 1 (an integer)", "true or false", "one of length, clearance".
  std::string rangeText() const;
  // The default as text: "2", "length", "the map's controller.mu, else 2".
  std::string defaultText() const;
  // Why v is not allowed ("must be > 0 (got -1)"), or nullopt. Not for choices.
  std::optional<std::string> check(double v) const;
  // For a choice: why `v` is not one of the choices, or nullopt.
  std::optional<std::string> checkChoice(const std::string& v) const;
};

// "real", "integer", "bool", "choice".
const char* toString(ParameterType t);

// Builders for the declarations (chainable, so a contender's table reads as one block).
ParameterSpec realParameter(std::string name, std::string unit, double defaultValue,
                            std::string doc);
ParameterSpec integerParameter(std::string name, double defaultValue, std::string doc);
ParameterSpec boolParameter(std::string name, bool defaultValue, std::string doc);
ParameterSpec choiceParameter(std::string name, std::vector<std::string> choices,
                              std::string defaultChoice, std::string doc);
// The range: above(0) is > 0, atLeast(0) is >= 0, below / atMost the upper end.
ParameterSpec above(ParameterSpec p, double lo);
ParameterSpec atLeast(ParameterSpec p, double lo);
ParameterSpec below(ParameterSpec p, double hi);
ParameterSpec atMost(ParameterSpec p, double hi);

}  // namespace hb
