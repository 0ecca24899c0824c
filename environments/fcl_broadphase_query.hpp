// FclBroadphaseQuery: the one broadphase traversal of ObstacleField's shape tables, planar
// (environments/planar_shape_table.hpp) and 3-D (spatial_shape_table.hpp): a nearest-obstacle query
// over FCL's DynamicAABBTree with an obstacle filter, a cutoff and the width-normalised ranking,
// and the allocation-free mesh distance both use. What differs by dimension comes in `Traits`:
//   Traits::Point, Traits::Entry (an obstacle: .index), Traits::Candidate (.signedDistance,
//   .obstacle), Traits::evaluate(entry, probe, x) (the narrow phase and its signed
//   post-processing), Traits::pruneBound(best) (the FCL distance an obstacle needs to beat a
//   signed distance: the planar field lifts its obstacles off the query plane) and
//   Traits::kLowerIndexWinsTies (the 3-D field names the lower index among equally near
//   obstacles; the planar one the first visited, as its committed results were made).
// Internal to hb_environments (FCL types): not a public header. Metres.
#pragma once

#include <algorithm>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"

namespace hb::fcl_query {

// Mesh-vs-point distance by FCL's own traversal (the one fcl::distance runs for a
// BVHModel<OBBRSS> and a sphere), set up directly because fcl::distance fits the probe's
// bounding volume with a generic fitter that allocates two std::vectors per call.
void meshDistance(const fcl::CollisionObjectd& mesh, const fcl::CollisionObjectd& probe,
                  const fcl::DistanceRequestd& request, fcl::DistanceResultd& result);

template <class Traits>
class BroadphaseQuery {
 public:
  using Point = typename Traits::Point;
  using Entry = typename Traits::Entry;
  using Candidate = typename Traits::Candidate;

  BroadphaseQuery(const Point& x, const fcl::CollisionObjectd& probe, const ObstacleFilter& filter)
      : x_(&x), probe_(&probe), filter_(filter) {}

  // Nothing farther than `cutoff` (a signed distance, the vehicle radius included) is looked
  // for: the traversal's pruning bound starts there. +inf: the unbounded query.
  void setCutoff(double cutoff) { cutoff_ = cutoff; }
  // Rank by (sd - radius) / widths[i] instead of sd.
  void setNormalised(const ObstacleWidths& widths, double radius) {
    widths_ = &widths;
    radius_ = radius;
  }

  // The cutoff only lowers the pruning bound, from the root on: FCL's DFS visits the children
  // of a node nearer-first whatever the bound, so the obstacles still evaluated come in the
  // same order, and the first of the nearest ones (which wins ties) is among them whenever it is
  // nearer than the cutoff. The tree's own distanceRecurse is called because the manager's
  // distance() always starts from an unbounded search.
  const Candidate& run(const fcl::DynamicAABBTreeCollisionManagerd& tree,
                       fcl::CollisionObjectd* probe) {
    if (tree.size() == 0) return best_;
    if (!(cutoff_ < kInf)) {
      tree.distance(probe, this, callback);
      return best_;
    }
    double minDistance = Traits::pruneBound(cutoff_);
    fcl::detail::dynamic_AABB_tree::distanceRecurse<double>(tree.getTree().getRoot(), probe, this,
                                                            callback, minDistance);
    return best_;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  static bool callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                       double& minDistance) {
    auto& q = *static_cast<BroadphaseQuery*>(data);
    const fcl::CollisionObjectd* obstacle = o1 == q.probe_ ? o2 : o1;
    const auto& entry = *static_cast<const Entry*>(obstacle->getUserData());
    const bool included = !q.filter_.include || q.filter_.include(entry.index, q.filter_.context);
    // Pieces of one long obstacle come in runs: a second evaluation could not change best.
    if (included && entry.index != q.lastEvaluated_) {
      q.lastEvaluated_ = entry.index;
      q.offer(Traits::evaluate(entry, *q.probe_, *q.x_));
    }
    minDistance = Traits::pruneBound(std::min(q.pruneDistance(), q.cutoff_));
    return false;  // never stop early: another obstacle may still be nearer
  }

  bool beats(double value, double best, int index) const {
    if (value < best) return true;
    return Traits::kLowerIndexWinsTies && value == best && index < best_.obstacle;
  }

  // Whether candidate c beats the best so far, updating it if so.
  void offer(const Candidate& c) {
    if (!widths_) {
      if (beats(c.signedDistance, best_.signedDistance, c.obstacle)) best_ = c;
      return;
    }
    const double ratio = (c.signedDistance - radius_) / (*widths_)[c.obstacle];
    if (beats(ratio, bestRatio_, c.obstacle)) {
      best_ = c;
      bestRatio_ = ratio;
    }
  }

  // The signed distance sd an obstacle needs to beat the best so far: sd itself, or for a ratio
  // rho, sd - r < rho w_i for some width w_i, i.e. below r + rho times the largest width
  // (rho > 0) or the smallest (rho <= 0).
  double pruneDistance() const {
    if (!widths_) return best_.signedDistance;
    if (bestRatio_ == kInf) return kInf;
    return radius_ + bestRatio_ * (bestRatio_ > 0 ? widths_->largest() : widths_->smallest());
  }

  const Point* x_;
  const fcl::CollisionObjectd* probe_;
  ObstacleFilter filter_;
  Candidate best_;
  double cutoff_ = kInf;
  int lastEvaluated_ = -1;
  const ObstacleWidths* widths_ = nullptr;
  double radius_ = 0.0;
  double bestRatio_ = kInf;
};

}  // namespace hb::fcl_query
