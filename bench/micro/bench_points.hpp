// The measurement point the planar controller benchmarks evaluate at: 5 cm off the first saddle
// of the map's single-barrier V, along its unstable direction, inside the barrier support (the
// expensive case of the barrier and of the hybrid, whose blade through that saddle is active).
// It is read from the map's fields, not from a Problem's attacked saddles: those are each
// contender's own (experiment/own_saddles.hpp), and their order and orientation would move the
// point, and so the cost measured, whenever the attack set changes. Metres, world frame.
#pragma once

#include <stdexcept>

#include "construction/map_fields.hpp"

namespace hb::bench {

inline Vec nearFirstSaddle(const MapFields& f, double offset = 0.05) {
  for (const CriticalPoint& c : f.singleBarrierCritical) {
    if (c.kind != CriticalKind::kSaddle) continue;
    const Eigen::Vector2d y = c.position + offset * c.unstableDirection;
    return Vec(y);
  }
  throw std::invalid_argument("nearFirstSaddle: the map's V has no saddle");
}

}  // namespace hb::bench
