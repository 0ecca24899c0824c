// 3-D environment files (`dimension: 3`): reading a map of spheres, boxes, cylinders, capsules
// and triangle meshes into an EnvironmentSpec3d, with the 2-D maps' conventions and validation
// (environments/environment_loader.hpp, yaml_fields.hpp, map_limits.hpp): every refusal is a
// FileError `FILE:LINE: FIELD: reason`. Coordinates in metres, rotations in radians.
//
//   name: ball_ex52_3d          # required name
//   description: "..."          # optional
//   dimension: 3                # required here (mapDimension() reads it; default 2)
//   bounds: {lo: [x, y, z], hi: [x, y, z]}   # lo < hi, hi - lo >= kMinExtent per axis
//   target: [x, y, z]           # inside bounds, outside every obstacle (by vehicle_radius)
//   vehicle_radius: 0.0         # >= 0, up to the workspace diagonal
//   vehicle: {...}              # as in 2-D maps (plants/vehicle_spec.hpp)
//   controller: {barrier_width, mu, lambda, gamma}   # optional, the 2-D ranges
//   obstacles:                  # names unique; each must overlap the bounds
//     - {name: ball, type: sphere, center: [x, y, z], radius: r}
//     - {name: crate, type: box, center: [..], size: [sx, sy, sz] | half_extents: [..],
//        rotation: {axis: [ax, ay, az], angle: rad} | quaternion: [w, x, y, z]}
//     - {name: post, type: cylinder | capsule, center: [..], radius: r, length: l, rotation: ..}
//       # the axis is the local z axis; length is the axis segment's (a capsule adds r per end)
//     - {name: rock, type: mesh, file: rock.obj, center: [..], rotation: .., scale: s}
//       # .obj or .stl relative to the map file's folder, closed (watertight, consistently
//       # oriented), <= kMaxMeshTriangles triangles, finite vertices, scale > 0 (default 1)
//   starts: [{name, position: [x, y, z]}]   # inside bounds and free
//
// Refused besides the 2-D refusals: 2-D obstacle types (circle, polygon) and 2-element points,
// a missing, empty, unreadable, unparsable, non-finite or non-closed mesh, a zero rotation axis
// or quaternion, a start or target inside an obstacle (the vehicle ball overlapping it).
#pragma once

#include <string>

#include "environments/environment_spec3d.hpp"
#include "environments/yaml_fields.hpp"

namespace hb {

// Reads and validates the 3-D map at `file`; spec.file = file. Throws FileError.
EnvironmentSpec3d loadEnvironment3d(const std::string& file);
// Same from text; mesh files are resolved relative to the folder of `fileName`.
EnvironmentSpec3d parseEnvironment3d(const std::string& yamlText, const std::string& fileName);

// The map's `dimension:` (2 when absent); anything but 2 or 3 is a FileError naming the key.
// Reads and parses the whole file (it is small: kMaxFileBytes).
int mapDimension(const std::string& file);
int mapDimensionOf(const YAML::Node& root, const std::string& fileName);

}  // namespace hb
