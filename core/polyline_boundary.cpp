#include "core/polyline_boundary.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

PolylineBoundary::PolylineBoundary(std::vector<Vec> points, double orientation)
    : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("polyline boundary: fewer than two points");
  if (orientation != 1.0 && orientation != -1.0)
    throw std::invalid_argument("polyline boundary: orientation must be +1 or -1");
  for (const Vec& p : points_)
    if (p.size() != 2 || !p.allFinite())
      throw std::invalid_argument("polyline boundary: points must be finite and planar");
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec d = points_[i + 1] - points_[i];
    const double len = d.norm();
    if (!(len > 0)) throw std::invalid_argument("polyline boundary: repeated point");
    Vec n(2);
    n << -d[1] / len, d[0] / len;
    normals_.push_back(orientation * n);
  }
}

std::pair<int, double> PolylineBoundary::nearest(const Vec& x) const {
  const int last = static_cast<int>(normals_.size()) - 1;
  int best = 0;
  double bestDistance = std::numeric_limits<double>::infinity(), bestSigned = 0.0;
  for (int i = 0; i <= last; ++i) {
    const Vec& a = points_[static_cast<std::size_t>(i)];
    const Vec d = points_[static_cast<std::size_t>(i) + 1] - a;
    double t = (x - a).dot(d) / d.squaredNorm();
    // The first and last segments continue as rays beyond the curve's ends.
    if (i > 0) t = std::max(t, 0.0);
    if (i < last) t = std::min(t, 1.0);
    const Vec r = x - (a + t * d);
    const double distance = r.norm();
    if (distance < bestDistance) {
      best = i, bestDistance = distance;
      const double side = r.dot(normals_[static_cast<std::size_t>(i)]);
      bestSigned = side >= 0 ? distance : -distance;
    }
  }
  return {best, bestSigned};
}

double PolylineBoundary::signedValue(const Vec& x) const {
  return nearest(x).second;
}

Vec PolylineBoundary::normal(const Vec& x) const {
  return normals_[static_cast<std::size_t>(nearest(x).first)];
}

}  // namespace hb
