#include "contenders/contender_applicability.hpp"

#include "contenders/contender_registry.hpp"

namespace hb {

std::vector<std::pair<std::string, std::string>> contenderApplicability(
    const EnvironmentSpec& env, const MapFields& fields, const std::string& hybridReason) {
  ContenderContext ctx;
  ctx.map = &env;
  ctx.fields = &fields;
  ctx.vehicle = env.vehicle;
  std::vector<std::pair<std::string, std::string>> out;
  bool planners = false;
  for (const auto& t : ContenderRegistry::global().all()) {
    if (t->family() == "ompl") {
      if (planners) continue;
      planners = true;
      out.push_back({"ompl:<planner>", t->applies(ctx).value_or("")});
    } else if (t->name() == "hybrid") {
      out.push_back({"hybrid", hybridReason});
    } else {
      out.push_back({t->name(), t->applies(ctx).value_or("")});
    }
  }
  return out;
}

}  // namespace hb
