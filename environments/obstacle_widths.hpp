// ObstacleWidths: one positive, finite length per obstacle (its barrier width, see
// environments/barrier_clearance_field.hpp), checked once so that the normalised queries of the
// obstacle fields need not. Metres.
#pragma once

#include <cstddef>
#include <vector>

namespace hb {

class ObstacleWidths {
 public:
  // Throws std::invalid_argument when a width is not a finite number > 0.
  explicit ObstacleWidths(std::vector<double> widths);
  double operator[](int i) const { return widths_[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(widths_.size()); }
  double smallest() const { return smallest_; }
  double largest() const { return largest_; }
  const std::vector<double>& values() const { return widths_; }

 private:
  std::vector<double> widths_;
  double smallest_ = 0.0, largest_ = 0.0;
};

}  // namespace hb
