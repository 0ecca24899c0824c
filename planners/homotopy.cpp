#include "planners/homotopy.hpp"

#include <cmath>

namespace hb {

int windingNumber(const std::vector<Point2>& loop, const Point2& p) {
  double total = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point2 a = loop[i] - p, b = loop[(i + 1) % loop.size()] - p;
    total += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return static_cast<int>(std::lround(total / (2 * M_PI)));
}

std::vector<int> loopWindings(const std::vector<Point2>& path1, const std::vector<Point2>& path2,
                              const std::vector<Point2>& points) {
  std::vector<Point2> loop = path1;
  loop.insert(loop.end(), path2.rbegin(), path2.rend());
  std::vector<int> w;
  w.reserve(points.size());
  for (const Point2& p : points) w.push_back(windingNumber(loop, p));
  return w;
}

bool sameHomotopyClass(const std::vector<Point2>& path1, const std::vector<Point2>& path2,
                       const std::vector<Point2>& points) {
  for (int w : loopWindings(path1, path2, points))
    if (w != 0) return false;
  return true;
}

namespace {

std::vector<Point2> planar(const std::vector<Vec>& path) {
  std::vector<Point2> out;
  out.reserve(path.size());
  for (const Vec& p : path) out.emplace_back(p[0], p[1]);
  return out;
}

}  // namespace

bool HomotopyClasses::same(const std::vector<Vec>& path1, const std::vector<Vec>& path2) const {
  return sameHomotopyClass(planar(path1), planar(path2), points_);
}

}  // namespace hb
