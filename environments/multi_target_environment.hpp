// MultiTargetEnvironment: a disconnected target set A = {A_1, ..., A_m} in R^n with no
// obstacles (Examples 2.4 and 5.1 of the paper), and an axis-aligned region of interest used to
// draw sets and to compute robustness margins. Coordinates in the plant's state units.
#pragma once

#include <string>
#include <vector>

#include "core/vec.hpp"

namespace hb {

struct Box {
  Vec lo, hi;
  bool contains(const Vec& x) const {
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
  }
};

struct MultiTargetEnvironment {
  std::string name;
  std::vector<Vec> targets;
  Box region;
};

// Example 5.1: A_1 = (-1, 0), A_2 = (1, 0); region [-3, 3] x [-3, 3].
MultiTargetEnvironment example51();

}  // namespace hb
