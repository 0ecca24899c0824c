// ObstacleField3d: the signed clearance of a ball-shaped vehicle (radius r >= 0) from the
// obstacles of a 3-D map - spheres, rotated boxes, cylinders, capsules and triangle meshes - its
// gradient and the nearest obstacle point: the d(x) of the barrier V = 1/2|x - x_t|^2 + B(d(x))
// in R^3, and of the region distances d̄_q of the 3-D hybrid controller. World frame, metres.
//
// Definition as in 2-D (environments/obstacle_distance.hpp): clearance = min over obstacles of
// sd_O(x) - r, sd_O > 0 outside, < 0 inside (|sd_O| the distance to O's boundary). FCL 0.7
// computes the distances natively in 3-D (no extrusion): sphere, box, cylinder and capsule are
// FCL primitives whose distance to a radius-0 query sphere is a closed form inside FCL; a mesh
// is a BVHModel<OBBRSS> of its triangles (the distance to its surface), its inside decided by a
// closed mesh's winding number. Inside a primitive the depth comes from its closed form.
//
// Queries go through the broadphase traversal the planar field uses
// (environments/fcl_broadphase_query.hpp): filters, cutoffs and width-normalised ranking alike.
//
// Thread safety: const queries, callable from many threads at once; no heap allocation per
// query through clearance().
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "environments/distance_field.hpp"
#include "environments/environment_spec.hpp"
#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"

namespace hb {

class ObstacleField3d final : public DistanceField {
 public:
  // Throws std::invalid_argument for a negative vehicle radius or an obstacle without its data
  // (a mesh without triangles).
  ObstacleField3d(std::vector<SolidSpec> obstacles, double vehicleRadius);
  int dimension() const override { return 3; }
  Clearance clearance(const Vec& x) const override;  // via the broadphase; x of size 3
  // query(x, {}, cutoff): what a barrier that vanishes beyond `cutoff` needs.
  Clearance clearanceBelow(const Vec& x, double cutoff) const override {
    return query(x, ObstacleFilter{}, cutoff);
  }
  // As the planar ObstacleField's queries (environments/obstacle_distance.hpp), through the same
  // broadphase traversal: the clearance from the obstacles the filter includes, cut off at
  // `cutoff` (exact below it; beyond it only distance >= cutoff is known) ...
  Clearance query(const Vec& x, const ObstacleFilter& filter,
                  double cutoff = std::numeric_limits<double>::infinity()) const;
  // ... and the obstacle with the least clearance_i / widths[i], its own clearance unscaled.
  // Throws std::invalid_argument when widths does not hold one width per obstacle.
  Clearance queryNormalised(const Vec& x, const ObstacleWidths& widths,
                            const ObstacleFilter& filter = {}) const;
  Clearance clearanceBruteForce(const Vec& x) const;  // every obstacle, for tests
  int size() const;
  double vehicleRadius() const;
  const std::vector<SolidSpec>& obstacles() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace hb
