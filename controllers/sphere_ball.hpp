// SphereBall: a ball B(center, radius) in R^n (n = center.size()): a sphere world's workspace
// or obstacle (controllers/navigation_function.hpp), an obstacle the avoidance hybrid goes round
// (controllers/avoidance_hybrid_controller.hpp). Metres, world frame; whoever builds it says
// whether the radius is grown or shrunk by the vehicle's.
#pragma once

#include "core/vec.hpp"

namespace hb {

struct SphereBall {
  Vec center;
  double radius = 0.0;
};

}  // namespace hb
