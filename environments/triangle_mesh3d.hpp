// Triangle meshes of 3-D map obstacles: reading an OBJ or STL file through assimp into a
// TriangleMesh (environments/environment_spec.hpp) and classifying it. Vertices are welded by
// exact position (STL repeats every vertex per facet), so `closed` means what it says: every
// edge shared by exactly two triangles that traverse it in opposite directions (a consistently
// oriented watertight surface, on which inside/outside is defined). Closed meshes are oriented
// outward (positive enclosed volume). Metres, the obstacle's own frame. assimp 5.2 (Debian) stores
// coordinates as float: vertices carry ~1e-7 relative rounding (a file's 0.1 is 0.100000001).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "environments/solid_spec.hpp"

namespace hb {

// At most this many triangles per mesh: the inside test (a winding number) is linear in them
// per query.
inline constexpr std::size_t kMaxMeshTriangles = 20000;

// A mesh file that cannot be used; what() is the reason alone (the caller names file and line).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads `path` (.obj or .stl, by content as assimp detects it), scales vertices by `scale` > 0,
// welds them, classifies the mesh (classifyTriangleMesh) and sets mesh.file = path. Throws
// MeshError for a missing, unreadable, empty or oversized file, a file assimp cannot parse, no
// triangles, non-finite vertices, degenerate triangles or more than kMaxMeshTriangles.
TriangleMesh readTriangleMesh3d(const std::string& path, double scale = 1.0);

// Sets mesh.closed and mesh.convex; a closed mesh with negative volume is flipped to face out.
// Convexity: every vertex on the inner side of every triangle's plane (relative tolerance 1e-9).
void classifyTriangleMesh(TriangleMesh& mesh);

// 6 times the signed volume enclosed by the triangles (> 0 for an outward closed mesh).
double sixSignedVolume(const TriangleMesh& mesh);

}  // namespace hb
