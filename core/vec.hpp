// Vector types of the simulator core.
//
// States, measurements and noise are column vectors of run-time dimension n <= kMaxStateDim,
// stored inline (Eigen's fixed maximum size), so the simulation loop never touches the heap
// whatever n is. Units are those of the plant; the core attaches no meaning to coordinates.
#pragma once

#include <Eigen/Core>

namespace hb {

inline constexpr int kMaxStateDim = 8;

using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;

inline bool allFinite(const Vec& v) {
  return v.allFinite();
}

}  // namespace hb
