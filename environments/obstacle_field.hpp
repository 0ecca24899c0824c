// ObstacleField: the signed clearance of the vehicle (a disk in the plane, a ball in space, of
// radius r >= 0) from a map's obstacles, its gradient and the nearest obstacle point, by FCL, in
// the map's dimension: the d(x) of the paper's barrier Lyapunov function (Example 5.2, eq. (11))
// and of the region distances d_q of the hybrid controller, in R^2 or R^3. World frame, metres.
//
// Definition. For one obstacle O with signed distance sd_O (> 0 outside, < 0 inside, |sd_O| the
// Euclidean distance to the boundary of O) the clearance is c_O(x) = sd_O(x) - r; the field's
// clearance is min over obstacles of c_O(x). Where c > 0 it is exactly the gap between the vehicle
// and the nearest obstacle; where c <= 0 the vehicle touches or overlaps O and -c is the
// penetration depth of the centre x into the inflated obstacle. Overlapping obstacles are not
// merged: inside two of them the value is that of the deeper one.
//
// One class for both dimensions, as DistanceField and Vec are: the dimension is the shape table
// it was built from. What is genuinely per dimension -- which shapes exist and how FCL's
// unsigned distances become signed ones -- sits in the table behind it: PlanarShapeTable
// (circles, boxes, polygons; FCL on extrusions, environments/planar_shape_table.hpp) or
// SpatialShapeTable (spheres, boxes, cylinders, capsules, meshes; environments/
// spatial_shape_table.hpp). Both run the one broadphase traversal of
// environments/fcl_broadphase_query.hpp, so filters, cutoffs and the width-normalised ranking
// mean the same in both. Ties between equally near obstacles: the planar table names the first
// visited (as its committed results were made), the spatial one the lower index.
//
// The planar*() queries are the planar table's own answers, in Point2, without the Vec
// conversion: for the planar-only parts of the hybrid (its blades, traps and support pairs, and
// its controller's per-step region queries), whose loops query millions of points. They throw
// std::logic_error on a 3-D field.
//
// Thread safety: all queries are const and may be called from any number of threads at once;
// copies share the (immutable) table. Queries allocate no heap memory, except the brute-force
// cross-check. Query points must be finite and of size dimension().
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"
#include "environments/planar_shape_table.hpp"

namespace hb {

class SpatialShapeTable;

class ObstacleField final : public DistanceField {
 public:
  static constexpr double kNoCutoff = std::numeric_limits<double>::infinity();

  // A planar field. Throws std::invalid_argument for a negative or non-finite vehicle radius, a
  // circle without a positive radius, a box without positive half extents, or a polygon with
  // fewer than three distinct vertices. Polygons use their outline (`vertices`, either
  // orientation, must be simple); `convexParts` is not needed.
  //
  // broadphasePiece > 0: a box longer than two pieces enters the broadphase tree as consecutive
  // pieces of about that length (at most 4096), each pointing back to the whole box, on which
  // the narrow phase runs. A long thin box (a blocking blade across the map) has a bounding box
  // covering most of the map, so without pieces every query evaluates it; with them only queries
  // near one of its pieces do. The answers are the same minimum over the same narrow-phase
  // results (only which of two exactly equally near obstacles is named may differ).
  ObstacleField(std::vector<ObstacleSpec> obstacles, double vehicleRadius,
                double broadphasePiece = 0.0);
  // A 3-D field. Throws std::invalid_argument for a negative vehicle radius or an obstacle
  // without its data (a mesh without triangles, a non-positive size, a zero quaternion).
  ObstacleField(std::vector<SolidSpec> obstacles, double vehicleRadius);
  // The field of every obstacle of a map, in the map's dimension, for its vehicle radius.
  explicit ObstacleField(const EnvironmentSpec& env);
  // Convenience for region complements and other derived sets: one polygon obstacle per outline.
  static ObstacleField fromPolygons(const std::vector<std::vector<Point2>>& polygons,
                                    double vehicleRadius = 0.0);

  int dimension() const override { return planar_ ? 2 : 3; }
  // The clearance at x through the FCL broadphase (the production path).
  Clearance clearance(const Vec& x) const override { return query(x); }
  Clearance clearanceBelow(const Vec& x, double cutoff) const override {
    return query(x, ObstacleFilter{}, cutoff);
  }
  // The clearance from the obstacles the filter includes (+inf, obstacle -1 if none), cut off at
  // `cutoff`: the broadphase prunes every obstacle whose bounding box is farther than the
  // cutoff, so far obstacles cost nothing. Where the filtered clearance is below `cutoff` the
  // answer is exactly the uncut one (same distance, point, gradient and obstacle: the traversal
  // visits the same obstacles in the same order, minus pruned ones that could not have won);
  // otherwise its distance is >= cutoff (+inf and obstacle -1 when nothing was evaluated) and
  // the rest is unspecified. A barrier that is flat beyond its width needs nothing more.
  Clearance query(const Vec& x, const ObstacleFilter& filter = {}, double cutoff = kNoCutoff) const;
  // The normalised clearance: the query of the obstacle i (among those the filter includes) with
  // the least clearance_i(x) / widths[i], its own clearance unscaled (+inf, obstacle -1 if
  // none). Through the same broadphase: an obstacle can beat the best ratio rho so far only if
  // its clearance is below rho * (rho > 0 ? largest : smallest) width, which bounds FCL's
  // pruning distance, so far obstacles are skipped as in query(). Throws std::invalid_argument
  // when widths does not hold one width per obstacle.
  Clearance queryNormalised(const Vec& x, const ObstacleWidths& widths,
                            const ObstacleFilter& filter = {}) const;
  // The same by calling fcl::distance on every obstacle: a cross-check of the broadphase.
  Clearance queryBruteForce(const Vec& x) const;

  // The planar table's answers to query, queryNormalised and queryBruteForce (see the header
  // comment).
  ClearanceQuery planarQuery(const Point2& x, const ObstacleFilter& filter = {},
                             double cutoff = kNoCutoff) const;
  ClearanceQuery planarQueryNormalised(const Point2& x, const ObstacleWidths& widths,
                                       const ObstacleFilter& filter = {}) const;
  ClearanceQuery planarQueryBruteForce(const Point2& x) const;
  double vehicleRadius() const;
  int size() const;
  // The shape table of the field's dimension; the other one is empty.
  const std::vector<ObstacleSpec>& obstacles() const;
  const std::vector<SolidSpec>& solids() const;

 private:
  const PlanarShapeTable& planar() const;
  void requireWidths(const ObstacleWidths& widths) const;

  std::shared_ptr<const PlanarShapeTable> planar_;    // set on a planar field
  std::shared_ptr<const SpatialShapeTable> spatial_;  // set on a 3-D field
};

// ObstacleField(env) behind the DistanceField interface the barriers and hazard sets take.
std::shared_ptr<const DistanceField> fclObstacleField(const EnvironmentSpec& env);

}  // namespace hb
