// The JSON report of an environment map (see env_report.hpp).
#include "bench/cli/env_report.hpp"

#include <Eigen/Geometry>

namespace hb {

namespace {

nlohmann::json pointJson(const Point2& p) {
  return {p.x(), p.y()};
}

// The outline of a box or polygon (counter-clockwise), for plots.
std::vector<Point2> outline(const ObstacleSpec& o) {
  if (o.kind == ObstacleKind::kPolygon) return o.vertices;
  std::vector<Point2> v;
  const Eigen::Rotation2Dd r(o.angle);
  for (const Point2& s : {Point2(1, 1), Point2(-1, 1), Point2(-1, -1), Point2(1, -1)})
    v.push_back(o.center + r * Point2(s.x() * o.halfExtents.x(), s.y() * o.halfExtents.y()));
  if (o.kind == ObstacleKind::kCircle) v.clear();
  return v;
}

}  // namespace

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
    j["center"] = pointJson(o.center);
    j["radius"] = o.radius;
  } else {
    nlohmann::json v = nlohmann::json::array();
    for (const Point2& p : outline(o)) v.push_back(pointJson(p));
    j["outline"] = v;
  }
  return j;
}

nlohmann::json criticalJson(const CriticalPoint& c) {
  return {{"kind", toString(c.kind)},
          {"position", {c.position.x(), c.position.y()}},
          {"value", c.value},
          {"eigenvalues", {c.eigenvalues.x(), c.eigenvalues.y()}},
          {"stable_direction", {c.stableDirection.x(), c.stableDirection.y()}},
          {"unstable_direction", {c.unstableDirection.x(), c.unstableDirection.y()}},
          {"gradient_norm", c.gradientNorm}};
}

nlohmann::json envJson(const EnvironmentSpec& env, const MapFields& f, const HybridValidity& h) {
  nlohmann::json j = {
      {"name", env.name},
      {"file", env.file},
      {"bounds", {{"lo", pointJson(env.boundsLo)}, {"hi", pointJson(env.boundsHi)}}},
      {"target", pointJson(env.target)},
      {"vehicle_radius", env.vehicleRadius},
      {"barrier_width", f.barrier.width()}};
  j["obstacles"] = nlohmann::json::array();
  for (const ObstacleSpec& o : env.obstacles) j["obstacles"].push_back(obstacleJson(o));
  // Close obstacles' own barrier widths (environments/barrier_widths.hpp); absent when all are w.
  for (std::size_t i = 0; i < f.widths.obstacles.size(); ++i)
    j["obstacles"][i]["barrier_width"] = f.widths.obstacles[i];
  j["starts"] = nlohmann::json::array();
  for (const NamedStart& s : env.starts)
    j["starts"].push_back({{"name", s.name}, {"position", pointJson(s.position)}});
  for (int q = 0; q < 2; ++q) {
    nlohmann::json w = nlohmann::json::array();
    for (const ObstacleSpec& o : f.wedges[static_cast<std::size_t>(q)])
      w.push_back(obstacleJson(o));
    j["wedges"][std::to_string(q + 1)] = w;
  }
  nlohmann::json single = nlohmann::json::array();
  for (const CriticalPoint& c : f.singleBarrierCritical) single.push_back(criticalJson(c));
  j["critical_points"]["single_barrier"] = single;
  for (int q = 0; q < 2; ++q) {
    nlohmann::json m = nlohmann::json::array();
    for (const CriticalPoint& c : h.critical[static_cast<std::size_t>(q)])
      m.push_back(criticalJson(c));
    j["critical_points"]["V_" + std::to_string(q + 1)] = m;
  }
  j["hybrid"] = {{"valid", h.valid}, {"reasons", h.reasons}};
  return j;
}

}  // namespace hb
