// PlanarShapeTable: the planar half of ObstacleField (environments/obstacle_field.hpp): FCL
// objects for a planar map's circles, rotated boxes and simple polygons (convex or not), a
// broadphase over them, and the exact 2-D post-processing that turns FCL's unsigned 3-D distances
// into the signed planar clearance. Not used on its own: ObstacleField holds one for a planar
// map and answers through it. 2-D, world frame, metres.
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
// Thread safety: all queries are const and may be called from any number of threads at once
// (each builds its query object on its stack; FCL's objects and tree are only read after
// construction). query() allocates no heap memory; queryBruteForce() goes through the public
// fcl::distance, which allocates twice per polygon. Query points must be finite.
#pragma once

#include <memory>
#include <vector>

#include "environments/environment_spec.hpp"
#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"

namespace hb {

// The planar answer, in Point2 (ObstacleField's Clearance carries the same in Vec).
struct ClearanceQuery {
  // Signed clearance sd(x) - r (see obstacle_field.hpp); +infinity when there are no obstacles.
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

class PlanarShapeTable {
 public:
  // See ObstacleField's planar constructor for the arguments and what throws.
  PlanarShapeTable(std::vector<ObstacleSpec> obstacles, double vehicleRadius,
                   double broadphasePiece);
  PlanarShapeTable(const PlanarShapeTable&) = delete;
  PlanarShapeTable& operator=(const PlanarShapeTable&) = delete;
  ~PlanarShapeTable();

  // ObstacleField's queries, in the plane (see obstacle_field.hpp).
  ClearanceQuery query(const Point2& x, const ObstacleFilter& filter, double cutoff) const;
  ClearanceQuery queryNormalised(const Point2& x, const ObstacleWidths& widths,
                                 const ObstacleFilter& filter) const;
  ClearanceQuery queryBruteForce(const Point2& x) const;

  double vehicleRadius() const;
  int size() const;
  const std::vector<ObstacleSpec>& obstacles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hb
