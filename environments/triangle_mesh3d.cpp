// Triangle meshes through assimp (see triangle_mesh3d.hpp): the file's meshes under their node
// transforms, triangulated by assimp, welded by exact position here, then classified.
#include "environments/triangle_mesh3d.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>

#include "core/input_file.hpp"
#include "environments/yaml_fields.hpp"  // kMaxFileBytes

namespace hb {
namespace {

// The mesh file's bytes, read as every input file is (core/input_file.hpp: a regular file within
// the size limit, never blocking).
std::string readMeshBytes(const std::string& path) {
  std::string bytes;
  try {
    bytes = readInputFile(path, kMaxFileBytes);
  } catch (const InputFileError& e) {
    if (!std::filesystem::exists(path)) throw MeshError("mesh file not found: " + path);
    throw MeshError("mesh file " + path + ": " + e.reason());
  }
  if (bytes.empty()) throw MeshError("mesh file is empty: " + path);
  return bytes;
}

// The file system assimp sees while it imports one mesh: that one file, from memory, and nothing
// else. A format may name other files (an OBJ's `mtllib`, textures, a glTF's buffers); assimp
// opens them through this, so they are never read: an OBJ imports without its materials (only
// the triangles are used), a format that needs its other files fails to import. Nothing the
// mesh names can block (a FIFO) or be huge (a sparse 1 GiB file).
class SingleFileIOSystem : public Assimp::IOSystem {
 public:
  SingleFileIOSystem(std::string path, std::string bytes)
      : path_(std::move(path)), bytes_(std::move(bytes)) {}

  bool Exists(const char* file) const override { return file != nullptr && path_ == file; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!Exists(file) || mode == nullptr || mode[0] != 'r') return nullptr;
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()),
                                      bytes_.size());
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::string path_;
  std::string bytes_;
};

// Collects the triangles of `node` and its children, welding vertices by exact position.
class Welder {
 public:
  explicit Welder(double scale) : scale_(scale) {}

  void node(const aiScene& scene, const aiNode& n, const aiMatrix4x4& parent) {
    const aiMatrix4x4 tf = parent * n.mTransformation;
    for (unsigned i = 0; i < n.mNumMeshes; ++i) mesh(*scene.mMeshes[n.mMeshes[i]], tf);
    for (unsigned i = 0; i < n.mNumChildren; ++i) node(scene, *n.mChildren[i], tf);
  }

  TriangleMesh take() { return std::move(out_); }

 private:
  void mesh(const aiMesh& m, const aiMatrix4x4& tf) {
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      if (out_.triangles.size() >= kMaxMeshTriangles)
        throw MeshError("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) t[k] = vertex(tf * m.mVertices[face.mIndices[k]]);
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        throw MeshError("triangle " + std::to_string(out_.triangles.size()) +
                        " is degenerate (two corners at the same point)");
      }
      out_.triangles.push_back(t);
    }
  }

  int vertex(const aiVector3D& v) {
    // + 0.0 turns -0 into +0, so that they weld.
    const std::array<double, 3> p{double{v.x} * scale_ + 0.0, double{v.y} * scale_ + 0.0,
                                  double{v.z} * scale_ + 0.0};
    for (const double c : p) {
      if (!std::isfinite(c)) throw MeshError("vertex with a non-finite coordinate (NaN or inf)");
    }
    const auto [it, fresh] = index_.emplace(p, static_cast<int>(out_.vertices.size()));
    if (fresh) out_.vertices.emplace_back(p[0], p[1], p[2]);
    return it->second;
  }

  double scale_;
  std::map<std::array<double, 3>, int> index_;
  TriangleMesh out_;
};

bool isClosed(const TriangleMesh& m) {
  // Directed edges: each must occur once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (!directed.count({edge.second, edge.first})) return false;
  }
  return true;
}

// Beyond this many triangle-vertex pairs the convexity test is skipped (convex = false).
constexpr double kMaxConvexityWork = 4e7;

bool isConvex(const TriangleMesh& m) {
  if (static_cast<double>(m.triangles.size()) * static_cast<double>(m.vertices.size()) >
      kMaxConvexityWork)
    return false;
  double extent = 0.0;
  for (const Eigen::Vector3d& v : m.vertices) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  const double tol = 1e-9 * (1.0 + extent);
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    const double len = n.norm();
    if (!(len > 0)) continue;
    for (const Eigen::Vector3d& v : m.vertices) {
      if ((v - a).dot(n) / len > tol) return false;
    }
  }
  return true;
}

}  // namespace

double sixSignedVolume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return v;
}

void classifyTriangleMesh(TriangleMesh& mesh) {
  mesh.closed = !mesh.triangles.empty() && isClosed(mesh);
  if (mesh.closed && sixSignedVolume(mesh) < 0) {
    for (Eigen::Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  mesh.convex = mesh.closed && isConvex(mesh);
}

TriangleMesh readTriangleMesh3d(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw MeshError("scale must be finite and > 0");
  Assimp::Importer importer;
  importer.SetIOHandler(new SingleFileIOSystem(path, readMeshBytes(path)));  // owned by importer
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw MeshError("cannot parse mesh file " + path + ": " + importer.GetErrorString());
  }
  Welder welder(scale);
  welder.node(*scene, *scene->mRootNode, aiMatrix4x4());
  TriangleMesh mesh = welder.take();
  if (mesh.triangles.empty()) throw MeshError("mesh file has no triangles: " + path);
  classifyTriangleMesh(mesh);
  mesh.file = path;
  return mesh;
}

}  // namespace hb
