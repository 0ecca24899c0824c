// ParameterValues: the parameters a user set for one contender (suite entry or command line),
// by name; numbers (reals, integers, bools as 0/1) and choices. Unset parameters take the
// declaration's default when a Parameters view reads them. Ordered by name, so that equal sets
// compare and print identically.
#pragma once

#include <map>
#include <string>

namespace hb {

class ParameterValues {
 public:
  void set(const std::string& name, double v) { numbers_[name] = v; }
  void setChoice(const std::string& name, const std::string& v) { choices_[name] = v; }
  bool has(const std::string& name) const {
    return numbers_.count(name) > 0 || choices_.count(name) > 0;
  }
  const std::map<std::string, double>& numbers() const { return numbers_; }
  const std::map<std::string, std::string>& choices() const { return choices_; }
  bool empty() const { return numbers_.empty() && choices_.empty(); }

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

}  // namespace hb
