// SpatialShapeTable: the 3-D half of ObstacleField (environments/obstacle_field.hpp): FCL objects
// for a 3-D map's spheres, rotated boxes, cylinders, capsules and triangle meshes, a broadphase
// over them, and the signed post-processing. FCL 0.7 computes the distances natively in 3-D (no
// extrusion): sphere, box, cylinder and capsule are FCL primitives whose distance to a radius-0
// query sphere is a closed form inside FCL; a mesh is a BVHModel<OBBRSS> of its triangles (the
// distance to its surface), its inside decided by a closed mesh's winding number. Inside a
// primitive the depth comes from its closed form. Not used on its own: ObstacleField holds one
// for a 3-D map. World frame, metres.
//
// Thread safety: const queries, callable from many threads at once; no heap allocation per
// query through query().
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "environments/distance_field.hpp"
#include "environments/obstacle_filter.hpp"
#include "environments/obstacle_widths.hpp"
#include "environments/solid_spec.hpp"

namespace hb {

class SpatialShapeTable {
 public:
  // See ObstacleField's 3-D constructor for what throws.
  SpatialShapeTable(std::vector<SolidSpec> obstacles, double vehicleRadius);
  SpatialShapeTable(const SpatialShapeTable&) = delete;
  SpatialShapeTable& operator=(const SpatialShapeTable&) = delete;
  ~SpatialShapeTable();

  // ObstacleField's queries, in space (see obstacle_field.hpp).
  Clearance query(const Eigen::Vector3d& x, const ObstacleFilter& filter, double cutoff) const;
  Clearance queryNormalised(const Eigen::Vector3d& x, const ObstacleWidths& widths,
                            const ObstacleFilter& filter) const;
  Clearance queryBruteForce(const Eigen::Vector3d& x) const;

  double vehicleRadius() const;
  int size() const;
  const std::vector<SolidSpec>& obstacles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hb
