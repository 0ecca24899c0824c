#include "environments/obstacle_widths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hb {

ObstacleWidths::ObstacleWidths(std::vector<double> widths) : widths_(std::move(widths)) {
  smallest_ = std::numeric_limits<double>::infinity();
  for (const double w : widths_) {
    if (!(w > 0) || !std::isfinite(w))
      throw std::invalid_argument("ObstacleWidths: every width must be a finite number > 0");
    smallest_ = std::min(smallest_, w);
    largest_ = std::max(largest_, w);
  }
}

}  // namespace hb
