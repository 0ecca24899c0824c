#include "bench/cli/parameter_listing.hpp"

#include <cstdio>

namespace hb {

nlohmann::json parameterJson(const ParameterSpec& p) {
  return {{"name", p.name},
          {"type", toString(p.type)},
          {"default", p.defaultText()},
          {"range", p.rangeText()},
          {"unit", p.unit},
          {"grid", p.grid},
          {"doc", p.doc}};
}

void printParameter(const ParameterSpec& p) {
  std::printf("    %-17s %-7s default %-12s %s%s%s; %s\n", p.name.c_str(), toString(p.type),
              p.defaultText().c_str(), p.rangeText().c_str(), p.unit.empty() ? "" : " ",
              p.unit.c_str(), p.doc.c_str());
}

}  // namespace hb
