// Environment files: every shipped map loads with its expected contents, and every kind of bad
// input is refused with one line `FILE:LINE: FIELD: reason` naming the right line and field (the
// polygon geometry has its own tests, tests/test_geometry_*.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "environments/environment_loader.hpp"
#include "geometry/polygon.hpp"
#include "geometry/segment.hpp"
#include "tests/test_support.hpp"

namespace {

using hb::EnvironmentError;
using hb::EnvironmentSpec;
using hb::ObstacleKind;
using hb::Point2;
using Polygon = std::vector<Point2>;

// Shipped maps live in environments/maps/; the fixtures that the hybrid construction must
// refuse (touching_pair, bad_trap) or that exercise close obstacles (close_pair) in tests/maps/.
std::string mapPath(const std::string& name) {
  const bool fixture =
      name == "close_pair.yaml" || name == "touching_pair.yaml" || name == "bad_trap.yaml";
  return hb::testing::sourcePath((fixture ? "tests/maps/" : "environments/maps/") + name);
}

// ---- Geometry used only by the checks ----------------------------------------------------------

// Distance between two disjoint polygons (neither inside the other): the closest pair of points
// always involves a vertex of one and an edge of the other.
double polygonDistance(const Polygon& p, const Polygon& q) {
  double best = INFINITY;
  for (int pass = 0; pass < 2; ++pass) {
    const Polygon& a = pass ? q : p;
    const Polygon& b = pass ? p : q;
    for (const Point2& v : a) {
      for (std::size_t i = 0; i < b.size(); ++i) {
        best = std::min(best, hb::pointSegmentDistance(v, b[i], b[(i + 1) % b.size()]));
      }
    }
  }
  return best;
}

Polygon boxOutline(const hb::ObstacleSpec& ob) {
  const double c = std::cos(ob.angle), s = std::sin(ob.angle);
  Polygon out;
  for (const Point2& corner : {Point2(-1, -1), Point2(1, -1), Point2(1, 1), Point2(-1, 1)}) {
    const Point2 local = corner.cwiseProduct(ob.halfExtents);
    out.push_back(ob.center + Point2(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  }
  return out;
}

Polygon outlineOf(const hb::ObstacleSpec& ob) {
  return ob.kind == ObstacleKind::kBox ? boxOutline(ob) : ob.vertices;
}

// ---- Shipped maps ------------------------------------------------------------------------------

struct MapCounts {
  std::string file;
  std::size_t obstacles, starts, regions;
};

class ShippedMap : public ::testing::TestWithParam<MapCounts> {};

TEST_P(ShippedMap, LoadsWithExpectedCounts) {
  const MapCounts& want = GetParam();
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath(want.file));
  EXPECT_EQ(spec.name + ".yaml", want.file);
  EXPECT_EQ(spec.file, mapPath(want.file));
  EXPECT_FALSE(spec.description.empty());
  EXPECT_EQ(spec.obstacles.size(), want.obstacles);
  EXPECT_EQ(spec.starts.size(), want.starts);
  EXPECT_EQ(spec.startRegions.size(), want.regions);
  for (const hb::ObstacleSpec& ob : spec.obstacles) EXPECT_GT(ob.line, 0) << ob.name;
  for (const hb::NamedStart& s : spec.starts) EXPECT_GT(s.line, 0) << s.name;
}

INSTANTIATE_TEST_SUITE_P(
    Maps, ShippedMap,
    ::testing::Values(MapCounts{"paper_ex52.yaml", 1, 5, 0},
                      MapCounts{"hysteresis_rl.yaml", 1, 5, 0},
                      MapCounts{"sphere_world.yaml", 4, 8, 0}, MapCounts{"forest20.yaml", 22, 5, 1},
                      MapCounts{"clutter.yaml", 4, 3, 1}, MapCounts{"reis_disk.yaml", 1, 5, 0},
                      MapCounts{"narrow_gap.yaml", 2, 3, 0}, MapCounts{"sphere_disk.yaml", 4, 6, 0},
                      MapCounts{"u_trap.yaml", 1, 3, 1}, MapCounts{"close_pair.yaml", 2, 1, 0},
                      MapCounts{"touching_pair.yaml", 2, 1, 0},
                      MapCounts{"bad_trap.yaml", 1, 2, 0}),
    [](const auto& info) {
      const std::string& f = info.param.file;
      return f.substr(0, f.find('.'));
    });

TEST(ShippedMaps, PaperExample52MatchesThePaper) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("paper_ex52.yaml"));
  EXPECT_EQ(spec.target, Point2(3, 0));
  ASSERT_EQ(spec.obstacles.size(), 1u);
  EXPECT_EQ(spec.obstacles[0].kind, ObstacleKind::kCircle);
  EXPECT_EQ(spec.obstacles[0].center, Point2(1, 0));
  EXPECT_DOUBLE_EQ(spec.obstacles[0].radius, 1 / (20 * std::sqrt(2.0)));
  EXPECT_EQ(spec.boundsLo, Point2(-1, -1.5));
  EXPECT_EQ(spec.boundsHi, Point2(4, 1.5));
  const std::vector<std::pair<std::string, Point2>> starts = {{"x0_0", {0, -0.01}},
                                                              {"x0_1", {0.1, 0.05}},
                                                              {"x0_2", {0.824, 0.1}},
                                                              {"x0_4", {0, 0.2}},
                                                              {"x0_5", {0.2, 0}}};
  ASSERT_EQ(spec.starts.size(), starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    EXPECT_EQ(spec.starts[i].name, starts[i].first);
    EXPECT_EQ(spec.starts[i].position, starts[i].second);
  }
  EXPECT_EQ(spec.controller.mu, 1.1);
  EXPECT_EQ(spec.controller.lambda, 0.09);
  EXPECT_EQ(spec.controller.gamma, 0.5);
  EXPECT_EQ(spec.controller.barrierWidth, 1.0);
  EXPECT_FALSE(spec.controller.wedgeHalfAngle.has_value());
}

TEST(ShippedMaps, HysteresisStartsOnTheBoundaryAreAccepted) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("hysteresis_rl.yaml"));
  EXPECT_EQ(spec.obstacles[0].center, Point2(1.5, 0));
  EXPECT_EQ(spec.obstacles[0].radius, 0.75);
  EXPECT_EQ(spec.target, Point2(3, 0));  // on the box's right edge: bounds are closed
  for (const hb::NamedStart& s : spec.starts) EXPECT_EQ(s.position.x(), 0) << s.name;
  EXPECT_EQ(spec.controller.barrierWidth, 0.5);
}

TEST(ShippedMaps, SphereWorldStartsLieOnTheCircleOfRadiusSix) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("sphere_world.yaml"));
  EXPECT_EQ(spec.target, Point2(0, 0));
  for (const hb::ObstacleSpec& ob : spec.obstacles) EXPECT_EQ(ob.radius, 0.5);
  for (std::size_t k = 0; k < spec.starts.size(); ++k) {
    const double a = static_cast<double>(k) * std::numbers::pi / 4;
    EXPECT_NEAR((spec.starts[k].position - 6 * Point2(std::cos(a), std::sin(a))).norm(), 0, 1e-12)
        << spec.starts[k].name;
  }
}

// The forest promises disjoint barrier supports of width 0.5 with room to spare.
TEST(ShippedMaps, ForestDisksAreSmallInsideTheirBoxAndWellSeparated) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("forest20.yaml"));
  EXPECT_EQ(spec.target, Point2(10, 0));
  for (const hb::ObstacleSpec& ob : spec.obstacles) {
    EXPECT_EQ(ob.kind, ObstacleKind::kCircle);
    EXPECT_GE(ob.radius, 0.2) << ob.name;
    EXPECT_LE(ob.radius, 0.35) << ob.name;
    EXPECT_GE(ob.center.x() - ob.radius, 1) << ob.name;
    EXPECT_LE(ob.center.x() + ob.radius, 9) << ob.name;
    EXPECT_GE(ob.center.y() - ob.radius, -4) << ob.name;
    EXPECT_LE(ob.center.y() + ob.radius, 4) << ob.name;
  }
  for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
    for (std::size_t j = i + 1; j < spec.obstacles.size(); ++j) {
      const auto &a = spec.obstacles[i], &b = spec.obstacles[j];
      EXPECT_GE((a.center - b.center).norm() - a.radius - b.radius, 1.2) << a.name << " " << b.name;
    }
  }
  for (const hb::NamedStart& s : spec.starts) EXPECT_EQ(s.position.x(), 0) << s.name;
}

TEST(ShippedMaps, ClutterShapesAreWellSeparatedAndDecomposed) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("clutter.yaml"));
  const auto& obs = spec.obstacles;
  ASSERT_EQ(obs.size(), 4u);
  EXPECT_EQ(obs[0].kind, ObstacleKind::kBox);
  EXPECT_NEAR(obs[0].angle, std::numbers::pi / 6, 1e-15);
  EXPECT_EQ(obs[0].halfExtents, Point2(0.5, 0.3));
  EXPECT_EQ(obs[1].kind, ObstacleKind::kBox);
  EXPECT_EQ(obs[2].kind, ObstacleKind::kPolygon);
  EXPECT_EQ(obs[2].convexParts.size(), 1u);  // convex pentagon: itself
  EXPECT_EQ(obs[3].kind, ObstacleKind::kPolygon);
  EXPECT_EQ(obs[3].convexParts.size(), 2u);  // the L: two rectangles after merging
  for (std::size_t i = 0; i < obs.size(); ++i) {
    for (std::size_t j = i + 1; j < obs.size(); ++j) {
      EXPECT_GE(polygonDistance(outlineOf(obs[i]), outlineOf(obs[j])), 1.2)
          << obs[i].name << " " << obs[j].name;
    }
  }
}

TEST(ShippedMaps, ClosePairParsesAndItsBarrierSupportsMeet) {
  const EnvironmentSpec spec = hb::loadEnvironment(mapPath("close_pair.yaml"));
  ASSERT_EQ(spec.obstacles.size(), 2u);
  const auto &a = spec.obstacles[0], &b = spec.obstacles[1];
  const double gap = (a.center - b.center).norm() - a.radius - b.radius;
  EXPECT_NEAR(gap, 0.3, 1e-12);
  EXPECT_LT(gap, 2 * *spec.controller.barrierWidth);
}

// ---- Refusals ----------------------------------------------------------------------------------

// Parses `yaml` as "maps/x.yaml", expecting the exact one-line message.
void expectRefusal(const std::string& yaml, const std::string& message) {
  try {
    hb::parseEnvironment(yaml, "maps/x.yaml");
    ADD_FAILURE() << "accepted, expected: " << message << "\n--- file:\n" << yaml;
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()), message) << "--- file:\n" << yaml;
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_EQ(e.file(), "maps/x.yaml");
  }
}

// A valid preamble of 4 lines; the lines below it in each case are numbered from 5.
const std::string kHead =
    "name: t\n"
    "bounds: {lo: [-5, -5], hi: [5, 5]}\n"
    "target: [3, 0]\n"
    "obstacles:\n";

TEST(Refusals, TheBriefsExampleMessage) {
  expectRefusal(
      "# a comment\n"
      "name: t\n"
      "bounds:\n"
      "  lo: [-5, -5]\n"
      "  hi: [5, 5]\n"
      "target: [3, 0]\n"
      "obstacles:\n"
      "  - {name: a, type: circle, center: [1, 0], radius: 0.1}\n"
      "  - {name: b, type: circle, center: [1, 1], radius: 0.1}\n"
      "  - name: c\n"
      "    type: circle\n"
      "    radius: -1\n"
      "    center: [0, 2]\n",
      "maps/x.yaml:12: obstacles[2].radius: must be > 0 (got -1)");
}

TEST(Refusals, UnknownKeysListTheAllowedOnes) {
  expectRefusal(
      "name: t\ncolour: red\n",
      "maps/x.yaml:2: colour: unknown key (allowed: name, description, bounds, target, "
      "vehicle_radius, obstacles, starts, start_regions, controller, vehicle, workspace)");
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: 1, angle_deg: 3}\n",
                "maps/x.yaml:5: obstacles[0].angle_deg: unknown key (allowed for a circle: name, "
                "type, center, radius)");
  expectRefusal(kHead + "starts:\n  - {name: s, position: [0, 0], q: 1}\n",
                "maps/x.yaml:6: starts[0].q: unknown key (allowed: name, position)");
  expectRefusal(kHead + "controller: {mu: 2, eta: 1}\n",
                "maps/x.yaml:5: controller.eta: unknown key (allowed: barrier_width, mu, lambda, "
                "gamma, wedge_half_angle_deg)");
  expectRefusal(kHead + "  - {name: a, type: hexagon}\n",
                "maps/x.yaml:5: obstacles[0].type: unknown obstacle type \"hexagon\" (allowed: "
                "circle, box, polygon)");
}

TEST(Refusals, DuplicateKeys) {
  expectRefusal("name: t\nname: u\n", "maps/x.yaml:2: name: duplicate key (first at line 1)");
}

TEST(Refusals, WrongTypes) {
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: \"0.5\"}\n",
                "maps/x.yaml:5: obstacles[0].radius: must be a number (got the string \"0.5\")");
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: [1]}\n",
                "maps/x.yaml:5: obstacles[0].radius: must be a number (got a list of 1 item)");
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: 1/(20*sqrt(2))}\n",
                "maps/x.yaml:5: obstacles[0].radius: must be a number (got 1/(20*sqrt(2)))");
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0, 2], radius: 1}\n",
                "maps/x.yaml:5: obstacles[0].center: must be a point [x, y] (got a list of 3 "
                "items; 3-D points need a map with dimension: 3)");
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]}\ntarget: 3\n",
                "maps/x.yaml:3: target: must be a point [x, y] (got 3)");
  expectRefusal("name: [a]\n", "maps/x.yaml:1: name: must be a string (got a list of 1 item)");
  expectRefusal("name: a b\n",
                "maps/x.yaml:1: name: must be a name of 1-64 letters, digits, '_', '-', '.', "
                "starting with a letter or digit (got \"a b\")");
  expectRefusal(kHead + "  {name: a}\n", "maps/x.yaml:5: obstacles: must be a list (got a map)");
  expectRefusal(kHead + "  - [1, 2]\n",
                "maps/x.yaml:5: obstacles[0]: must be a map (got a list "
                "of 2 items)");
  expectRefusal(kHead + "start_regions:\n  - {name: r, lo: [0, 0], hi: [1, 1], count: 2.5}\n",
                "maps/x.yaml:6: start_regions[0].count: must be an integer (got 2.5)");
  expectRefusal("- 1\n- 2\n",
                "maps/x.yaml:1: (root): must be a map with keys name, description, bounds, "
                "target, vehicle_radius, obstacles, starts, start_regions, controller, vehicle, "
                "workspace (got a "
                "list of 2 items)");
  expectRefusal("",
                "maps/x.yaml:1: (root): must be a map with keys name, description, bounds, "
                "target, vehicle_radius, obstacles, starts, start_regions, controller, vehicle, "
                "workspace (got "
                "null)");
}

TEST(Refusals, MissingRequiredFields) {
  expectRefusal("bounds: {lo: [0, 0], hi: [1, 1]}\n",
                "maps/x.yaml:1: name: missing required field");
  expectRefusal("name: t\ntarget: [0, 0]\n", "maps/x.yaml:1: bounds: missing required field");
  expectRefusal("name: t\nbounds: {lo: [0, 0]}\n",
                "maps/x.yaml:2: bounds.hi: missing required field");
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]}\n",
                "maps/x.yaml:1: target: missing required field");
  expectRefusal(kHead + "  - {name: a, center: [1, 0]}\n",
                "maps/x.yaml:5: obstacles[0].type: missing required field");
  expectRefusal(kHead + "  - {type: circle, center: [1, 0], radius: 1}\n",
                "maps/x.yaml:5: obstacles[0].name: missing required field");
  expectRefusal(kHead + "  - name: a\n    type: circle\n    center: [1, 0]\n",
                "maps/x.yaml:5: obstacles[0].radius: missing required field");
  // An empty value is blamed on its key's line, not on the next token's.
  expectRefusal(kHead + "  - name: a\n    type: circle\n    radius:\n    center: [1, 0]\n",
                "maps/x.yaml:7: obstacles[0].radius: must be a number (got null)");
}

TEST(Refusals, NonFiniteNumbers) {
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: .nan}\n",
                "maps/x.yaml:5: obstacles[0].radius: must be a finite number (got .nan)");
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]}\ntarget:\n  - -.inf\n  - 0\n",
                "maps/x.yaml:4: target[0]: must be a finite number (got -.inf)");
}

TEST(Refusals, SizesMustBePositive) {
  expectRefusal(kHead + "  - {name: a, type: circle, center: [1, 0], radius: 0}\n",
                "maps/x.yaml:5: obstacles[0].radius: must be > 0 (got 0)");
  expectRefusal(kHead + "  - {name: a, type: box, center: [1, 0], size: [1, 0]}\n",
                "maps/x.yaml:5: obstacles[0].size[1]: must be > 0 (got 0)");
  expectRefusal(kHead + "  - {name: a, type: box, center: [1, 0], size: 1}\n",
                "maps/x.yaml:5: obstacles[0].size: must be full sizes [width, height] (got 1)");
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]}\ntarget: [0, 0]\nvehicle_radius: -0.1\n",
                "maps/x.yaml:4: vehicle_radius: must be >= 0 (got -0.1)");
  expectRefusal(kHead + "controller: {barrier_width: 0}\n",
                "maps/x.yaml:5: controller.barrier_width: must be > 0 (got 0)");
  expectRefusal(kHead + "controller: {mu: 1}\n",
                "maps/x.yaml:5: controller.mu: must be > 1 (got 1)");
  expectRefusal(kHead + "controller: {wedge_half_angle_deg: 90}\n",
                "maps/x.yaml:5: controller.wedge_half_angle_deg: must be in (0, 45] degrees (got "
                "90)");
}

TEST(Refusals, BoundsNeedLoBelowHi) {
  expectRefusal("name: t\nbounds: {lo: [0, 1], hi: [2, 1]}\n",
                "maps/x.yaml:2: bounds: lo[1] = 1 must be < hi[1] = 1");
  expectRefusal(kHead + "start_regions:\n  - {name: r, lo: [2, 0], hi: [1, 1]}\n",
                "maps/x.yaml:6: start_regions[0]: lo[0] = 2 must be < hi[0] = 1");
}

TEST(Refusals, PolygonsMustHaveThreeVerticesAndBeSimple) {
  expectRefusal(kHead + "  - {name: p, type: polygon, vertices: [[0, 0], [1, 0]]}\n",
                "maps/x.yaml:5: obstacles[0].vertices: a polygon needs at least 3 vertices (got "
                "2)");
  expectRefusal(
      kHead + "  - {name: p, type: polygon, vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]}\n",
      "maps/x.yaml:5: obstacles[0].vertices: polygon is not simple: edge 0 (vertices "
      "0-1) and edge 2 (vertices 2-3) meet");
  expectRefusal(
      kHead + "  - {name: p, type: polygon, vertices: [[0, 0], [1, 0], [1, 0], [0, 1]]}\n",
      "maps/x.yaml:5: obstacles[0].vertices: polygon is not simple: vertices 1 and 2 "
      "coincide");
  expectRefusal(kHead + "  - {name: p, type: polygon, vertices: [[0, 0], [1, 0], [2, 0]]}\n",
                "maps/x.yaml:5: obstacles[0].vertices: polygon is not simple: edge 0 (vertices "
                "0-1) and edge 2 (vertices 2-0) meet");
  // Touching without crossing is not simple either: vertex 4 lies on edge 1.
  expectRefusal(kHead +
                    "  - name: p\n    type: polygon\n"
                    "    vertices: [[0, 0], [2, 0], [2, 2], [1, 2], [2, 1], [0, 2]]\n",
                "maps/x.yaml:7: obstacles[0].vertices: polygon is not simple: edge 1 (vertices "
                "1-2) and edge 3 (vertices 3-4) meet");
}

TEST(Refusals, GivenPartsMustTileThePolygon) {
  const std::string ell =
      "  - name: L\n    type: polygon\n"
      "    vertices: [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]\n";  // lines 5-7
  expectRefusal(kHead + ell + "    parts: [[[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]]\n",
                "maps/x.yaml:8: obstacles[0].parts[0]: part is not convex");
  expectRefusal(kHead + ell + "    parts: [[[0, 0], [2, 0], [2, 1], [0, 1]]]\n",
                "maps/x.yaml:8: obstacles[0].parts: parts do not cover the polygon (parts' area "
                "2, polygon area 3)");
  expectRefusal(kHead + ell +
                    "    parts:\n      - [[0, 0], [2, 0], [2, 1], [0, 1]]\n"
                    "      - [[0, 0], [1, 0], [1, 2], [0, 2]]\n",
                "maps/x.yaml:10: obstacles[0].parts[1]: part overlaps part 0 (area 1)");
  expectRefusal(kHead + ell + "    parts: [[[0, 0], [2, 0], [2, 2], [0, 2]]]\n",
                "maps/x.yaml:8: obstacles[0].parts[0]: part extends outside the polygon (area 1 "
                "outside)");
  expectRefusal(kHead + ell + "    parts: [[[0, 0], [1, 0]]]\n",
                "maps/x.yaml:8: obstacles[0].parts[0]: a polygon needs at least 3 vertices (got "
                "2)");
}

TEST(Refusals, DuplicateNames) {
  expectRefusal(kHead +
                    "  - {name: a, type: circle, center: [1, 0], radius: 0.1}\n"
                    "  - {name: a, type: circle, center: [2, 0], radius: 0.1}\n",
                "maps/x.yaml:6: obstacles[1].name: duplicate name \"a\" (first at line 5)");
  expectRefusal(
      kHead + "starts:\n  - {name: s, position: [0, 0]}\n  - name: s\n    position: [1, 0]\n",
      "maps/x.yaml:7: starts[1].name: duplicate name \"s\" (first at line 6)");
}

TEST(Refusals, StartsAndTargetInsideBounds) {
  expectRefusal(kHead + "start_regions:\n  - {name: r, lo: [0, 0], hi: [6, 1]}\n",
                "maps/x.yaml:6: start_regions[0]: region [0, 0] - [6, 1] must lie inside bounds "
                "[-5, -5] - [5, 5]");
  expectRefusal(kHead + "starts:\n  - {name: s, position: [0, 5.5]}\n",
                "maps/x.yaml:6: starts[0].position: [0, 5.5] lies outside bounds [-5, -5] - [5, "
                "5]");
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]}\ntarget: [3, 0]\n",
                "maps/x.yaml:3: target: [3, 0] lies outside bounds [0, 0] - [1, 1]");
}

TEST(Refusals, CountAtLeastOne) {
  expectRefusal(kHead + "start_regions:\n  - {name: r, lo: [0, 0], hi: [1, 1], count: 0}\n",
                "maps/x.yaml:6: start_regions[0].count: must be >= 1 (got 0)");
}

TEST(Refusals, SyntaxErrorsAndUnreadableFiles) {
  expectRefusal("name: t\nbounds: {lo: [0, 0], hi: [1, 1]\ntarget: [0, 0]\n",
                "maps/x.yaml:3: (syntax): end of map flow not found");
  try {
    hb::loadEnvironment("/nonexistent/dir/m.yaml");
    ADD_FAILURE() << "accepted a missing file";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/dir/m.yaml: (file): cannot open: No such file or directory");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(Loader, OptionalPartsDefaultsAndConversions) {
  const EnvironmentSpec spec = hb::parseEnvironment(kHead +
                                                        "  - {name: b, type: box, center: [1, 2], "
                                                        "size: [0.4, 0.2], angle_deg: 90}\n"
                                                        "start_regions:\n"
                                                        "  - {name: r, lo: [0, 0], hi: [1, 1]}\n"
                                                        "controller: {wedge_half_angle_deg: 30}\n",
                                                    "mem.yaml");
  EXPECT_EQ(spec.file, "mem.yaml");
  EXPECT_EQ(spec.vehicleRadius, 0.0);
  EXPECT_EQ(spec.obstacles[0].halfExtents, Point2(0.2, 0.1));
  EXPECT_DOUBLE_EQ(spec.obstacles[0].angle, std::numbers::pi / 2);
  EXPECT_EQ(spec.obstacles[0].line, 5);
  EXPECT_EQ(spec.startRegions[0].count, 10);
  EXPECT_DOUBLE_EQ(*spec.controller.wedgeHalfAngle, std::numbers::pi / 6);
  EXPECT_FALSE(spec.controller.mu.has_value());
  // Empty lists and an empty controller are allowed.
  const EnvironmentSpec bare = hb::parseEnvironment(kHead + "starts:\ncontroller:\n", "bare.yaml");
  EXPECT_TRUE(bare.obstacles.empty());
  EXPECT_TRUE(bare.starts.empty());
}

TEST(Loader, GivenPartsAreKeptAndMadeCounterClockwise) {
  const EnvironmentSpec spec = hb::parseEnvironment(
      kHead +
          "  - name: L\n    type: polygon\n"
          "    vertices: [[0, 0], [0, 2], [1, 2], [1, 1], [2, 1], [2, 0]]\n"  // clockwise
          "    parts: [[[0, 0], [0, 1], [2, 1], [2, 0]], [[0, 1], [1, 1], [1, 2], [0, 2]]]\n",
      "mem.yaml");
  const hb::ObstacleSpec& ob = spec.obstacles[0];
  EXPECT_GT(hb::polygonSignedArea(ob.vertices), 0);
  EXPECT_EQ(ob.vertices[0], Point2(0, 0));  // vertex 0 stays first
  EXPECT_EQ(ob.vertices[1], Point2(2, 0));
  ASSERT_EQ(ob.convexParts.size(), 2u);
  for (const Polygon& part : ob.convexParts) EXPECT_GT(hb::polygonSignedArea(part), 0);
}

}  // namespace
