// ObstacleField: the signed clearance of a disk-shaped vehicle from a set of 2-D obstacles (the
// map's circles, rotated boxes and simple polygons, convex or not), its gradient and the nearest
// obstacle point -- the d(x) of the paper's barrier Lyapunov function (Example 5.2, eq. (11)) and
// of the region distances d_q used by the hybrid controller. 2-D, world frame, metres.
//
// Definition. For one obstacle O with signed distance sd_O (> 0 outside, < 0 inside, |sd_O| the
// Euclidean distance to the boundary of O) and a vehicle of radius r >= 0 the clearance is
// c_O(x) = sd_O(x) - r; the field's clearance is min over obstacles of c_O(x). Where c > 0 it is
// exactly the gap between the vehicle disk and the nearest obstacle (the distance from x to O
// inflated by r); where c <= 0 the disk touches or overlaps O and -c is the penetration depth of
// the centre x into the inflated obstacle. Overlapping obstacles are not merged: inside two of
// them the value is that of the deeper one.
//
// Implementation. Geometry queries go through FCL 0.7 (see /work/shared/notes/fcl-0.7.md): circles
// are fcl::Cylinderd, boxes fcl::Boxd, polygons a BVHModel<OBBRSS> triangle mesh of the outline's
// edge walls, all built once in the constructor and kept in a DynamicAABBTree broadphase. The
// query object is a radius-0 fcl::Sphered (a point) at x, and r is subtracted in 2-D, which is
// exact (the distance between the disk B(x, r) and O is max(d(x, O) - r, 0)); a sphere of radius
// r would make FCL answer -1 with no nearest point everywhere within r of an obstacle, and on
// triangle meshes that contact path reads an uninitialised distance (FCL 0.7's
// sphereTriangleDistance with nearest points does not set it). For the same reason every
// obstacle is an extrusion over z in [kLift, kLift + 1] with kLift > 0 while the query point
// sits at z = 0: the 3-D distance is sqrt(d^2 + kLift^2), so FCL never sees contact (never
// returns -1) and its nearest point projects onto the exact 2-D nearest point; the 2-D distance
// is then recomputed as |x - p| from that point. Whether x is inside comes from explicit 2-D
// tests (point in circle, box, polygon), the depth from the nearest boundary point.
//
// Thread safety: all query functions are const and may be called from any number of threads at
// once. Each call builds its own query object and callback data on its stack; the FCL objects
// and the broadphase tree are only read after construction (tested with 4 threads, also under
// ThreadSanitizer). query() allocates no heap memory (after FCL's one-time static tables);
// queryBruteForce() goes through the public fcl::distance, which allocates twice per polygon.
// Query points must be finite.
#pragma once

#include <memory>
#include <vector>

#include "environments/environment_spec.hpp"
#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"

namespace hb {

struct ClearanceQuery {
  // Signed clearance sd(x) - r (see the header comment); +infinity when there are no obstacles.
  double distance = 0.0;
  // Nearest point on the boundary of obstacle `obstacle` (not inflated by r); x if none.
  Point2 nearest = Point2::Zero();
  // Gradient of `distance` with respect to x: the unit vector (x - nearest)/|x - nearest|
  // outside, (nearest - x)/|nearest - x| inside (so it always points out of the obstacle), the
  // boundary's outward normal when x is on the boundary; zero when there are no obstacles. Where
  // two obstacles (or two edges of one) are equally near, distance has a kink and this is the
  // gradient of one of the two sides.
  Point2 gradient = Point2::Zero();
  // Index of the nearest obstacle in the vector given to the constructor; -1 if none.
  int obstacle = -1;
};

class ObstacleField {
 public:
  // Throws std::invalid_argument for a negative or non-finite vehicle radius, a circle without a
  // positive radius, a box without positive half extents, or a polygon with fewer than three
  // distinct vertices. Polygons use their outline (`vertices`, either orientation, must be
  // simple); `convexParts` is not needed.
  //
  // broadphasePiece > 0: a box longer than two pieces enters the broadphase tree as consecutive
  // pieces of about that length (at most 4096), each pointing back to the whole box, on which
  // the narrow phase runs. A long thin box (a blocking blade across the map) has a bounding box
  // covering most of the map, so without pieces every query evaluates it; with them only queries
  // near one of its pieces do. The answers are the same minimum over the same narrow-phase
  // results (only which of two exactly equally near obstacles is named may differ).
  ObstacleField(std::vector<ObstacleSpec> obstacles, double vehicleRadius,
                double broadphasePiece = 0.0);
  // Convenience for region complements and other derived sets: one polygon obstacle per outline.
  static ObstacleField fromPolygons(const std::vector<std::vector<Point2>>& polygons,
                                    double vehicleRadius = 0.0);

  ObstacleField(ObstacleField&&) noexcept;
  ObstacleField& operator=(ObstacleField&&) noexcept;
  ObstacleField(const ObstacleField&) = delete;
  ObstacleField& operator=(const ObstacleField&) = delete;
  ~ObstacleField();

  // The clearance at x through the FCL broadphase (the production path).
  ClearanceQuery query(const Point2& x) const;
  // The clearance from the obstacles the filter includes (+inf, obstacle -1 if none).
  ClearanceQuery query(const Point2& x, const ObstacleFilter& filter) const;
  // The same query cut off at clearance `cutoff`: the broadphase prunes every obstacle whose
  // bounding box is farther than the cutoff, so far obstacles cost nothing. Where the filtered
  // clearance is below `cutoff` the answer is exactly query(x, filter)'s (same distance, point,
  // gradient and obstacle: the traversal visits the same obstacles in the same order, minus
  // pruned ones that could not have won); otherwise its distance is >= cutoff (+inf and obstacle
  // -1 when nothing was evaluated) and the rest is unspecified. A barrier that is flat beyond
  // its width needs nothing more. cutoff = +inf is query(x, filter).
  ClearanceQuery query(const Point2& x, const ObstacleFilter& filter, double cutoff) const;
  // The normalised clearance: the query of the obstacle i (among those the filter includes) with
  // the least clearance_i(x) / widths[i], its own clearance unscaled (+inf, obstacle -1 if
  // none). Through the same broadphase: an obstacle can beat the best ratio rho so far only if
  // its clearance is below rho * (rho > 0 ? largest : smallest) width, which bounds FCL's
  // pruning distance, so far obstacles are skipped as in query(). Throws std::invalid_argument
  // when widths does not hold one width per obstacle.
  ClearanceQuery queryNormalised(const Point2& x, const ObstacleWidths& widths,
                                 const ObstacleFilter& filter = {}) const;
  // The same by calling fcl::distance on every obstacle: a cross-check of the broadphase.
  ClearanceQuery queryBruteForce(const Point2& x) const;
  // The clearance from independent closed forms (circle, rotated box, polygon edges with a
  // winding-number inside test), without FCL. For tests only: it is the reference FCL is
  // checked against.
  double closedForm(const Point2& x) const;

  double vehicleRadius() const;
  int size() const;
  const std::vector<ObstacleSpec>& obstacles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hb
