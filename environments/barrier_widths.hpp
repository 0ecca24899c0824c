// Per-obstacle barrier widths: how maps whose obstacles are closer than twice the barrier width
// keep a C^1 barrier Lyapunov function ( environments/README.md, "Close
// obstacles").
//
// With one width w for every obstacle, V = 1/2 |x - x_t|^2 + B(min_i d_i) has a kink along the
// bisector of two obstacles whose supports {d_i < w} meet (gap_ij < 2 w): a valley that can hold
// the vehicle without grad V vanishing. Instead each obstacle i gets
//   w_i = min(w, s gap_i),   gap_i = min_j gap_ij,   s = kWidthShare = 1/2,
// so that w_i + w_j <= gap_ij for every pair: since d_i(x) + d_j(x) >= gap_ij (triangle
// inequality between the inflated obstacles), the supports are pairwise disjoint and
// V = 1/2 |x - x_t|^2 + sum_i B_{w_i}(d_i) is C^1 (environments/barrier_clearance_field.hpp).
// Obstacles with no neighbour within 2 w keep w, so maps without close obstacles are unchanged.
// Gaps come from meetingSupportPairs' refined gaps, less a rounding allowance of 1e-9 times the
// map's coordinate scale (so they do not over-estimate the true gap); pairs are searched within
// 2.1 w (the sampling over-estimates a gap by less than two sample spacings, 0.04 w).
// Obstacles that touch or overlap another (gap <= 0) keep w: no width separates them, and the
// hybrid construction refuses such maps (experiment/env_problem.hpp, meetingSupports). Metres.
#pragma once

#include <cstddef>
#include <vector>

#include "environments/environment_spec.hpp"
#include "environments/support_pairs.hpp"

namespace hb {

inline constexpr double kWidthShare = 0.5;
// The most obstacle pairs within 2.1 w that the width computation looks at; past it the map is
// refused for the hybrid construction (a pile of obstacles, not a map with narrow passages).
inline constexpr std::size_t kMaxWidthPairs = 100000;

struct BarrierWidthPlan {
  std::vector<double> widths;            // w_i, one per obstacle of the map
  bool reduced = false;                  // whether some w_i < w
  std::vector<SupportMeeting> meetings;  // the pairs within 2.1 w, with refined gaps
  bool truncated = false;                // the search stopped at kMaxWidthPairs
};

BarrierWidthPlan barrierWidths(const EnvironmentSpec& env, double width);

}  // namespace hb
