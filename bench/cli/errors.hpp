// UsageError: bad input from the command line or a file, reported as one line and exit code 2.
// The message names the option (or file and field) and the reason; nothing is written.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hb {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline std::string formatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

inline void requireFinite(const std::string& option, double v) {
  if (!std::isfinite(v))
    throw UsageError(option + ": must be a finite number (got " + formatNumber(v) + ")");
}
inline void requirePositive(const std::string& option, double v) {
  requireFinite(option, v);
  if (v <= 0) throw UsageError(option + ": must be > 0 (got " + formatNumber(v) + ")");
}
inline void requireNonNegative(const std::string& option, double v) {
  requireFinite(option, v);
  if (v < 0) throw UsageError(option + ": must be >= 0 (got " + formatNumber(v) + ")");
}

}  // namespace hb
