// Parameters: a contender's declared parameters together with the values a user set - what a
// contender's build reads. Reading an unset parameter gives its declared default; reading an
// undeclared name is a programming error (std::logic_error). Constructing it checks every set
// value against its declaration (ParameterError naming the field) and refuses undeclared names.
#pragma once

#include <string>
#include <vector>

#include "core/parameter_spec.hpp"
#include "core/parameter_values.hpp"

namespace hb {

class Parameters {
 public:
  Parameters(const std::vector<ParameterSpec>& specs, ParameterValues given);
  double number(const std::string& name) const;
  int integer(const std::string& name) const { return static_cast<int>(number(name)); }
  bool flag(const std::string& name) const { return number(name) != 0; }
  const std::string& choice(const std::string& name) const;
  bool given(const std::string& name) const { return given_.has(name); }
  const ParameterValues& values() const { return given_; }
  const std::vector<ParameterSpec>& specs() const { return *specs_; }

 private:
  const ParameterSpec& spec(const std::string& name) const;
  const std::vector<ParameterSpec>* specs_;
  ParameterValues given_;
};

}  // namespace hb
