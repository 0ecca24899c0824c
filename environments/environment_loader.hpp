// Map files: reading an obstacle map from YAML into an EnvironmentSpec of dimension 2 or 3 (the
// file's `dimension:` key, 2 when absent). The file is parsed once; the planar reader
// (environment_loader.cpp) or the spatial one (spatial_map_reader.hpp) reads its tree, both on
// the shared MapReader (map_reader.hpp), each with its dimension's shape table (the polygon
// geometry the planar one checks with lives in geometry/). Nothing here knows about FCL or
// distances between obstacles: the checks that need them (a start inside an obstacle, barrier
// supports that meet) live with the collision module. What the loader refuses is what a reader of
// the file alone can see is wrong.
//
// Planar file format (YAML 1.1 as read by yaml-cpp 0.7; coordinates in metres, angles in degrees):
//
//   dimension: 2                # optional (2 or 3; anything else is refused)
//   name: paper_ex52            # required; 1-64 of letters, digits, '_', '-', '.'; no leading '.'
//   description: "..."          # optional string
//   bounds: {lo: [-1, -2], hi: [4, 2]}   # required workspace box, lo < hi in each coordinate
//   target: [3, 0]              # required, inside bounds (the closed box)
//   vehicle_radius: 0.0         # optional, >= 0 (0 = a point vehicle)
//   workspace: {type: circle, center: [0, 0], radius: 10}   # optional disk workspace: inside
//                               # bounds, radius > 0; obstacles, target, starts and start regions
//                               # inside it (positions by vehicle_radius), leaving it ends a trial
//   obstacles:                  # optional list; names unique among obstacles
//     - {name: disk, type: circle, center: [1, 0], radius: 0.035355339059327376}   # radius > 0
//     - {name: crate, type: box, center: [2, 1], size: [0.4, 0.2], angle_deg: 30}  # full sizes
//     - {name: L, type: polygon, vertices: [[0,0.5],[1,0.5],[1,1.5],[0.5,1.5],[0.5,1],[0,1]]}
//     # polygon: >= 3 vertices, either orientation, simple (no two edges meet except neighbours
//     # at their shared vertex). Optional `parts: [[[x,y],...], ...]` gives convex parts that
//     # must tile the polygon (each convex, inside it, pairwise non-overlapping, areas summing to
//     # the polygon's); without parts a non-convex polygon is decomposed here.
//   starts:                     # optional named starts, inside bounds; names unique
//     - {name: x0_0, position: [0, -0.01]}
//   start_regions:              # optional boxes to sample starts from, inside bounds
//     - {name: left, lo: [-1, -1], hi: [0, 1], count: 20}   # lo < hi; count >= 1, default 10
//   controller:                 # optional, all keys optional
//     barrier_width: 1.0        # > 0, support of the barrier B
//     mu: 1.1                   # > 1 (hysteresis factor of the paper's H_c)
//     lambda: 0.09              # > 0
//     gamma: 0.5                # > 0
//     wedge_half_angle_deg: 30  # in (0, 45]
//
// Numbers are plain YAML numbers (no expressions; a quoted "0.5" is a string and refused); .nan
// and .inf are refused. Unknown keys, duplicate keys, wrong types and missing required fields
// are refused, and so is anything outside the ranges of map_limits.hpp (coordinates, sizes,
// parameters, counts; an obstacle wholly outside the workspace). Every refusal throws
// EnvironmentError with a one-line message
// `FILE:LINE: FIELD: reason`, e.g. `maps/x.yaml:12: obstacles[2].radius: must be > 0 (got -1)`.
//
// 3-D file format (`dimension: 3`; metres, rotations in radians), with the planar maps' conventions
// and validation:
//
//   name: ball_ex52_3d          # required name
//   description: "..."          # optional
//   dimension: 3                # required for a 3-D map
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

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "environments/environment_spec.hpp"
#include "environments/yaml_fields.hpp"

namespace hb {

// A map file that cannot be read or does not describe a valid map (see FileError).
using EnvironmentError = FileError;

// Reads and validates the map at `path`, of either dimension; spec.file = path. Throws
// EnvironmentError.
EnvironmentSpec loadEnvironment(const std::string& path);

// Same, from text already in memory; `fileName` is used in messages and stored in spec.file, and
// a 3-D map's mesh files are resolved relative to its folder.
EnvironmentSpec parseEnvironment(const std::string& yamlText, const std::string& fileName);

}  // namespace hb
