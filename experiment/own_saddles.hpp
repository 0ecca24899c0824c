// ownSaddles: the decision boundaries of a pure feedback on a map, found in its own closed loop -
// the saddles of its field y' = u(y) in the free space (analysis/equilibria.hpp, and
// analysis/equilibria_nd.hpp on 3-D maps), each with its stable manifold. Theorem 2.6 holds a
// pure feedback at its own saddle by arbitrarily small noise; an adversary aimed at another
// contender's saddle (the map's single-barrier V's, say) attacks a point this contender may
// never approach. A CBF-QP filter's saddle lies on an obstacle's boundary, a potential field's
// where attraction and repulsion cancel, a navigation function's behind each obstacle: each is
// found here, in the same way.
//
// On a planar map each boundary is the saddle's stable manifold, traced by the backward flow
// (analysis/stable_manifold_curve.hpp) as a PolylineBoundary whose normal at the saddle points
// along the unstable eigenvector: the side of a state, and the direction across which the
// separatrix adversary flips the measurement. Where the trace is too short to be a curve, the
// tangent line at the saddle stands in. A saddle closer than kStartClearance to an obstacle (a
// CBF-QP's lies on it) has its start set placed at the manifold point nearest to it that is that
// clear, on either branch.
// Equilibria where u has a kink (kNonsmooth) are not classified and not attacked. Metres, the
// map's world frame.
#pragma once

#include <vector>

#include "core/closed_loop.hpp"
#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "experiment/problem.hpp"

namespace hb {

// The clearance (m) a saddle's start set keeps from the obstacles: position noise of the eps
// grids' lower half (<= 0.05 m) cannot place the measurement inside an obstacle from there.
inline constexpr double kStartClearance = 0.05;

// The search's seeds: a grid coarser than the map's critical-point search (60 x 60 and 200
// random seeds) plus one seed at each `hint` - the map's single-barrier critical points, near
// which the other feedbacks' saddles lie (behind the same obstacles). A contender's field costs
// up to 100 times the barrier's to evaluate (a CBF-QP on polygons); this search finds the same
// saddles as the fine one on every shipped planar map (tests/test_own_boundaries.cpp).
// setCriticalSearchSeeds (construction/map_fields.hpp) overrides both counts.
inline constexpr int kOwnSaddleGrid = 32;
inline constexpr int kOwnSaddleRandomSeeds = 100;

// 3-D maps (analysis/equilibria_nd.hpp): a coarser grid, and around each hint a cloud of 3^3
// seeds kOwnSaddleHintCloud (m) apart, where the feedbacks' saddles lie behind the obstacles the
// V saddles sit behind.
inline constexpr int kOwnSaddleGridNd = 8;
inline constexpr int kOwnSaddleRandomSeedsNd = 50;
inline constexpr double kOwnSaddleHintCloud = 0.2;

// The saddles of `field` (a Controller of the map's dimension, in mode 0) inside the map's bounds
// where the clearance from `obstacles` is positive, in the order the equilibrium search sorts
// them (by kind, then coordinates). `grid` and `randomSeeds` as EquilibriumOptions' (0: the
// defaults above). On a 3-D map (ownSaddlesNd) a saddle's boundary is the hyperplane across its
// stable subspace with `unstable` the orthonormal basis of the directions across it (the
// separatrix adversary's; the stable manifold of a ball's saddle is a curve, and both directions
// across it are attacked) and `stable` the stable subspace's first direction; a saddle next to
// an obstacle gets `startAt` on its stable curve, where that curve is 1-D.
std::vector<Problem::SaddleBoundary> ownSaddles(const Controller& field, const EnvironmentSpec& map,
                                                const DistanceField& obstacles,
                                                const std::vector<Vec>& hints = {}, int grid = 0,
                                                int randomSeeds = 0);
std::vector<Problem::SaddleBoundary> ownSaddlesNd(const Controller& field,
                                                  const EnvironmentSpec& map,
                                                  const DistanceField& obstacles,
                                                  const std::vector<Vec>& hints = {}, int grid = 0,
                                                  int randomSeeds = 0);

}  // namespace hb
