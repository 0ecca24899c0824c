// SolidSpec: one obstacle of a three-dimensional map (`dimension: 3`) as plain data, as read by
// the map loader (environments/environment_loader.hpp) and before any geometry library sees it:
// a sphere, box, cylinder, capsule or closed triangle mesh. This is the 3-D shape table of
// EnvironmentSpec (its planar one is ObstacleSpec). Metres in the map's world frame, rotations as
// unit quaternions (the file may give axis-angle or a quaternion; the loader normalises). Each
// solid remembers its file line so that later checks can name it.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hb {

enum class SolidKind { kSphere, kBox, kCylinder, kCapsule, kMesh };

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

struct SolidSpec {
  std::string name;
  SolidKind kind = SolidKind::kSphere;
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
inline double boundingRadius(const SolidSpec& o) {
  switch (o.kind) {
    case SolidKind::kSphere:
      return o.radius;
    case SolidKind::kBox:
      return o.halfExtents.norm();
    case SolidKind::kCylinder:
      return std::hypot(o.radius, 0.5 * o.length);
    case SolidKind::kCapsule:
      return o.radius + 0.5 * o.length;
    case SolidKind::kMesh:
      break;
  }
  double r = 0.0;
  if (o.mesh)
    for (const Eigen::Vector3d& v : o.mesh->vertices) r = std::max(r, v.norm());
  return r;
}

}  // namespace hb
