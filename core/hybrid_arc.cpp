#include "core/hybrid_arc.hpp"

namespace hb {

std::vector<double> HybridArc::flowLengths(double finalTime) const {
  std::vector<double> lengths;
  lengths.reserve(jumpTimes_.size() + 1);
  double start = 0.0;
  for (double tj : jumpTimes_) {
    lengths.push_back(tj - start);
    start = tj;
  }
  lengths.push_back(finalTime - start);
  return lengths;
}

}  // namespace hb
