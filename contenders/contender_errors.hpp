// The two ways a contender can refuse a cell, told apart because suites treat them differently:
// - ParameterError: a parameter value the contender cannot run with (out of range, two that
//   contradict each other, faster than the vehicle). Always the input's error: the suite loader
//   reports `FILE:LINE: contenders[i].FIELD: reason`, the command line `--flag: reason`.
// - NotApplicable: the contender does not apply to this environment (the navigation function on
//   a map that is not a sphere world, the hybrid construction where it has traps). A suite
//   refuses it too, unless it asks to skip such cells (`inapplicable: skip`); then the report
//   lists the skip with the reason.
// Both are UsageErrors (one line, exit 2) where nothing catches them.
#pragma once

#include <string>

#include "core/errors.hpp"
#include "core/parameter_error.hpp"

namespace hb {

class NotApplicable : public UsageError {
 public:
  NotApplicable(const std::string& contender, std::string reason)
      : UsageError("contender '" + contender + "' does not apply: " + reason),
        reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

}  // namespace hb
