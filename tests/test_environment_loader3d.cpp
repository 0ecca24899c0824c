// 3-D map files: the shipped 3-D maps load with free targets and starts, the format's parts
// (rotations, sizes, meshes, controller) arrive as written, the dimension key is read, and every
// fixture of tests/maps3d/ is refused with one line `FILE:LINE: FIELD: reason`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "environments/environment_loader.hpp"
#include "environments/obstacle_field.hpp"
#include "tests/test_support.hpp"

namespace hb {
namespace {

const std::string kMaps = hb::testing::sourcePath("environments/maps/");
const std::string kBad = hb::testing::sourcePath("tests/maps3d/");

TEST(EnvironmentLoader3d, ShippedMapsLoadWithFreeTargetAndStarts) {
  for (const char* name : {"ball_ex52_3d", "sphere_forest_3d", "room_3d", "mesh_3d"}) {
    const std::string file = kMaps + name + ".yaml";
    ASSERT_EQ(loadEnvironment(file).dimension(), 3) << name;
    const EnvironmentSpec spec = loadEnvironment(file);
    EXPECT_EQ(spec.name, name);
    EXPECT_GE(spec.starts.size(), 3u) << name;
    EXPECT_FALSE(spec.solids.empty()) << name;
    const ObstacleField field(spec.solids, spec.vehicleRadius);
    EXPECT_GT(field.clearance(spec.target).distance, 0) << name;
    for (const NamedStart& s : spec.starts) {
      EXPECT_GT(field.clearance(s.position).distance, 0) << name << " " << s.name;
    }
  }
}

TEST(EnvironmentLoader3d, TwoDimensionalMapsKeepDimensionTwo) {
  EXPECT_EQ(loadEnvironment(kMaps + "paper_ex52.yaml").dimension(), 2);
  EXPECT_NO_THROW(
      parseEnvironment("name: t\ndimension: 2\nbounds: {lo: [0, 0], hi: [1, 1]}\n"
                       "target: [0.5, 0.5]\n",
                       "maps/t.yaml"));
}

TEST(EnvironmentLoader3d, SphereForestIsASphereWorld) {
  const EnvironmentSpec spec = loadEnvironment(kMaps + "sphere_forest_3d.yaml");
  ASSERT_GE(spec.solids.size(), 8u);
  for (std::size_t i = 0; i < spec.solids.size(); ++i) {
    const SolidSpec& a = spec.solids[i];
    EXPECT_EQ(a.kind, SolidKind::kSphere);
    for (int k = 0; k < 3; ++k) {  // inside the box
      EXPECT_GE(a.center[k] - a.radius, spec.boundsLo[k]);
      EXPECT_LE(a.center[k] + a.radius, spec.boundsHi[k]);
    }
    for (std::size_t j = i + 1; j < spec.solids.size(); ++j) {
      const SolidSpec& b = spec.solids[j];
      EXPECT_GT((a.center - b.center).norm(), a.radius + b.radius) << a.name << " " << b.name;
    }
  }
}

// A tiny axis is a direction like any other: its squares are subnormal, so it is scaled before
// it is normalised, and the rotation is a unit quaternion about the same axis.
TEST(EnvironmentLoader3d, TinyRotationAxesGiveUnitQuaternions) {
  for (const char* axis : {"[1e-160, 1e-160, 1e-160]", "[0, 0, 1e-300]", "[1e-170, 2e-170, 0]"}) {
    const std::string text =
        "name: b\ndimension: 3\nbounds: {lo: [-3, -3, -3], hi: [3, 3, 3]}\ntarget: [2.5, 0, 0]\n"
        "obstacles:\n  - {name: crate, type: box, center: [0, 0, 0], size: [1, 1, 1], "
        "rotation: {axis: " +
        std::string(axis) + ", angle: 0.5}}\n";
    const EnvironmentSpec spec = parseEnvironment(text, "tiny.yaml");
    const Eigen::Quaterniond q = spec.solids[0].rotation;
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << axis;
    EXPECT_NEAR(Eigen::AngleAxisd(q).angle(), 0.5, 1e-14) << axis;
  }
}

TEST(EnvironmentLoader3d, ReadsRotationsSizesAndMeshes) {
  const EnvironmentSpec room = loadEnvironment(kMaps + "room_3d.yaml");
  const SolidSpec& crate = room.solids[2];
  EXPECT_EQ(crate.name, "crate");
  EXPECT_EQ(crate.kind, SolidKind::kBox);
  EXPECT_NEAR((crate.halfExtents - Eigen::Vector3d(0.4, 0.3, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR(crate.rotation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()))),
              0, 1e-12);
  EXPECT_EQ(crate.line, 12);
  EXPECT_DOUBLE_EQ(room.vehicleRadius, 0.1);
  EXPECT_DOUBLE_EQ(*room.controller.barrierWidth, 0.5);

  const EnvironmentSpec m = loadEnvironment(kMaps + "mesh_3d.yaml");
  const SolidSpec& ico = m.solids[0];
  ASSERT_EQ(ico.kind, SolidKind::kMesh);
  ASSERT_TRUE(ico.mesh);
  EXPECT_EQ(ico.mesh->triangles.size(), 20u);
  EXPECT_TRUE(ico.mesh->closed);
  EXPECT_TRUE(ico.mesh->convex);
  for (const auto& v : ico.mesh->vertices)
    EXPECT_NEAR(v.norm(), 0.8, 1e-7);  // scaled (assimp reads floats)
  // The field sees the mesh: the centre is inside, at depth the inradius.
  const ObstacleField field(m.solids, 0.0);
  const double inradius = 0.8 * 0.7946544722917661;  // of a regular icosahedron, R = 1
  EXPECT_NEAR(field.clearance(Eigen::Vector3d::Zero()).distance, -inradius, 1e-7);
  EXPECT_EQ(m.solids[1].kind, SolidKind::kCapsule);
  EXPECT_DOUBLE_EQ(m.solids[1].length, 1.2);
}

struct Refusal {
  const char* fixture;
  int line;
  const char* field;
  const char* reason;  // a part of the reason
};

const Refusal kRefusals[] = {
    {"circle_in_3d", 6, "obstacles[0].type", "2-D obstacle type"},
    {"point_2d_in_3d", 6, "obstacles[0].center", "2-D point"},
    {"start_2d", 6, "starts[0].position", "2-D point"},
    {"start_in_obstacle", 8, "starts[0].position", "inside obstacle 'ball'"},
    {"target_in_obstacle", 4, "target", "inside obstacle 'post'"},
    {"start_outside_bounds", 6, "starts[0].position", "outside bounds"},
    {"mesh_missing", 6, "obstacles[0].file", "not found"},
    {"mesh_empty", 6, "obstacles[0].file", "empty"},
    {"mesh_not_closed", 6, "obstacles[0].file", "not closed"},
    {"mesh_nan", 6, "obstacles[0].file", "non-finite"},
    {"mesh_wrong_extension", 6, "obstacles[0].file", ".obj or .stl"},
    {"zero_axis", 6, "obstacles[0].rotation.axis", "must not be zero"},
    {"zero_quaternion", 6, "obstacles[0].quaternion", "non-zero"},
    {"nan_radius", 6, "obstacles[0].radius", ""},
    {"dimension_4", 2, "dimension", "must be 2 or 3"},
    {"coordinate_too_large", 6, "obstacles[0].center[2]", "coordinates must lie"},
    {"box_both_sizes", 6, "obstacles[0].half_extents", "not both"},
    {"duplicate_name", 7, "obstacles[1].name", "duplicate"},
    {"sphere_3d_in_2d", 5, "obstacles[0].type", "3-D obstacle type"},
    {"start_3d_in_2d", 5, "starts[0].position", "dimension: 3"},
};

// Loads a map file as the CLI would: by its dimension.
void loadAny(const std::string& file) {
  if (loadEnvironment(file).dimension() == 3) {
    loadEnvironment(file);
  } else {
    loadEnvironment(file);
  }
}

TEST(EnvironmentLoader3d, EveryFixtureIsRefusedWithFileLineFieldReason) {
  for (const Refusal& r : kRefusals) {
    const std::string file = kBad + r.fixture + ".yaml";
    std::string message = "(accepted)";
    try {
      loadAny(file);
    } catch (const FileError& e) {
      message = e.what();
    }
    const std::string head = file + ":" + std::to_string(r.line) + ": " + r.field + ": ";
    EXPECT_EQ(message.rfind(head, 0), 0u) << r.fixture << ": " << message;
    EXPECT_NE(message.find(r.reason, head.size()), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_GT(message.size(), head.size()) << message;
  }
}

}  // namespace
}  // namespace hb
