#include "analysis/stable_manifold_curve.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace hb {
namespace {

// -u / |u| at y, or nothing where u is not finite or (numerically) zero.
std::optional<Eigen::Vector2d> backward(const PlanarField& u, const Eigen::Vector2d& y) {
  const Eigen::Vector2d v = u(y);
  const double n = v.norm();
  if (!std::isfinite(n) || n < 1e-12) return std::nullopt;
  return -v / n;
}

// One branch from the saddle through s + h d, without the saddle itself.
std::vector<Eigen::Vector2d> branch(const PlanarField& u, const PlanarDomain& inDomain,
                                    const Eigen::Vector2d& s, const Eigen::Vector2d& d,
                                    const StableManifoldOptions& o) {
  std::vector<Eigen::Vector2d> out;
  Eigen::Vector2d y = s + o.offset * d;
  if (!inDomain(y)) return out;
  out.push_back(y);
  Eigen::Vector2d heading = d;
  const int steps = static_cast<int>(std::ceil(o.maxLength / o.step));
  for (int k = 0; k < steps; ++k) {
    const auto k1 = backward(u, y);
    if (!k1) break;
    const auto k2 = backward(u, y + 0.5 * o.step * *k1);
    if (!k2) break;
    const auto k3 = backward(u, y + 0.5 * o.step * *k2);
    if (!k3) break;
    const auto k4 = backward(u, y + o.step * *k3);
    if (!k4) break;
    const Eigen::Vector2d next = y + o.step / 6.0 * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
    const Eigen::Vector2d moved = next - y;
    // Turning back (a reversal of the direction field: the trace crossed a kink or a source).
    if (moved.dot(heading) <= 0 || !inDomain(next)) break;
    heading = moved.normalized();
    y = next;
    out.push_back(y);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> stableManifoldCurve(const PlanarField& u, const PlanarDomain& inDomain,
                                                 const Eigen::Vector2d& saddle,
                                                 const Eigen::Vector2d& stableDirection,
                                                 const StableManifoldOptions& o) {
  if (!(std::abs(stableDirection.norm() - 1.0) < 1e-9))
    throw std::invalid_argument("stableManifoldCurve: the direction must be a unit vector");
  if (!(o.offset > 0) || !(o.step > 0) || !(o.maxLength > 0))
    throw std::invalid_argument("stableManifoldCurve: offset, step and maxLength must be > 0");
  std::vector<Eigen::Vector2d> minus = branch(u, inDomain, saddle, -stableDirection, o);
  const std::vector<Eigen::Vector2d> plus = branch(u, inDomain, saddle, stableDirection, o);
  std::reverse(minus.begin(), minus.end());
  minus.push_back(saddle);
  minus.insert(minus.end(), plus.begin(), plus.end());
  return minus;
}

}  // namespace hb
