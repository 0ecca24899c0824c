// EnvironmentSpec: an obstacle map as plain data, as read from a map file (YAML) and before any
// geometry library sees it, in its dimension n = 2 or 3 (the file's `dimension:` key): points are
// Vec of size n, the workspace an axis-aligned box, coordinates in metres (the paper's units),
// angles in radians. The obstacles sit in the dimension's shape table: ObstacleSpec (circles,
// boxes, polygons) in the plane, SolidSpec (environments/solid_spec.hpp) in space; the other
// table is empty. Each item remembers the file line it came from so that later checks (a start
// inside an obstacle, overlapping obstacles) can name it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/vec.hpp"
#include "environments/solid_spec.hpp"
#include "geometry/point2.hpp"
#include "plants/vehicle_spec.hpp"

namespace hb {

enum class ObstacleKind { kCircle, kBox, kPolygon };

// A planar obstacle (the shape table of a 2-D map).
struct ObstacleSpec {
  std::string name;
  ObstacleKind kind = ObstacleKind::kCircle;
  int line = 0;  // 1-based line in the file, 0 if not from a file
  // Circle: center, radius. Box: center, halfExtents, angle (rotation about the center).
  Point2 center = Point2::Zero();
  double radius = 0.0;
  Point2 halfExtents = Point2::Zero();
  double angle = 0.0;
  // Polygon: the outline (counter-clockwise after loading, simple) and its convex parts (one part
  // equal to the outline when convex; a decomposition or the file's own parts otherwise).
  std::vector<Point2> vertices;
  std::vector<std::vector<Point2>> convexParts;
};

struct NamedStart {
  std::string name;
  Vec position = Vec::Zero(2);  // in the map's dimension
  int line = 0;
};

// A region to sample starts from: the box [lo, hi], `count` seeded uniform samples in free space.
struct StartRegion {
  std::string name;
  Vec lo = Vec::Zero(2), hi = Vec::Zero(2);
  int count = 10;
  int line = 0;
};

// An optional disk workspace inside the box `bounds` (the `workspace:` key): a sphere world in
// Rimon and Koditschek's sense is such a disk with disjoint disk obstacles. When present, the
// free space is the disk minus the obstacles, and leaving the disk is `left_workspace`.
struct WorkspaceDisk {
  Point2 center = Point2::Zero();
  double radius = 1.0;  // m, > 0
  int line = 0;
};

// Optional controller parameters carried by a map (the map's author knows its scale).
struct MapControllerParameters {
  std::optional<double> barrierWidth;  // support of the barrier B, metres
  std::optional<double> mu, lambda, gamma;
  std::optional<double> wedgeHalfAngle;  // radians, hybrid two-region construction
};

struct EnvironmentSpec {
  std::string name;
  std::string file;         // where it was read from ("" when built in code)
  std::string description;  // free text from the file, may be empty
  Vec boundsLo = Vec::Constant(2, -1.0), boundsHi = Vec::Constant(2, 1.0);
  std::optional<WorkspaceDisk> workspaceDisk;  // planar maps only; none: the box alone
  Vec target = Vec::Zero(2);
  int targetLine = 0;
  double vehicleRadius = 0.0;  // 0 = a point vehicle
  VehicleSpec vehicle;         // the map's `vehicle:` block (its speed bound; unbounded if none)
  std::vector<ObstacleSpec> obstacles;  // dimension 2
  std::vector<SolidSpec> solids;        // dimension 3
  std::vector<NamedStart> starts;
  std::vector<StartRegion> startRegions;
  MapControllerParameters controller;

  // The map's dimension n: the size of its points.
  int dimension() const { return static_cast<int>(boundsLo.size()); }
  // The number of obstacles in the dimension's shape table.
  std::size_t obstacleCount() const { return dimension() == 3 ? solids.size() : obstacles.size(); }
};

}  // namespace hb
