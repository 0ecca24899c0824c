// Map validation: the documented ranges of environments/map_limits.hpp. Every
// reproducer under tests/maps/ is refused with its one line `FILE:LINE: FIELD: reason` (and
// through the executable with exit 2, one line, no crash); every limit is enforced at its edge;
// and what the loader still accepts at the edges (the smallest radius, the most vertices,
// collinear vertices, 1000 disks) goes through check-env without crashing or hanging.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "environments/environment_loader.hpp"
#include "environments/map_limits.hpp"
#include "tests/test_support.hpp"

namespace {

using hb::EnvironmentError;
namespace fs = std::filesystem;
namespace lim = hb::map_limits;

std::string fixture(const std::string& name) {
  return hb::testing::sourcePath("tests/maps/") + name;
}

// The message of loading `path`, or "" if it loads.
std::string refusal(const std::string& path) {
  try {
    hb::loadEnvironment(path);
  } catch (const EnvironmentError& e) {
    return e.what();
  }
  return "";
}

std::string parseRefusal(const std::string& yaml) {
  try {
    hb::parseEnvironment(yaml, "maps/x.yaml");
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.what();
  }
  return "";
}

const std::string kHead =
    "name: t\n"
    "bounds: {lo: [-5, -5], hi: [5, 5]}\n"
    "target: [3, 0]\n";

// ---- The reproducers --------------------------------------------------------------------------

struct Reproducer {
  std::string file;
  std::string message;  // after "PATH:"
};

class MapReproducer : public ::testing::TestWithParam<Reproducer> {};

TEST_P(MapReproducer, LoaderRefusesWithFileLineField) {
  const Reproducer& r = GetParam();
  EXPECT_EQ(refusal(fixture(r.file)), fixture(r.file) + ":" + r.message);
}

// Through the executable: exit 2 and the same single line, for check-env and for simulate
// (which must also write nothing).
TEST_P(MapReproducer, CheckEnvAndRunExitTwoWithOneLine) {
  const Reproducer& r = GetParam();
  const std::string want = fixture(r.file) + ":" + r.message + "\n";
  const auto check = hb::testing::run("check-env " + fixture(r.file));
  EXPECT_EQ(check.code, 2) << check.out;
  // As printed: one line, cut at 199 characters (a long checkout path can make it longer).
  const auto printed = [&](const std::string& head) {
    return hb::printableLine(head + want.substr(0, want.size() - 1)) + "\n";
  };
  EXPECT_EQ(check.out, printed("hybridbench check-env: error: "));
  const fs::path out = hb::testing::tempPath("map_validation", r.file);
  const auto run =
      hb::testing::run("simulate --env " + fixture(r.file) + " --start 0,0 --out " + out.string());
  EXPECT_EQ(run.code, 2) << run.out;
  EXPECT_EQ(run.out, printed("hybridbench simulate: error: "));
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, MapReproducer,
    ::testing::Values(
        Reproducer{"far_disk.yaml",
                   "7: obstacles[0].center[0]: coordinates must lie in [-1000000, 1000000] m (got "
                   "1e+200)"},
        Reproducer{"far_polygon.yaml",
                   "8: obstacles[0].vertices[1][0]: coordinates must lie in [-1000000, 1000000] m "
                   "(got 1e+200)"},
        Reproducer{"outside_disk.yaml",
                   "7: obstacles[0]: obstacle 'd' lies wholly outside bounds [-1, -1] - [1, 1]"},
        Reproducer{"dotdot_name.yaml",
                   "6: obstacles[0].name: must be a name of 1-64 letters, digits, '_', '-', "
                   "'.', starting with a letter or digit (got \"..\")"},
        Reproducer{"huge_barrier.yaml",
                   "9: controller.barrier_width: must be in [0.005831, 58.31] m "
                   "(0.001-10 workspace diagonals) (got 4294967296)"},
        Reproducer{"tiny_radius.yaml",
                   "6: obstacles[0].radius: must be in [1e-06, 2000000] m (got 1e-300)"},
        Reproducer{"collinear_polygon.yaml",
                   "10: obstacles[0].vertices: polygon is degenerate: area 3e-09 < 1e-09 x "
                   "extent^2 (collinear vertices?)"},
        Reproducer{"duplicate_vertex.yaml",
                   "9: obstacles[0].vertices: polygon is not simple: vertices 1 and 2 "
                   "coincide"},
        // the workspace disk.
        Reproducer{"workspace_outside_bounds.yaml",
                   "5: workspace: disk at [1, 0] of radius 4.5 does not lie inside bounds [-5, "
                   "-5] - [5, 5]"},
        Reproducer{"workspace_zero_radius.yaml", "5: workspace.radius: must be > 0 (got 0)"},
        Reproducer{"workspace_bad_type.yaml",
                   "5: workspace.type: unknown workspace type \"box\" (allowed: circle)"},
        Reproducer{"workspace_obstacle_outside.yaml",
                   "9: obstacles[1]: obstacle 'b' does not lie inside the workspace disk at [0, "
                   "0] of radius 4"},
        Reproducer{"workspace_start_outside.yaml",
                   "8: starts[1].position: [4.5, 4.5] lies outside the workspace disk at [0, 0] "
                   "(distance 6.363961031 > radius 5 - vehicle_radius 0)"},
        Reproducer{"workspace_target_outside.yaml",
                   "4: target: [0, 3.8] lies outside the workspace disk at [0, 0] (distance 3.8 "
                   "> radius 4 - vehicle_radius 0.5)"}),
    [](const auto& info) {
      const std::string& f = info.param.file;
      return f.substr(0, f.find('.'));
    });

// ---- Each limit at its edge -------------------------------------------------------------------

TEST(Limits, CoordinatesAndWorkspace) {
  EXPECT_EQ(parseRefusal("name: t\nbounds: {lo: [-1000001, 0], hi: [1, 1]}\n"),
            "maps/x.yaml:2: bounds.lo[0]: coordinates must lie in [-1000000, 1000000] m (got "
            "-1000001)");
  EXPECT_EQ(parseRefusal("name: t\nbounds: {lo: [-1e6, -1e6], hi: [1e6, 1e6]}\ntarget: [0, 0]\n"
                         "controller: {barrier_width: 3000}\n"),
            "");
  EXPECT_EQ(parseRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 0.0001]}\n"),
            "maps/x.yaml:2: bounds: hi[1] - lo[1] = 0.0001 must be >= 0.001 m");
  EXPECT_EQ(parseRefusal(kHead + "starts:\n  - {name: s, position: [0, 2e6]}\n"),
            "maps/x.yaml:5: starts[0].position[1]: coordinates must lie in [-1000000, 1000000] m "
            "(got 2000000)");
}

TEST(Limits, ObstacleSizes) {
  const std::string obs = kHead + "obstacles:\n";
  EXPECT_EQ(parseRefusal(obs + "  - {name: a, type: circle, center: [0, 0], radius: 1e-7}\n"),
            "maps/x.yaml:5: obstacles[0].radius: must be in [1e-06, 2000000] m (got 1e-07)");
  EXPECT_EQ(parseRefusal(obs + "  - {name: a, type: circle, center: [0, 0], radius: 1e-6}\n"), "");
  EXPECT_EQ(parseRefusal(obs + "  - {name: a, type: box, center: [0, 0], size: [3e6, 1]}\n"),
            "maps/x.yaml:5: obstacles[0].size[0]: must be in [1e-06, 2000000] m (got 3000000)");
  EXPECT_EQ(
      parseRefusal(obs +
                   "  - {name: a, type: box, center: [0, 0], size: [1, 1], angle_deg: 1e9}\n"),
      "maps/x.yaml:5: obstacles[0].angle_deg: must be in [-360, 360] degrees (got 1000000000)");
  EXPECT_EQ(parseRefusal(
                obs + "  - {name: a, type: polygon, vertices: [[0, 0], [1e-7, 0], [0, 1e-7]]}\n"),
            "maps/x.yaml:5: obstacles[0].vertices: polygon is too small: extent 1e-07 m < 1e-06 m");
}

TEST(Limits, ObstaclesMustOverlapTheWorkspace) {
  const std::string obs = kHead + "obstacles:\n";
  // Touching the edge from outside counts as overlapping (closed sets); a hair beyond does not.
  EXPECT_EQ(parseRefusal(obs + "  - {name: a, type: circle, center: [6, 0], radius: 1}\n"), "");
  EXPECT_EQ(parseRefusal(obs + "  - {name: a, type: circle, center: [6.001, 0], radius: 1}\n"),
            "maps/x.yaml:5: obstacles[0]: obstacle 'a' lies wholly outside bounds [-5, -5] - [5, "
            "5]");
  // A rotated box whose bounding box reaches into the corner but which itself does not.
  EXPECT_EQ(parseRefusal(
                obs + "  - {name: b, type: box, center: [5.6, 5.6], size: [2.5, 0.2], angle_deg: "
                      "-45}\n"),
            "maps/x.yaml:5: obstacles[0]: obstacle 'b' lies wholly outside bounds [-5, -5] - [5, "
            "5]");
  EXPECT_EQ(parseRefusal(
                obs + "  - {name: b, type: box, center: [5.6, 5.6], size: [2.5, 0.2], angle_deg: "
                      "45}\n"),
            "");
  // A polygon around the whole workspace overlaps it, though no vertex is inside.
  EXPECT_EQ(
      parseRefusal(obs + "  - {name: p, type: polygon, vertices: [[-9, -9], [9, -9], [9, 9], [-9, "
                         "9]]}\n"),
      "");
  EXPECT_EQ(
      parseRefusal(obs + "  - {name: p, type: polygon, vertices: [[6, 6], [9, 6], [9, 9]]}\n"),
      "maps/x.yaml:5: obstacles[0]: obstacle 'p' lies wholly outside bounds [-5, -5] - [5, "
      "5]");
}

// The workspace disk: radius finite and > 0, inside the (closed) bounds; obstacles,
// target, starts and start regions inside it, positions by the vehicle radius.
TEST(Limits, WorkspaceDisk) {
  const std::string head = "name: t\nbounds: {lo: [-5, -5], hi: [5, 5]}\ntarget: [3, 0]\n";
  const std::string disk = "workspace: {type: circle, center: [0, 0], radius: 5}\n";
  EXPECT_EQ(parseRefusal(head + disk), "");  // touching the bounds is inside
  EXPECT_EQ(parseRefusal(head + "workspace: {type: circle, center: [0, 0], radius: .inf}\n"),
            "maps/x.yaml:4: workspace.radius: must be a finite number (got .inf)");
  EXPECT_EQ(parseRefusal(head + "workspace: {type: circle, center: [0, 0], radius: -1}\n"),
            "maps/x.yaml:4: workspace.radius: must be > 0 (got -1)");
  EXPECT_EQ(parseRefusal(head + "workspace: {type: circle, center: [0, 0]}\n"),
            "maps/x.yaml:4: workspace.radius: missing required field");
  EXPECT_EQ(
      parseRefusal(head + "workspace: {type: circle, center: [0, 0], radius: 5, angle_deg: 3}\n"),
      "maps/x.yaml:4: workspace.angle_deg: unknown key (allowed: type, center, radius)");
  // On the circle is inside; a start on it with a vehicle radius is not.
  EXPECT_EQ(parseRefusal(head + disk + "starts:\n  - {name: s, position: [0, -5]}\n"), "");
  EXPECT_EQ(parseRefusal(head + "vehicle_radius: 0.1\n" + disk +
                         "starts:\n  - {name: s, position: [0, -5]}\n"),
            "maps/x.yaml:7: starts[0].position: [0, -5] lies outside the workspace disk at [0, 0] "
            "(distance 5 > radius 5 - vehicle_radius 0.1)");
  // An obstacle touching the circle from inside is accepted; one a hair across is not.
  EXPECT_EQ(parseRefusal(head + disk +
                         "obstacles:\n  - {name: a, type: circle, center: [4, 0], radius: 1}\n"),
            "");
  EXPECT_EQ(parseRefusal(head + disk +
                         "obstacles:\n  - {name: a, type: circle, center: [4, 0], radius: 1.01}\n"),
            "maps/x.yaml:6: obstacles[0]: obstacle 'a' does not lie inside the workspace disk at "
            "[0, 0] of radius 5");
  // A start region with a corner outside the disk.
  EXPECT_EQ(parseRefusal(head + disk +
                         "start_regions:\n  - {name: r, lo: [-4, -4], hi: [0, 0], count: 3}\n"),
            "maps/x.yaml:6: start_regions[0]: [-4, -4] lies outside the workspace disk at [0, 0] "
            "(distance 5.656854249 > radius 5 - vehicle_radius 0)");
  const hb::EnvironmentSpec spec = hb::parseEnvironment(head + disk, "maps/x.yaml");
  ASSERT_TRUE(spec.workspaceDisk.has_value());
  EXPECT_EQ(spec.workspaceDisk->radius, 5.0);
  EXPECT_EQ(spec.workspaceDisk->line, 4);
  EXPECT_FALSE(hb::parseEnvironment(head, "maps/x.yaml").workspaceDisk.has_value());
}

TEST(Limits, ControllerAndVehicle) {
  EXPECT_EQ(parseRefusal(kHead + "vehicle_radius: 15\n"),
            "maps/x.yaml:4: vehicle_radius: must be in [0, 14.14213562] (up to the workspace "
            "diagonal) (got 15)");
  EXPECT_EQ(parseRefusal(kHead + "controller: {barrier_width: 0.01}\n"),
            "maps/x.yaml:4: controller.barrier_width: must be in [0.01414, 141.4] m "
            "(0.001-10 workspace diagonals) (got 0.01)");
  // The default width (1) must suit the workspace too.
  EXPECT_EQ(parseRefusal("name: t\nbounds: {lo: [0, 0], hi: [0.05, 0.05]}\ntarget: [0, 0]\n"),
            "maps/x.yaml:1: controller.barrier_width: missing, and the default 1 is outside "
            "[7.071e-05, 0.7071] m (0.001-10 workspace diagonals): give one");
  EXPECT_EQ(parseRefusal("name: t\nbounds: {lo: [0, 0], hi: [0.05, 0.05]}\ntarget: [0, 0]\n"
                         "controller: {barrier_width: 0.01}\n"),
            "");
  EXPECT_EQ(parseRefusal(kHead + "controller: {mu: 2000}\n"),
            "maps/x.yaml:4: controller.mu: must be in [1, 1000] (got 2000)");
  EXPECT_EQ(parseRefusal(kHead + "controller: {mu: 1.1, lambda: 0.2}\n"),
            "maps/x.yaml:4: controller.lambda: mu - lambda must be > 1 (mu 1.1, lambda 0.2)");
  EXPECT_EQ(parseRefusal(kHead + "controller: {mu: 1.1, lambda: 0.09, gamma: 1e13}\n"),
            "maps/x.yaml:4: controller.gamma: must be in [0, 1e+12] (got 1e+13)");
}

// A list of `n` copies of `item` in flow style.
std::string repeated(const std::string& item, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? ", " : "") + item;
  return out + "]";
}

TEST(Limits, CountsAreCheckedBeforeTheItemsAreRead) {
  EXPECT_EQ(parseRefusal(kHead + "obstacles: " + repeated("1", lim::kMaxObstacles + 1) + "\n"),
            "maps/x.yaml:4: obstacles: at most 10000 obstacles (got 10001)");
  EXPECT_EQ(parseRefusal(kHead + "starts: " + repeated("1", lim::kMaxStarts + 1) + "\n"),
            "maps/x.yaml:4: starts: at most 10000 starts (got 10001)");
  EXPECT_EQ(
      parseRefusal(kHead + "start_regions: " + repeated("1", lim::kMaxStartRegions + 1) + "\n"),
      "maps/x.yaml:4: start_regions: at most 1000 start regions (got 1001)");
  EXPECT_EQ(parseRefusal(kHead + "obstacles:\n  - {name: p, type: polygon, vertices: " +
                         repeated("[0, 0]", lim::kMaxPolygonVertices + 1) + "}\n"),
            "maps/x.yaml:5: obstacles[0].vertices: at most 256 vertices (got 257)");
  EXPECT_EQ(parseRefusal(kHead +
                         "start_regions:\n  - {name: r, lo: [0, 0], hi: [1, 1], count: 100001}\n"),
            "maps/x.yaml:5: start_regions[0].count: must be <= 100000 (got 100001)");
}

TEST(Limits, TotalVerticesOverAllPolygons) {
  // 79 polygons of 256 vertices each would pass one by one; all together they exceed the map's
  // total. Built as thin disjoint fans: 255 points on an arc plus the centre.
  std::string yaml = kHead + "obstacles:\n";
  const std::size_t perPolygon = lim::kMaxPolygonVertices;
  const std::size_t polygons = lim::kMaxTotalVertices / perPolygon + 1;
  for (std::size_t p = 0; p < polygons; ++p) {
    const double cx = -4.5 + 0.11 * static_cast<double>(p);
    yaml += "  - {name: p" + std::to_string(p) + ", type: polygon, vertices: [[" +
            std::to_string(cx) + ", -4]";
    for (std::size_t k = 0; k + 1 < perPolygon; ++k) {
      const double a = 1.4 + 0.3 * static_cast<double>(k) / static_cast<double>(perPolygon);
      yaml += ", [" + std::to_string(cx + 0.03 * std::cos(a)) + ", " +
              std::to_string(-4 + 3 * std::sin(a)) + "]";
    }
    yaml += "]}\n";
  }
  const std::string m = parseRefusal(yaml);
  EXPECT_EQ(m, "maps/x.yaml:" + std::to_string(4 + polygons) + ": obstacles[" +
                   std::to_string(polygons - 1) +
                   "].vertices: the map's polygons and parts have more than 20000 vertices in "
                   "all");
}

TEST(Limits, NamesAreSafeInFilePaths) {
  const std::string reason =
      "must be a name of 1-64 letters, digits, '_', '-', '.', starting with a letter or digit (got "
      "\"";
  EXPECT_EQ(parseRefusal("name: ..\n"), "maps/x.yaml:1: name: " + reason + "..\")");
  EXPECT_EQ(parseRefusal("name: .hidden\n"), "maps/x.yaml:1: name: " + reason + ".hidden\")");
  EXPECT_EQ(parseRefusal("name: a/b\n"), "maps/x.yaml:1: name: " + reason + "a/b\")");
  EXPECT_EQ(parseRefusal("name: " + std::string(65, 'a') + "\n"),
            "maps/x.yaml:1: name: " + reason + std::string(40, 'a') + "...\")");
  EXPECT_EQ(parseRefusal(kHead + "starts:\n  - {name: ../s, position: [0, 0]}\n"),
            "maps/x.yaml:5: starts[0].name: " + reason + "../s\")");
  EXPECT_EQ(parseRefusal("name: " + std::string(64, 'a') + "\n"),
            "maps/x.yaml:1: bounds: missing required field");
  EXPECT_EQ(parseRefusal("name: a.b-c_9\n"), "maps/x.yaml:1: bounds: missing required field");
}

TEST(Limits, MessagesAreOnePrintableLine) {
  // A control byte in a name is echoed escaped; a long binary key is clipped.
  const std::string m = parseRefusal("name: \"a\\x01b\"\n");
  EXPECT_NE(m.find("a\\x01b"), std::string::npos) << m;
  for (const char c : m) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << m;
  const std::string longKey = parseRefusal(kHead + std::string(2000, 'k') + ": 1\n");
  EXPECT_LT(longKey.size(), 250u) << longKey;
}

TEST(Limits, FileSize) {
  const fs::path p = hb::testing::tempPath("map_validation", "big.yaml");
  {
    std::ofstream out(p, std::ios::binary);
    const std::string comment = "#" + std::string(1023, 'x') + "\n";
    for (std::size_t k = 0; k <= hb::kMaxFileBytes / comment.size(); ++k) out << comment;
  }
  EXPECT_EQ(refusal(p.string()),
            p.string() + ": (file): larger than 16777216 bytes (the limit for this file)");
  fs::remove(p);
}

// ---- Accepted edge cases go through check-env ---------------------------------------------------

std::string writeMap(const std::string& name, const std::string& yaml) {
  const fs::path p = hb::testing::tempPath("map_validation", name + ".yaml");
  std::ofstream(p) << yaml;
  return p.string();
}

TEST(AcceptedEdges, CheckEnvFinishesOnDegenerateButValidInput) {
  // The smallest disk, a box at the largest angle, a square with collinear and nearly
  // coincident (but distinct at the tolerance) vertices, and a star of the most vertices.
  std::string star = "[";
  for (std::size_t k = 0; k < lim::kMaxPolygonVertices; ++k) {
    const double a = 2 * M_PI * static_cast<double>(k) / lim::kMaxPolygonVertices;
    const double r = k % 2 ? 0.9 : 1.0;
    star += (k ? ", [" : "[") + std::to_string(-2 + r * std::cos(a)) + ", " +
            std::to_string(2.5 + r * std::sin(a)) + "]";
  }
  star += "]";
  const std::string path = writeMap(
      "edges", kHead +
                   "controller: {barrier_width: 0.2}\nobstacles:\n"
                   "  - {name: dot, type: circle, center: [0, 0], radius: 1e-6}\n"
                   "  - {name: b, type: box, center: [0, -3], size: [1, 0.5], angle_deg: 360}\n"
                   "  - {name: sq, type: polygon, vertices: [[2, 2], [2.5, 2], [3, 2], [3, 3], "
                   "[2.000001, 3], [2, 3]]}\n"
                   "  - {name: star, type: polygon, vertices: " +
                   star + "}\n");
  ASSERT_EQ(refusal(path), "");
  const auto r = hb::testing::run("check-env " + path);
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.out;
  EXPECT_NE(r.out.find("obstacles: 4"), std::string::npos) << r.out;
  fs::remove(path);
}

// A seeded 1000-disk forest (scripts/forest_map.py 1000 --seed 1): accepted by the loader, and
// check-env decides on it (either way) without crashing. Timing is measured by hand, not here.
TEST(AcceptedEdges, ThousandDiskForestIsHandled) {
  const std::string path = fixture("forest1000.yaml");
  ASSERT_EQ(refusal(path), "");
  EXPECT_EQ(hb::loadEnvironment(path).obstacles.size(), 1000u);
  const auto r = hb::testing::run("check-env " + path);
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.out.substr(0, 500);
  EXPECT_NE(r.out.find("obstacles: 1000"), std::string::npos);
  EXPECT_NE(r.out.find("hybrid two-region construction"), std::string::npos);
}

}  // namespace
