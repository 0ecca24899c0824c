#include "experiment/map_json.hpp"

#include "environments/obstacle_outline.hpp"

namespace hb {

const char* kindName(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kCircle:
      return "circle";
    case ObstacleKind::kBox:
      return "box";
    case ObstacleKind::kPolygon:
      return "polygon";
  }
  return "?";
}

nlohmann::json obstacleJson(const ObstacleSpec& o) {
  nlohmann::json j = {{"name", o.name}, {"type", kindName(o.kind)}, {"line", o.line}};
  if (o.kind == ObstacleKind::kCircle) {
    j["center"] = vecJson(o.center);
    j["radius"] = o.radius;
  } else {
    nlohmann::json v = nlohmann::json::array();
    for (const Point2& p : obstacleOutline(o)) v.push_back(vecJson(p));
    j["outline"] = v;
  }
  return j;
}

const char* kindName(SolidKind k) {
  switch (k) {
    case SolidKind::kSphere:
      return "sphere";
    case SolidKind::kBox:
      return "box";
    case SolidKind::kCylinder:
      return "cylinder";
    case SolidKind::kCapsule:
      return "capsule";
    case SolidKind::kMesh:
      return "mesh";
  }
  return "?";
}

nlohmann::json obstacleJson(const SolidSpec& o) {
  const Eigen::Quaterniond& q = o.rotation;
  nlohmann::json j = {{"name", o.name},
                      {"type", kindName(o.kind)},
                      {"line", o.line},
                      {"center", vecJson(o.center)},
                      {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
  switch (o.kind) {
    case SolidKind::kSphere:
      j["radius"] = o.radius;
      break;
    case SolidKind::kBox:
      j["half_extents"] = vecJson(o.halfExtents);
      break;
    case SolidKind::kCylinder:
    case SolidKind::kCapsule:
      j["radius"] = o.radius;
      j["length"] = o.length;
      break;
    case SolidKind::kMesh:
      if (o.mesh) {
        j["file"] = o.mesh->file;
        nlohmann::json v = nlohmann::json::array(), t = nlohmann::json::array();
        for (const Eigen::Vector3d& p : o.mesh->vertices) v.push_back(vecJson(p));
        for (const Eigen::Vector3i& tri : o.mesh->triangles) t.push_back({tri[0], tri[1], tri[2]});
        j["vertices"] = v;
        j["triangles"] = t;
      }
      break;
  }
  return j;
}

nlohmann::json mapJson(const EnvironmentSpec& env, const MapFields& f) {
  nlohmann::json j = {{"name", env.name},
                      {"file", env.file},
                      {"bounds", {{"lo", vecJson(env.boundsLo)}, {"hi", vecJson(env.boundsHi)}}},
                      {"target", vecJson(env.target)},
                      {"vehicle_radius", env.vehicleRadius},
                      {"barrier_width", f.barrier.width()}};
  j["obstacles"] = nlohmann::json::array();
  for (const ObstacleSpec& o : env.obstacles) j["obstacles"].push_back(obstacleJson(o));
  for (const SolidSpec& o : env.solids) j["obstacles"].push_back(obstacleJson(o));
  j["starts"] = nlohmann::json::array();
  for (const NamedStart& s : env.starts)
    j["starts"].push_back({{"name", s.name}, {"position", vecJson(s.position)}});
  return j;
}

}  // namespace hb
