// MapLimits: the documented range of every number and count in an environment file (see
// environments/README.md, "Limits"). The loader refuses anything outside them with one line
// `FILE:LINE: FIELD: reason`, so that whatever it accepts, check-env and run finish in bounded
// time and memory: coordinates stay far from overflow (squares and FCL's AABB tree sums of
// 1e6 m are exact enough; 1e200 overflowed FCL's tree construction), sizes stay above the
// resolution of the distance queries (FCL's lift of 2^-20 m, see planar_shape_table.cpp), and
// counts bound the loader's O(vertices^2) polygon checks and the work of check-env.
// Lengths in metres, angles in degrees (as in the file).
#pragma once

#include <cstddef>

namespace hb::map_limits {

// Every coordinate (bounds, target, centres, vertices, parts, starts, start regions): |v| <= this.
inline constexpr double kMaxCoordinate = 1e6;
// vehicle.max_speed (here and in suites) in [kMinSpeed, kMaxSpeed] m/s.
inline constexpr double kMinSpeed = 1e-6;
inline constexpr double kMaxSpeed = 1e6;
// The workspace box: hi - lo >= this in each coordinate.
inline constexpr double kMinExtent = 1e-3;
// Circle radius, box width and height, a polygon's bounding-box extent: in [kMinSize, kMaxSize].
inline constexpr double kMinSize = 1e-6;
inline constexpr double kMaxSize = 2e6;
// A polygon's area must be at least this fraction of the square of its bounding-box extent
// (rules out needles whose collinear vertices pass the simplicity test only by rounding).
inline constexpr double kMinRelativeArea = 1e-9;
// |angle_deg| of a box.
inline constexpr double kMaxAngleDeg = 360;
// vehicle_radius in [0, workspace diagonal].
// barrier_width in [kMinBarrierFraction, kMaxBarrierFraction] x workspace diagonal: the blades
// of the hybrid construction are cut into pieces of one barrier width along a length of about
// 1.2 diagonals, so this bounds the pieces per blade (and the barrier's sampling) to ~1e3.
inline constexpr double kMinBarrierFraction = 1e-3;
inline constexpr double kMaxBarrierFraction = 10;
// The barrier width a map without `controller.barrier_width` gets (construction/map_fields.cpp
// uses the same value); it too must lie in the range above.
inline constexpr double kDefaultBarrierWidth = 1.0;
// mu in (1, kMaxMu]; lambda in (0, kMaxMu) and mu - lambda > 1 when the map gives both (the
// hybrid controller's constraint); gamma in (0, kMaxGamma]. The hybrid contender's mu, lambda
// and gamma parameters take the same upper ends (contenders/hybrid_contender.cpp).
inline constexpr double kMaxMu = 1e3;
inline constexpr double kMaxGamma = 1e12;
// Counts.
inline constexpr std::size_t kMaxObstacles = 10000;
// Polygon vertices: the loader's simplicity test is O(v^2) and its ear clipping with
// Hertel-Mehlhorn merging O(v^3) in the worst case (a 1000-vertex fan took 2.5 s), so per polygon
// (and per part) at most 256, and 20000 over all polygons and parts of the map.
inline constexpr std::size_t kMaxPolygonVertices = 256;
inline constexpr std::size_t kMaxTotalVertices = 20000;
inline constexpr std::size_t kMaxStarts = 10000;
inline constexpr std::size_t kMaxStartRegions = 1000;
inline constexpr int kMaxRegionCount = 100000;  // start_regions[].count
// Names: see YamlReader::name (1..64 characters of [A-Za-z0-9_.-], starting with a letter or
// digit); the file's size: kMaxFileBytes (16 MiB), both in yaml_fields.hpp.

}  // namespace hb::map_limits
