// The registration of every shipped contender: adding one is its file plus one line here.
#include "contenders/builtin_contenders.hpp"

namespace hb {

void registerBuiltinContenders(ContenderRegistry& r) {
  r.add(hybridContender());
  r.add(switchingContender());
  r.add(singleBarrierContender());
  r.add(cbfQpContender());
  r.add(navigationFunctionContender());
  r.add(potentialFieldContender());
  r.add(avoidanceHybridContender());
  registerOmplContenders(r);
  registerOmplControlContenders(r);
}

}  // namespace hb
