// Triangle meshes of 3-D maps: reading OBJ and STL through assimp (welding, closedness,
// convexity, orientation, refusals), and a mesh obstacle in ObstacleField against the fcl::Boxd
// primitive at the same pose (distance, inside sign, nearest point, gradient).
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>

#include "environments/obstacle_field.hpp"
#include "environments/triangle_mesh3d.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

using Vec3 = Eigen::Vector3d;
const std::string kDir = hb::testing::sourcePath("tests/maps3d/");

TEST(TriangleMesh3d, ReadsObjAndStlCubesAsClosedConvexMeshes) {
  for (const char* name : {"cube.obj", "cube.stl"}) {
    const TriangleMesh m = readTriangleMesh3d(kDir + name);
    EXPECT_EQ(m.vertices.size(), 8u) << name;  // STL's per-facet vertices welded
    EXPECT_EQ(m.triangles.size(), 12u) << name;
    EXPECT_TRUE(m.closed) << name;
    EXPECT_TRUE(m.convex) << name;
    EXPECT_NEAR(sixSignedVolume(m), 6 * 8.0, 1e-12) << name;  // outward: positive volume
  }
  const TriangleMesh half = readTriangleMesh3d(kDir + "cube.obj", 0.5);
  EXPECT_NEAR(sixSignedVolume(half), 6 * 1.0, 1e-12);
}

TEST(TriangleMesh3d, ClassifiesOpenAndInwardMeshes) {
  EXPECT_FALSE(readTriangleMesh3d(kDir + "open_cube.obj").closed);
  TriangleMesh m = readTriangleMesh3d(kDir + "cube.obj");
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // facing in
  classifyTriangleMesh(m);
  EXPECT_TRUE(m.closed);
  EXPECT_GT(sixSignedVolume(m), 0);  // flipped back out
  // A dent: one vertex pushed in makes it non-convex but still closed.
  m.vertices[6] *= 0.2;
  classifyTriangleMesh(m);
  EXPECT_TRUE(m.closed);
  EXPECT_FALSE(m.convex);
}

TEST(TriangleMesh3d, RefusesBadFiles) {
  const auto reason = [](const std::string& path, double scale = 1.0) {
    try {
      readTriangleMesh3d(path, scale);
    } catch (const MeshError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(reason(kDir + "missing.obj").find("not found"), std::string::npos);
  EXPECT_NE(reason(kDir + "empty.obj").find("empty"), std::string::npos);
  EXPECT_NE(reason(kDir + "nan_vertex.obj").find("non-finite"), std::string::npos);
  EXPECT_NE(reason(kDir).find("not a regular file"), std::string::npos);
  EXPECT_NE(reason(kDir + "cube.obj", 0.0).find("scale"), std::string::npos);
  EXPECT_NE(reason(kDir + "cube.obj", -1.0).find("scale"), std::string::npos);
}

// The files a mesh names (an OBJ's mtllib, textures) are never opened: a FIFO would block the
// import until a writer came, a sparse 1 GiB file would be read whole. The mesh imports without
// its materials, the same triangles as without the line.
TEST(TriangleMesh3d, FilesTheMeshNamesAreNeverOpened) {
  namespace fs = std::filesystem;
  const fs::path d = hb::testing::tempDir("triangle_mesh3d", "mtllib");
  ASSERT_EQ(::mkfifo((d / "fifo.mtl").c_str(), 0600), 0);
  {
    std::ofstream big(d / "huge.mtl", std::ios::binary);
    big.seekp((std::streamoff{1} << 30) - 1);
    big.put('\n');  // sparse: 1 GiB long, no blocks
  }
  const std::string body = hb::testing::readFile(kDir + "cube.obj");
  const TriangleMesh plain = readTriangleMesh3d(kDir + "cube.obj");
  for (const char* mtl : {"fifo.mtl", "huge.mtl", "missing.mtl", "/dev/zero"}) {
    const fs::path obj = d / "named.obj";
    std::ofstream(obj) << "mtllib " << mtl << "\nusemtl skin\n" << body;
    const TriangleMesh m = readTriangleMesh3d(obj.string());
    EXPECT_EQ(m.vertices, plain.vertices) << mtl;
    EXPECT_EQ(m.triangles, plain.triangles) << mtl;
  }
  // The mesh file itself as a FIFO: refused at once.
  try {
    readTriangleMesh3d((d / "fifo.mtl").string());
    ADD_FAILURE() << "a FIFO was read as a mesh";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file (a FIFO)"), std::string::npos)
        << e.what();
  }
  fs::remove_all(d);
}

// The cube mesh stretched to half extents h, against the box primitive at the same pose.
TEST(TriangleMesh3d, MeshObstacleMatchesTheBoxPrimitive) {
  const Vec3 h(0.5, 1.0, 0.25);
  auto mesh = std::make_shared<TriangleMesh>(readTriangleMesh3d(kDir + "cube.obj"));
  for (auto& v : mesh->vertices) v = v.cwiseProduct(h);
  classifyTriangleMesh(*mesh);
  ASSERT_TRUE(mesh->closed);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.2, -0.3, 0.25).normalized();
  SolidSpec m;
  m.name = "mesh";
  m.kind = SolidKind::kMesh;
  m.center = Vec3(0.3, -0.1, 0.2);
  m.rotation = q;
  m.mesh = mesh;
  SolidSpec b = m;
  b.kind = SolidKind::kBox;
  b.mesh = nullptr;
  b.halfExtents = h;
  const ObstacleField meshField({m}, 0.1), boxField({b}, 0.1);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double maxErr = 0, maxGrad = 0;
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 x = m.center + Vec3(u(rng), u(rng), u(rng));
    const Clearance a = meshField.clearance(x), c = boxField.clearance(x);
    const Clearance bf = meshField.queryBruteForce(x);
    ASSERT_NEAR(bf.distance, c.distance, 1e-9) << "brute force " << x.transpose();
    ASSERT_NEAR(a.distance, c.distance, 1e-9) << x.transpose();
    ASSERT_EQ(a.distance, bf.distance);
    maxErr = std::max(maxErr, std::abs(a.distance - c.distance));
    if (c.distance + 0.1 < 0) ++inside;
    // Away from the box's edges and medial planes both gradients are the face normal.
    if (std::abs(c.distance + 0.1) > 1e-6) {
      ASSERT_NEAR((a.nearest - c.nearest).norm(), 0.0, 1e-9) << x.transpose();
      maxGrad = std::max(maxGrad, (a.gradient - c.gradient).norm());
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_LT(maxGrad, 1e-6);
  std::printf("[ max error ] cube mesh vs box: distance %.2g, gradient %.2g\n", maxErr, maxGrad);
}

}  // namespace
}  // namespace hb
