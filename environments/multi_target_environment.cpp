#include "environments/multi_target_environment.hpp"

namespace hb {

MultiTargetEnvironment example51() {
  auto v2 = [](double a, double b) {
    Vec v(2);
    v << a, b;
    return v;
  };
  return MultiTargetEnvironment{"example_5.1", {v2(-1, 0), v2(1, 0)}, Box{v2(-3, -3), v2(3, 3)}};
}

}  // namespace hb
