// Environment files (see environment_loader.hpp for the format). The reader walks the YAML tree
// with a path string ("obstacles[2].radius") and a line beside every node, so any refusal can
// name where it happened; the polygon geometry it checks with is geometry/'s.
#include "environments/environment_loader.hpp"

#include "environments/vehicle_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "geometry/convex_decomposition.hpp"
#include "geometry/point_in_polygon.hpp"
#include "geometry/polygon.hpp"
#include "geometry/polygon_clipping.hpp"
#include "geometry/segment.hpp"

#include "environments/map_limits.hpp"
#include "environments/map_reader.hpp"
#include "environments/obstacle_outline.hpp"
#include "environments/spatial_map_reader.hpp"
#include "environments/yaml_fields.hpp"

namespace hb {

// ---- The YAML reader ----------------------------------------------------------------------------

namespace {

namespace lim = map_limits;

bool inBox(const Point2& p, const Point2& lo, const Point2& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// Whether the obstacle and the closed workspace box share a point (touching counts).
bool overlapsBox(const ObstacleSpec& ob, const Point2& lo, const Point2& hi) {
  if (ob.kind == ObstacleKind::kCircle) {
    const Point2 nearest = ob.center.cwiseMax(lo).cwiseMin(hi);
    return (ob.center - nearest).norm() <= ob.radius;
  }
  const std::vector<Point2> outline = obstacleOutline(ob);
  const std::vector<Point2> box = {lo, Point2(hi.x(), lo.y()), hi, Point2(lo.x(), hi.y())};
  for (const Point2& v : outline)
    if (inBox(v, lo, hi)) return true;
  for (const Point2& c : box)
    if (pointInPolygon(c, outline)) return true;
  for (std::size_t i = 0; i < outline.size(); ++i)
    for (std::size_t k = 0; k < box.size(); ++k)
      if (segmentsIntersect(outline[i], outline[(i + 1) % outline.size()], box[k],
                            box[(k + 1) % box.size()]))
        return true;
  return false;
}

const std::vector<std::string> kTopKeys = {
    "name",   "description",   "bounds",     "target",  "vehicle_radius", "obstacles",
    "starts", "start_regions", "controller", "vehicle", "workspace"};
const std::vector<std::string> kWorkspaceKeys = {"type", "center", "radius"};
const std::vector<std::string> kCircleKeys = {"name", "type", "center", "radius"};
const std::vector<std::string> kBoxKeys = {"name", "type", "center", "size", "angle_deg"};
const std::vector<std::string> kPolygonKeys = {"name", "type", "vertices", "parts"};
const std::vector<std::string> kRegionKeys = {"name", "lo", "hi", "count"};
const std::vector<std::string> kControllerKeys = {"barrier_width", "mu", "lambda", "gamma",
                                                  "wedge_half_angle_deg"};

class Reader : public MapReader {
 public:
  explicit Reader(std::string file) : MapReader(std::move(file), 2) {}

  EnvironmentSpec environment(const YAML::Node& root) const;

 private:
  Point2 position(const Field& f) const { return MapReader::position(f); }
  std::vector<Point2> ring(const Field& f) const;

  // --- the map's parts
  void bounds(const Field& f, EnvironmentSpec& spec) const;
  void workspace(const Field& f, EnvironmentSpec& spec) const;
  void requireInDisk(const Field& f, const Point2& p, const EnvironmentSpec& spec) const;
  ObstacleSpec obstacle(const Field& f, const EnvironmentSpec& spec) const;
  void circle(const MapView& view, ObstacleSpec& ob) const;
  void box(const MapView& view, ObstacleSpec& ob) const;
  void polygon(const MapView& view, ObstacleSpec& ob) const;
  std::vector<std::vector<Point2>> parts(const Field& f, const std::vector<Point2>& outline) const;
  StartRegion startRegion(const Field& f, const EnvironmentSpec& spec) const;
  // The bounds box, and the workspace disk when the map has one.
  void requireInBounds(const Field& f, const Vec& p, const EnvironmentSpec& spec) const override;

  mutable std::size_t totalVertices_ = 0;  // over all polygons and parts so far
};

// A polygon outline: >= 3 points, simple, made counter-clockwise (vertex numbers in messages are
// the file's, since the check runs before any reversal).
std::vector<Point2> Reader::ring(const Field& f) const {
  const std::vector<Field> items = boundedList(f, lim::kMaxPolygonVertices, "vertices");
  totalVertices_ += items.size();
  if (totalVertices_ > lim::kMaxTotalVertices) {
    fail(f, "the map's polygons and parts have more than " +
                std::to_string(lim::kMaxTotalVertices) + " vertices in all");
  }
  std::vector<Point2> pts;
  for (const Field& item : items) pts.push_back(position(item));
  if (pts.size() < 3) {
    fail(f, "a polygon needs at least 3 vertices (got " + std::to_string(pts.size()) + ")");
  }
  if (auto bad = findPolygonSelfIntersection(pts)) {
    const int n = static_cast<int>(pts.size());
    const auto edge = [n](int e) {
      return "edge " + std::to_string(e) + " (vertices " + std::to_string(e) + "-" +
             std::to_string((e + 1) % n) + ")";
    };
    if (bad->first == bad->second) {
      fail(f, "polygon is not simple: vertices " + std::to_string(bad->first) + " and " +
                  std::to_string((bad->first + 1) % n) + " coincide");
    }
    fail(f, "polygon is not simple: " + edge(bad->first) + " and " + edge(bad->second) + " meet");
  }
  // Simple at the loader's relative tolerance, but also of a size the distance queries resolve
  // and not a needle of (nearly) collinear vertices.
  Point2 lo = pts.front(), hi = pts.front();
  for (const Point2& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  if (extent < lim::kMinSize) {
    fail(f, "polygon is too small: extent " + formatValue(extent) + " m < " +
                formatValue(lim::kMinSize) + " m");
  }
  const double area = std::abs(polygonSignedArea(pts));
  if (!(area >= lim::kMinRelativeArea * extent * extent)) {
    fail(f, "polygon is degenerate: area " + formatValue(area) + " < " +
                formatValue(lim::kMinRelativeArea) + " x extent^2 (collinear vertices?)");
  }
  makeCounterClockwise(pts);
  return pts;
}

void Reader::bounds(const Field& f, EnvironmentSpec& spec) const {
  Vec lo, hi;
  MapReader::bounds(f, lo, hi);
  spec.boundsLo = lo;
  spec.boundsHi = hi;
}

void Reader::requireInBounds(const Field& f, const Vec& p, const EnvironmentSpec& spec) const {
  MapReader::requireInBounds(f, p, spec);
  if (spec.workspaceDisk) requireInDisk(f, Point2(p[0], p[1]), spec);
}

// `workspace: {type: circle, center, radius}`: a disk inside the bounds (touching them allowed).
void Reader::workspace(const Field& f, EnvironmentSpec& spec) const {
  const MapView view = map(f);
  const Field typeField = required(view, "type");
  if (text(typeField) != "circle")
    fail(typeField, "unknown workspace type \"" + text(typeField) + "\" (allowed: circle)");
  checkKeys(view, kWorkspaceKeys, "");
  WorkspaceDisk disk;
  disk.line = f.line;
  disk.center = position(required(view, "center"));
  disk.radius = size(required(view, "radius"));
  const Point2 r = Point2::Constant(disk.radius);
  if (!inBox(disk.center - r, spec.boundsLo, spec.boundsHi) ||
      !inBox(disk.center + r, spec.boundsLo, spec.boundsHi)) {
    fail(f, "disk at " + formatPoint(disk.center) + " of radius " + formatValue(disk.radius) +
                " does not lie inside bounds " + formatPoint(spec.boundsLo) + " - " +
                formatPoint(spec.boundsHi));
  }
  spec.workspaceDisk = disk;
}

// A position the vehicle (its whole disk) may occupy: within radius - vehicle_radius of the
// workspace centre, up to a rounding tolerance (starts written as R cos a, R sin a pass).
void Reader::requireInDisk(const Field& f, const Point2& p, const EnvironmentSpec& spec) const {
  const WorkspaceDisk& disk = *spec.workspaceDisk;
  const double reach = disk.radius - spec.vehicleRadius;
  if ((p - disk.center).norm() <= reach + 1e-12 * disk.radius) return;
  fail(f, formatPoint(p) + " lies outside the workspace disk at " + formatPoint(disk.center) +
              " (distance " + formatValue((p - disk.center).norm()) + " > radius " +
              formatValue(disk.radius) + " - vehicle_radius " + formatValue(spec.vehicleRadius) +
              ")");
}

ObstacleSpec Reader::obstacle(const Field& f, const EnvironmentSpec& spec) const {
  const MapView view = map(f);
  ObstacleSpec ob;
  ob.line = f.line;
  // The type decides which keys are allowed, so it is read before anything else.
  const Field typeField = required(view, "type");
  const std::string type = text(typeField);
  if (type == "circle") {
    checkKeys(view, kCircleKeys, " for a circle");
    ob.kind = ObstacleKind::kCircle;
  } else if (type == "box") {
    checkKeys(view, kBoxKeys, " for a box");
    ob.kind = ObstacleKind::kBox;
  } else if (type == "polygon") {
    checkKeys(view, kPolygonKeys, " for a polygon");
    ob.kind = ObstacleKind::kPolygon;
  } else if (type == "sphere" || type == "cylinder" || type == "capsule" || type == "mesh") {
    fail(typeField, "\"" + type +
                        "\" is a 3-D obstacle type: this map has dimension 2 (a 3-D map says "
                        "dimension: 3)");
  } else {
    fail(typeField, "unknown obstacle type \"" + type + "\" (allowed: circle, box, polygon)");
  }
  ob.name = name(required(view, "name"));
  if (ob.kind == ObstacleKind::kCircle) circle(view, ob);
  if (ob.kind == ObstacleKind::kBox) box(view, ob);
  if (ob.kind == ObstacleKind::kPolygon) polygon(view, ob);
  // Far outside it would only mislead: no effect on any trial, but a nearest obstacle for the
  // critical-point search and a broadphase tree spanning astronomical distances.
  if (!overlapsBox(ob, spec.boundsLo, spec.boundsHi)) {
    fail(f, "obstacle '" + ob.name + "' lies wholly outside bounds " + formatPoint(spec.boundsLo) +
                " - " + formatPoint(spec.boundsHi));
  }
  if (spec.workspaceDisk) {
    // The disk is convex: an outline inside it puts the whole obstacle inside.
    const WorkspaceDisk& disk = *spec.workspaceDisk;
    const double tol = 1e-12 * disk.radius;
    bool inside = (ob.center - disk.center).norm() + ob.radius <= disk.radius + tol;
    if (ob.kind != ObstacleKind::kCircle) {
      inside = true;
      for (const Point2& v : obstacleOutline(ob))
        inside = inside && (v - disk.center).norm() <= disk.radius + tol;
    }
    if (!inside) {
      fail(f, "obstacle '" + ob.name + "' does not lie inside the workspace disk at " +
                  formatPoint(disk.center) + " of radius " + formatValue(disk.radius));
    }
  }
  return ob;
}

void Reader::circle(const MapView& view, ObstacleSpec& ob) const {
  ob.center = position(required(view, "center"));
  ob.radius = size(required(view, "radius"));
}

void Reader::box(const MapView& view, ObstacleSpec& ob) const {
  ob.center = position(required(view, "center"));
  const Field sizeField = required(view, "size");
  if (!sizeField.node.IsSequence() || sizeField.node.size() != 2) {
    fail(sizeField, "must be full sizes [width, height] (got " + describe(sizeField.node) + ")");
  }
  const std::vector<Field> wh = list(sizeField);
  ob.halfExtents = Point2(size(wh[0]), size(wh[1])) / 2;
  if (const Field* angle = view.find("angle_deg")) {
    ob.angle =
        inRange(*angle, -lim::kMaxAngleDeg, lim::kMaxAngleDeg, " degrees") * std::numbers::pi / 180;
  }
}

void Reader::polygon(const MapView& view, ObstacleSpec& ob) const {
  ob.vertices = ring(required(view, "vertices"));
  if (const Field* given = view.find("parts")) {
    ob.convexParts = parts(*given, ob.vertices);
    return;
  }
  try {
    ob.convexParts = decomposeIntoConvexParts(ob.vertices);
  } catch (const std::invalid_argument& e) {
    fail(required(view, "vertices"), e.what());
  }
}

// The file's own convex parts must tile the outline: each inside it, no two overlapping, and
// together as large as it. Areas decide all three (Sutherland-Hodgman clipping), with a
// tolerance relative to the outline's area.
std::vector<std::vector<Point2>> Reader::parts(const Field& f,
                                               const std::vector<Point2>& outline) const {
  const double area = polygonSignedArea(outline);
  const double tol = 1e-9 * area;
  std::vector<std::vector<Point2>> out;
  const std::vector<Field> items = boundedList(f, lim::kMaxPolygonVertices, "parts");
  if (items.empty()) fail(f, "must list at least one convex part");
  for (const Field& item : items) {
    std::vector<Point2> part = ring(item);
    if (!isConvexPolygon(part)) fail(item, "part is not convex");
    const double outside = polygonSignedArea(part) - clippedArea(outline, part);
    if (outside > tol) {
      fail(item, "part extends outside the polygon (area " + formatValue(outside) + " outside)");
    }
    out.push_back(std::move(part));
  }
  double total = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    total += polygonSignedArea(out[i]);
    for (std::size_t j = i + 1; j < out.size(); ++j) {
      const double overlap = clippedArea(out[i], out[j]);
      if (overlap <= tol) continue;
      fail(items[j],
           "part overlaps part " + std::to_string(i) + " (area " + formatValue(overlap) + ")");
    }
  }
  if (std::abs(total - area) > tol) {
    fail(f, "parts do not cover the polygon (parts' area " + formatValue(total) +
                ", polygon area " + formatValue(area) + ")");
  }
  return out;
}

StartRegion Reader::startRegion(const Field& f, const EnvironmentSpec& spec) const {
  const MapView view = map(f);
  checkKeys(view, kRegionKeys, "");
  StartRegion r;
  r.line = f.line;
  r.name = name(required(view, "name"));
  r.lo = position(required(view, "lo"));
  r.hi = position(required(view, "hi"));
  if (const Field* c = view.find("count")) {
    r.count = count(*c);
    if (r.count > lim::kMaxRegionCount) {
      fail(*c, "must be <= " + std::to_string(lim::kMaxRegionCount) + " (got " +
                   std::to_string(r.count) + ")");
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (r.lo[k] < r.hi[k]) continue;
    fail(f, "lo[" + std::to_string(k) + "] = " + formatValue(r.lo[k]) + " must be < hi[" +
                std::to_string(k) + "] = " + formatValue(r.hi[k]));
  }
  if (!inBox(r.lo, spec.boundsLo, spec.boundsHi) || !inBox(r.hi, spec.boundsLo, spec.boundsHi)) {
    fail(f, "region " + formatPoint(r.lo) + " - " + formatPoint(r.hi) + " must lie inside bounds " +
                formatPoint(spec.boundsLo) + " - " + formatPoint(spec.boundsHi));
  }
  if (spec.workspaceDisk) {  // every sampled start must be a place the vehicle may be
    for (const Point2& c :
         {Point2(r.lo), Point2(r.hi), Point2(r.lo.x(), r.hi.y()), Point2(r.hi.x(), r.lo.y())})
      requireInDisk(f, c, spec);
  }
  return r;
}

EnvironmentSpec Reader::environment(const YAML::Node& root) const {
  const Field rootField{root, "", 1};
  if (!root.IsMap()) {
    fail(Field{root, "(root)", 1},
         "must be a map with keys " + joinKeys(kTopKeys) + " (got " + describe(root) + ")");
  }
  MapView view = map(rootField);
  // `dimension: 2` (parseEnvironment checked it) is left out of the listed keys, so that the
  // planar messages name only the keys a planar map needs.
  if (view.find("dimension")) {
    view.order.erase(std::find(view.order.begin(), view.order.end(), "dimension"));
    view.members.erase("dimension");
  }
  checkKeys(view, kTopKeys, "");
  EnvironmentSpec spec;
  spec.name = name(required(view, "name"));
  if (const Field* d = view.find("description")) spec.description = text(*d);
  bounds(required(view, "bounds"), spec);
  const Field targetField = required(view, "target");
  spec.target = point(targetField);
  spec.targetLine = targetField.line;
  requireInBounds(targetField, spec.target, spec);
  if (const Field* v = view.find("vehicle_radius")) {
    spec.vehicleRadius = nonNegative(*v);
    inRange(*v, 0, (spec.boundsHi - spec.boundsLo).norm(), " (up to the workspace diagonal)");
  }
  if (const Field* w = view.find("workspace")) {
    workspace(*w, spec);
    requireInDisk(targetField, spec.target, spec);
  }

  const auto items = [&](const char* key, std::size_t max, const char* what) {
    const Field* f = view.find(key);
    return f ? boundedList(*f, max, what) : std::vector<Field>{};
  };
  std::vector<Field> fields = items("obstacles", lim::kMaxObstacles, "obstacles");
  for (const Field& item : fields) spec.obstacles.push_back(obstacle(item, spec));
  checkUniqueNames(spec.obstacles, fields, file());

  fields = items("starts", lim::kMaxStarts, "starts");
  for (const Field& item : fields) spec.starts.push_back(start(item, spec));
  checkUniqueNames(spec.starts, fields, file());

  fields = items("start_regions", lim::kMaxStartRegions, "start regions");
  for (const Field& item : fields) spec.startRegions.push_back(startRegion(item, spec));
  checkUniqueNames(spec.startRegions, fields, file());

  if (const Field* v = view.find("vehicle")) spec.vehicle = readVehicle(*this, *v, false);

  controller(view.find("controller"), rootField, (spec.boundsHi - spec.boundsLo).norm(),
             kControllerKeys, spec.controller);
  return spec;
}

// The map's `dimension:` (2 when absent or when the root is not a map: the planar reader then
// names what is wrong); anything but 2 or 3 is a FileError naming the key.
int mapDimensionOf(const YAML::Node& root, const std::string& fileName) {
  if (!root.IsMap()) return 2;
  const YamlReader reader(fileName);
  const MapView view = reader.map(Field{root, "", 1});
  const Field* d = view.find("dimension");
  if (!d) return 2;
  const int n = reader.integer(*d);
  if (n != 2 && n != 3) reader.fail(*d, "must be 2 or 3 (got " + std::to_string(n) + ")");
  return n;
}

}  // namespace

EnvironmentSpec parseEnvironment(const std::string& yamlText, const std::string& fileName) {
  const YAML::Node root = parseYaml(yamlText, fileName);
  try {
    EnvironmentSpec spec = mapDimensionOf(root, fileName) == 3 ? readSpatialMap(root, fileName)
                                                               : Reader(fileName).environment(root);
    spec.file = fileName;
    return spec;
  } catch (const YAML::Exception& e) {
    // The readers check shapes before converting, so this is a safety net, not a path in use.
    throw EnvironmentError(fileName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "(yaml)", e.msg);
  }
}

EnvironmentSpec loadEnvironment(const std::string& path) {
  return parseEnvironment(readTextFile(path), path);
}

}  // namespace hb
