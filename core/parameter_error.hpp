// ParameterError: a declared parameter (core/parameter_spec.hpp) given a value it cannot take,
// naming the parameter as the field: out of range, two values that contradict each other, a
// name that is not declared. A UsageError (one line, exit 2) where nothing catches it; the suite
// loader reports it as `FILE:LINE: contenders[i].FIELD: reason` (or `...vehicle.FIELD`), the
// command line as `--flag: reason`. fieldError turns a std::invalid_argument of the controllers'
// "FIELD: reason" convention into one.
#pragma once

#include <exception>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace hb {

class ParameterError : public UsageError {
 public:
  ParameterError(std::string field, std::string reason)
      : UsageError(field + ": " + reason), field_(std::move(field)), reason_(std::move(reason)) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_, reason_;
};

// A std::invalid_argument whose message reads "FIELD: reason" (the convention of the
// controllers' validate() functions) as a ParameterError; without a "FIELD: " prefix the whole
// message is the reason and the field is "controller".
inline ParameterError fieldError(const std::exception& e) {
  const std::string m = e.what();
  const std::size_t colon = m.find(": ");
  const bool named = colon != std::string::npos && colon > 0 &&
                     m.find_first_of(" ,.'(") > colon;  // a field name has no spaces
  std::string field = named ? m.substr(0, colon) : "controller";
  if (field.rfind("--", 0) == 0) field.erase(0, 2);
  for (char& ch : field)
    if (ch == '-') ch = '_';
  return ParameterError(field, named ? m.substr(colon + 2) : m);
}

}  // namespace hb
