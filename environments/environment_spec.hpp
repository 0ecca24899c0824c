// EnvironmentSpec: an obstacle map as plain data, as read from an environment file (YAML) and
// before any geometry library sees it. 2-D, coordinates in metres (the paper's units), angles in
// radians, the workspace an axis-aligned box. Each item remembers the file line it came from so
// that later checks (a start inside an obstacle, overlapping obstacles) can name it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plants/vehicle_spec.hpp"
#include "geometry/point2.hpp"

namespace hb {

enum class ObstacleKind { kCircle, kBox, kPolygon };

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
  Point2 position = Point2::Zero();
  int line = 0;
};

// A region to sample starts from: the box [lo, hi], `count` seeded uniform samples in free space.
struct StartRegion {
  std::string name;
  Point2 lo = Point2::Zero(), hi = Point2::Zero();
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
  Point2 boundsLo = Point2(-1, -1), boundsHi = Point2(1, 1);
  std::optional<WorkspaceDisk> workspaceDisk;  // inside the bounds; none: the box alone
  Point2 target = Point2::Zero();
  int targetLine = 0;
  double vehicleRadius = 0.0;  // 0 = a point vehicle
  VehicleSpec vehicle;         // the map's `vehicle:` block (its speed bound; unbounded if none)
  std::vector<ObstacleSpec> obstacles;
  std::vector<NamedStart> starts;
  std::vector<StartRegion> startRegions;
  MapControllerParameters controller;
};

}  // namespace hb
