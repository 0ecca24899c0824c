#include "environments/blocking_wedge.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <stdexcept>

namespace hb {

Point2 obstacleCentre(const ObstacleSpec& o) {
  if (o.kind != ObstacleKind::kPolygon || o.vertices.empty()) return o.center;
  Point2 c = Point2::Zero();
  for (const Point2& v : o.vertices) c += v;
  return c / static_cast<double>(o.vertices.size());
}

namespace {

// max over the obstacle of <p - c, b>: how far it extends from c in direction b.
double supportAlong(const ObstacleSpec& o, const Point2& c, const Point2& b) {
  switch (o.kind) {
    case ObstacleKind::kCircle: return o.radius;
    case ObstacleKind::kBox: {
      const Eigen::Rotation2Dd r(o.angle);
      const Point2 u = r * Point2(1, 0), v = r * Point2(0, 1);
      return o.halfExtents.x() * std::abs(u.dot(b)) + o.halfExtents.y() * std::abs(v.dot(b));
    }
    case ObstacleKind::kPolygon: {
      double best = 0.0;
      for (const Point2& p : o.vertices) best = std::max(best, (p - c).dot(b));
      return best;
    }
  }
  return 0.0;
}

}  // namespace

std::array<ObstacleSpec, 2> blockingWedges(const ObstacleSpec& obstacle, const Point2& target,
                                           double halfAngle, double length) {
  const Point2 c = obstacleCentre(obstacle);
  const Point2 toBack = c - target;
  if (toBack.norm() == 0) throw std::invalid_argument("target coincides with the obstacle centre");
  const Point2 b = toBack.normalized();
  // The apex is the obstacle's rearmost extent along b: from there the wedge edges are nearer
  // than the obstacle to every point on the axis behind it, which removes the saddle there.
  const Point2 apex = c + supportAlong(obstacle, c, b) * b;
  return blockingWedgesAt(obstacle.name, obstacle.line, apex, b, halfAngle, length);
}

std::array<ObstacleSpec, 2> blockingWedgesAt(const std::string& name, int line, const Point2& apex,
                                             const Point2& b, double halfAngle, double length) {
  if (!(halfAngle > 0) || halfAngle > M_PI / 4)
    throw std::invalid_argument("wedge_half_angle: must be in (0, 45] degrees");
  const Point2 n(b.y(), -b.x());  // left of the forward direction -b
  const double inner = M_PI / 2 - 2 * halfAngle;  // angle of the back edge from b
  std::array<ObstacleSpec, 2> w;
  for (int q = 0; q < 2; ++q) {
    const Point2 side = q == 0 ? Point2(n) : Point2(-n);
    const Point2 dBack = std::cos(inner) * b + std::sin(inner) * side;
    ObstacleSpec& s = w[static_cast<std::size_t>(q)];
    s.name = name + "/wedge" + std::to_string(q + 1);
    s.kind = ObstacleKind::kPolygon;
    s.line = line;
    s.vertices = {apex, apex + length * dBack, apex + length * side};
    const Point2 e1 = s.vertices[1] - apex, e2 = s.vertices[2] - apex;
    if (e1.x() * e2.y() - e1.y() * e2.x() < 0) std::swap(s.vertices[1], s.vertices[2]);
    s.convexParts = {s.vertices};
  }
  return w;
}

std::vector<Point2> clipConvexToBox(const std::vector<Point2>& polygon, const Point2& lo,
                                    const Point2& hi) {
  std::vector<Point2> out = polygon;
  // Each box side as a half-plane  s * (p[axis] - bound) <= 0.
  const struct {
    int axis;
    double bound, sign;
  } sides[4] = {{0, hi.x(), 1}, {0, lo.x(), -1}, {1, hi.y(), 1}, {1, lo.y(), -1}};
  for (const auto& side : sides) {
    std::vector<Point2> in;
    in.swap(out);
    const auto value = [&](const Point2& p) { return side.sign * (p[side.axis] - side.bound); };
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Point2& a = in[i];
      const Point2& b = in[(i + 1) % in.size()];
      const double va = value(a), vb = value(b);
      if (va <= 0) out.push_back(a);
      if ((va < 0 && vb > 0) || (va > 0 && vb < 0)) out.push_back(a + (b - a) * (va / (va - vb)));
    }
    if (out.empty()) break;
  }
  return out;
}

}  // namespace hb
