// The reader of 3-D map files (environments/environment_loader.hpp gives the format): the planar
// reader's conventions (map_reader.hpp) with 3-D points, rotations, the solid shape table and mesh
// files; the start/target freedom check runs ObstacleField on what was read.
#include "environments/spatial_map_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <stdexcept>

#include "environments/map_limits.hpp"
#include "environments/map_reader.hpp"
#include "environments/obstacle_field.hpp"
#include "environments/triangle_mesh3d.hpp"
#include "environments/vehicle_reader.hpp"

namespace hb {
namespace {

namespace lim = map_limits;
using Vec3 = Eigen::Vector3d;

const std::vector<std::string> kTopKeys = {"name",      "description",    "dimension", "bounds",
                                           "target",    "vehicle_radius", "vehicle",   "controller",
                                           "obstacles", "starts"};
const std::vector<std::string> kSphereKeys = {"name", "type", "center", "radius"};
const std::vector<std::string> kBoxKeys = {"name",         "type",     "center",    "size",
                                           "half_extents", "rotation", "quaternion"};
const std::vector<std::string> kRodKeys = {"name",   "type",     "center",    "radius",
                                           "length", "rotation", "quaternion"};
const std::vector<std::string> kMeshKeys = {"name",     "type",       "file", "center",
                                            "rotation", "quaternion", "scale"};
const std::vector<std::string> kRotationKeys = {"axis", "angle"};
const std::vector<std::string> kControllerKeys = {"barrier_width", "mu", "lambda", "gamma"};

class SpatialReader : public MapReader {
 public:
  SpatialReader(std::string file, std::filesystem::path folder)
      : MapReader(std::move(file), 3), folder_(std::move(folder)) {}

  EnvironmentSpec environment(const YAML::Node& root) const;

 private:
  Vec3 position(const Field& f) const { return MapReader::position(f); }
  void bounds(const Field& f, EnvironmentSpec& spec) const;
  SolidSpec obstacle(const Field& f, const EnvironmentSpec& spec) const;
  Eigen::Quaterniond rotation(const MapView& view) const;
  void box(const MapView& view, const Field& f, SolidSpec& ob) const;
  void mesh(const MapView& view, SolidSpec& ob) const;
  void requireFree(const Field& f, const Vec3& p, const EnvironmentSpec& spec,
                   const ObstacleField& field, const std::string& what) const;

  std::filesystem::path folder_;
};

void SpatialReader::bounds(const Field& f, EnvironmentSpec& spec) const {
  Vec lo, hi;
  MapReader::bounds(f, lo, hi);
  spec.boundsLo = lo;
  spec.boundsHi = hi;
}

void SpatialReader::requireFree(const Field& f, const Vec3& p, const EnvironmentSpec& spec,
                                const ObstacleField& field, const std::string& what) const {
  const Clearance c = field.clearance(p);
  if (c.distance > 0) return;
  const SolidSpec& o = spec.solids[static_cast<std::size_t>(c.obstacle)];
  fail(f, what + " " + formatPoint(p) + " is inside obstacle '" + o.name + "' (line " +
              std::to_string(o.line) + "; clearance " + formatValue(c.distance) +
              " with vehicle_radius " + formatValue(spec.vehicleRadius) + ")");
}

// `rotation: {axis, angle}` (radians) or `quaternion: [w, x, y, z]`, either normalised here;
// identity when neither is given.
Eigen::Quaterniond SpatialReader::rotation(const MapView& view) const {
  const Field* r = view.find("rotation");
  const Field* q = view.find("quaternion");
  if (r && q) fail(*q, "give rotation or quaternion, not both");
  if (r) {
    const MapView rv = map(*r);
    checkKeys(rv, kRotationKeys, " for a rotation");
    const Field axisField = required(rv, "axis");
    const Vec3 axis = position(axisField);
    const double largest = axis.cwiseAbs().maxCoeff();
    if (!(largest > 0)) fail(axisField, "rotation axis must not be zero");
    const double maxAngle = lim::kMaxAngleDeg * std::numbers::pi / 180;
    const double angle = inRange(required(rv, "angle"), -maxAngle, maxAngle, " rad");
    // A tiny axis ([1e-160] * 3) is scaled to its largest component first: its squares are
    // subnormal and its norm inexact, which left a quaternion of norm 1.0014. Other axes are
    // normalised as given (the same bits as ever in the maps' reports).
    const Vec3 unit =
        axis.squaredNorm() >= 1e-200 ? axis.normalized() : Vec3((axis / largest).normalized());
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, unit));
  }
  if (q) {
    if (!q->node.IsSequence() || q->node.size() != 4)
      fail(*q, "must be a quaternion [w, x, y, z] (got " + describe(q->node) + ")");
    const std::vector<Field> c = list(*q);
    Eigen::Quaterniond out(number(c[0]), number(c[1]), number(c[2]), number(c[3]));
    const double n = out.norm();
    if (!(n > 1e-12) || !std::isfinite(n))
      fail(*q, "quaternion must be non-zero and finite (norm " + formatValue(n) + ")");
    return out.normalized();
  }
  return Eigen::Quaterniond::Identity();
}

void SpatialReader::box(const MapView& view, const Field& f, SolidSpec& ob) const {
  const Field* full = view.find("size");
  const Field* half = view.find("half_extents");
  if (!full && !half) fail(f, "a box needs size or half_extents");
  if (full && half) fail(*half, "give size or half_extents, not both");
  const Field& g = full ? *full : *half;
  if (!g.node.IsSequence() || g.node.size() != 3) {
    fail(g, std::string("must be ") + (full ? "full sizes" : "half extents") + " [x, y, z] (got " +
                describe(g.node) + ")");
  }
  const std::vector<Field> s = list(g);
  for (int k = 0; k < 3; ++k) ob.halfExtents[k] = size(s[static_cast<std::size_t>(k)]);
  if (full) ob.halfExtents /= 2;
}

void SpatialReader::mesh(const MapView& view, SolidSpec& ob) const {
  const Field fileField = required(view, "file");
  const std::string name = text(fileField);
  if (name.empty()) fail(fileField, "must name a mesh file");
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj" && ext != ".stl")
    fail(fileField, "mesh file must be .obj or .stl (got \"" + clipped(name) + "\")");
  double scale = 1.0;
  if (const Field* s = view.find("scale")) scale = inRange(*s, 1e-6, 1e6, "");
  const std::filesystem::path p(name);
  const std::string path = p.is_absolute() ? name : (folder_ / p).string();
  TriangleMesh m;
  try {
    m = readTriangleMesh3d(path, scale);
  } catch (const MeshError& e) {
    // Every refusal names the mesh file, whether or not the reader's message does.
    const std::string why = e.what();
    fail(fileField, why.find(path) == std::string::npos ? "mesh " + name + ": " + why : why);
  }
  if (!m.closed) {
    fail(fileField, "mesh " + name +
                        " is not closed (every edge must be shared by exactly two triangles, "
                        "consistently oriented): inside tests need a watertight mesh");
  }
  if (!(std::abs(sixSignedVolume(m)) > 0)) fail(fileField, "mesh " + name + " encloses no volume");
  double extent = 0;
  for (const Vec3& v : m.vertices) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  if (extent > lim::kMaxSize)
    fail(fileField, "mesh " + name + " extends " + formatValue(extent) +
                        " m from its origin (at most " + formatValue(lim::kMaxSize) + ")");
  ob.mesh = std::make_shared<const TriangleMesh>(std::move(m));
}

SolidSpec SpatialReader::obstacle(const Field& f, const EnvironmentSpec& spec) const {
  const MapView view = map(f);
  SolidSpec ob;
  ob.line = f.line;
  const Field typeField = required(view, "type");
  const std::string type = text(typeField);
  if (type == "sphere") {
    checkKeys(view, kSphereKeys, " for a sphere");
    ob.kind = SolidKind::kSphere;
  } else if (type == "box") {
    checkKeys(view, kBoxKeys, " for a box");
    ob.kind = SolidKind::kBox;
  } else if (type == "cylinder" || type == "capsule") {
    checkKeys(view, kRodKeys, " for a " + type);
    ob.kind = type == "cylinder" ? SolidKind::kCylinder : SolidKind::kCapsule;
  } else if (type == "mesh") {
    checkKeys(view, kMeshKeys, " for a mesh");
    ob.kind = SolidKind::kMesh;
  } else if (type == "circle" || type == "polygon") {
    fail(typeField, "\"" + type +
                        "\" is a 2-D obstacle type: this map has dimension 3 (allowed: sphere, "
                        "box, cylinder, capsule, mesh)");
  } else {
    fail(typeField,
         "unknown obstacle type \"" + type + "\" (allowed: sphere, box, cylinder, capsule, mesh)");
  }
  ob.name = name(required(view, "name"));
  ob.center = position(required(view, "center"));
  if (ob.kind != SolidKind::kSphere) ob.rotation = rotation(view);
  switch (ob.kind) {
    case SolidKind::kSphere:
      ob.radius = size(required(view, "radius"));
      break;
    case SolidKind::kBox:
      box(view, f, ob);
      break;
    case SolidKind::kCylinder:
    case SolidKind::kCapsule:
      ob.radius = size(required(view, "radius"));
      ob.length = size(required(view, "length"));
      break;
    case SolidKind::kMesh:
      mesh(view, ob);
      break;
  }
  const Vec3 nearest = ob.center.cwiseMax(spec.boundsLo).cwiseMin(spec.boundsHi);
  if ((nearest - ob.center).norm() > boundingRadius(ob)) {
    fail(f, "obstacle '" + ob.name + "' lies wholly outside bounds " + formatPoint(spec.boundsLo) +
                " - " + formatPoint(spec.boundsHi));
  }
  return ob;
}

EnvironmentSpec SpatialReader::environment(const YAML::Node& root) const {
  const Field rootField{root, "", 1};
  const MapView view = map(rootField);
  checkKeys(view, kTopKeys, "");
  EnvironmentSpec spec;
  spec.name = name(required(view, "name"));
  if (const Field* d = view.find("description")) spec.description = text(*d);
  bounds(required(view, "bounds"), spec);
  const Field targetField = required(view, "target");
  spec.target = position(targetField);
  spec.targetLine = targetField.line;
  requireInBounds(targetField, spec.target, spec);
  if (const Field* v = view.find("vehicle_radius")) {
    spec.vehicleRadius = nonNegative(*v);
    inRange(*v, 0, (spec.boundsHi - spec.boundsLo).norm(), " (up to the workspace diagonal)");
  }
  const auto items = [&](const char* key, std::size_t max, const char* what) {
    const Field* f = view.find(key);
    return f ? boundedList(*f, max, what) : std::vector<Field>{};
  };
  const std::vector<Field> obstacleFields = items("obstacles", lim::kMaxObstacles, "obstacles");
  std::size_t triangles = 0;
  for (const Field& item : obstacleFields) {
    spec.solids.push_back(obstacle(item, spec));
    if (spec.solids.back().mesh) triangles += spec.solids.back().mesh->triangles.size();
    if (triangles > 4 * kMaxMeshTriangles)
      fail(item, "the map's meshes have more than " + std::to_string(4 * kMaxMeshTriangles) +
                     " triangles in all");
  }
  checkUniqueNames(spec.solids, obstacleFields, file());
  const std::vector<Field> startFields = items("starts", lim::kMaxStarts, "starts");
  for (const Field& item : startFields) spec.starts.push_back(start(item, spec));
  checkUniqueNames(spec.starts, startFields, file());
  if (const Field* v = view.find("vehicle")) spec.vehicle = readVehicle(*this, *v, false);
  controller(view.find("controller"), rootField, (spec.boundsHi - spec.boundsLo).norm(),
             kControllerKeys, spec.controller);

  // Freedom of the target and the starts, by the same field the contenders use.
  const ObstacleField field(spec.solids, spec.vehicleRadius);
  requireFree(targetField, spec.target, spec, field, "target");
  for (std::size_t i = 0; i < spec.starts.size(); ++i) {
    const Field pos{startFields[i].node["position"], startFields[i].path + ".position",
                    lineOf(startFields[i].node["position"], startFields[i].line)};
    requireFree(pos, spec.starts[i].position, spec, field, "start '" + spec.starts[i].name + "'");
  }
  return spec;
}

}  // namespace

EnvironmentSpec readSpatialMap(const YAML::Node& root, const std::string& fileName) {
  const std::filesystem::path folder = std::filesystem::path(fileName).parent_path();
  return SpatialReader(fileName, folder).environment(root);
}

}  // namespace hb
