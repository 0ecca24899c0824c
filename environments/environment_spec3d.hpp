// EnvironmentSpec3d: a three-dimensional obstacle map as plain data, as read from a map file with
// `dimension: 3` (environments/environment_loader3d.hpp) and before any geometry library sees it.
// Coordinates in metres in the map's world frame, the workspace an axis-aligned box, rotations as
// unit quaternions (the file may give axis-angle or a quaternion; the loader normalises). Each
// item remembers its file line so that later checks can name it. The 2-D maps keep
// EnvironmentSpec; a map's dimension is the `dimension:` key (default 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "environments/environment_spec.hpp"  // MapControllerParameters
#include "plants/vehicle_spec.hpp"

namespace hb {

enum class ObstacleKind3d { kSphere, kBox, kCylinder, kCapsule, kMesh };

// A triangle mesh in the obstacle's own frame (the loader applies center and rotation only
// through the pose below): vertices in metres, triangles as vertex indices. `closed` when every
// edge is shared by exactly two triangles (a watertight surface: then "inside" is defined).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  bool closed = false;
  bool convex = false;
  std::string file;  // where it was read from (resolved path), "" when built in code
};

struct ObstacleSpec3d {
  std::string name;
  ObstacleKind3d kind = ObstacleKind3d::kSphere;
  int line = 0;  // 1-based line in the map file
  // Pose: the obstacle's frame in the world frame (centre, and rotation for box, cylinder,
  // capsule and mesh; the cylinder's and capsule's axis is the local z axis).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  double radius = 0.0;                                    // sphere, cylinder, capsule
  Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();  // box
  double length = 0.0;  // cylinder, capsule: the length of the axis segment (m)
  std::shared_ptr<const TriangleMesh> mesh;  // mesh
};

// The radius of a ball about the obstacle's centre (its pose's origin) that holds it: exact for
// a sphere; the half-diagonal of a box; sqrt(r^2 + (l/2)^2) for a cylinder, r + l/2 for a
// capsule; a mesh's farthest vertex (in its own frame: rotation keeps the distance). Metres.
inline double boundingRadius(const ObstacleSpec3d& o) {
  switch (o.kind) {
    case ObstacleKind3d::kSphere:
      return o.radius;
    case ObstacleKind3d::kBox:
      return o.halfExtents.norm();
    case ObstacleKind3d::kCylinder:
      return std::hypot(o.radius, 0.5 * o.length);
    case ObstacleKind3d::kCapsule:
      return o.radius + 0.5 * o.length;
    case ObstacleKind3d::kMesh:
      break;
  }
  double r = 0.0;
  if (o.mesh)
    for (const Eigen::Vector3d& v : o.mesh->vertices) r = std::max(r, v.norm());
  return r;
}

struct NamedStart3d {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int line = 0;
};

struct EnvironmentSpec3d {
  std::string name;
  std::string file;
  std::string description;
  Eigen::Vector3d boundsLo = Eigen::Vector3d::Constant(-1), boundsHi = Eigen::Vector3d::Ones();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  int targetLine = 0;
  double vehicleRadius = 0.0;  // the vehicle is a ball of this radius (0: a point)
  VehicleSpec vehicle;
  std::vector<ObstacleSpec3d> obstacles;
  std::vector<NamedStart3d> starts;
  MapControllerParameters controller;
};

}  // namespace hb
