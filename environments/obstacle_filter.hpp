// ObstacleFilter: restricts an obstacle field's query to some obstacles: include(index, context)
// says whether obstacle `index` takes part (a plain function pointer, so that filtered queries
// stay allocation-free). The hybrid controller on maps keeps every blocking wedge in one field
// and selects, per mode, which wedges count. The same for the planar and the 3-D field.
#pragma once

namespace hb {

struct ObstacleFilter {
  bool (*include)(int index, const void* context) = nullptr;  // null: every obstacle
  const void* context = nullptr;
};

}  // namespace hb
