#include "planners/path_tracker3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

TrackedPath3d::TrackedPath3d(std::vector<Eigen::Vector3d> points) : p_(std::move(points)) {
  if (p_.empty()) throw std::invalid_argument("TrackedPath3d: no points");
  if (p_.size() == 1) p_.push_back(p_.front());
  s_.resize(p_.size());
  s_[0] = 0.0;
  for (std::size_t i = 1; i < p_.size(); ++i) s_[i] = s_[i - 1] + (p_[i] - p_[i - 1]).norm();
}

Eigen::Vector3d TrackedPath3d::at(double t, int from) const {
  if (t >= s_.back()) return p_.back();
  int lo = std::max(from, 0), hi = static_cast<int>(s_.size()) - 1;
  if (t <= s_[static_cast<std::size_t>(lo)]) return p_[static_cast<std::size_t>(lo)];
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (s_[static_cast<std::size_t>(mid)] <= t)
      lo = mid;
    else
      hi = mid;
  }
  const auto i = static_cast<std::size_t>(lo);
  const double len = s_[i + 1] - s_[i];
  if (len <= 0) return p_[i];
  return p_[i] + (p_[i + 1] - p_[i]) * ((t - s_[i]) / len);
}

PathTracker3d::PathTracker3d(TrackerGains gains, TrackedPath3d path)
    : gains_(gains), path_(std::move(path)) {}

double PathTracker3d::projection(const Eigen::Vector3d& y, int q) const {
  const auto i = static_cast<std::size_t>(segment(q));
  const Eigen::Vector3d& a = path_.points()[i];
  const Eigen::Vector3d d = path_.points()[i + 1] - a;
  const double len = path_.arcLength()[i + 1] - path_.arcLength()[i];
  const double t = len > 0 ? std::clamp((y - a).dot(d) / len, 0.0, len) : 0.0;
  return path_.arcLength()[i] + t;
}

Eigen::Vector3d PathTracker3d::carrot(const Eigen::Vector3d& y, int q) const {
  return path_.at(projection(y, q) + gains_.lookahead, segment(q));
}

void PathTracker3d::control(const Vec& y, int q, Vec& u) const {
  const Eigen::Vector3d p(y[0], y[1], y[2]);
  const Eigen::Vector3d d = carrot(p, q) - p;
  const double n = d.norm();
  u.setZero(3);
  if (n <= 1e-12) return;
  const double speed = std::min(gains_.maxSpeed, gains_.gain * n);
  for (int i = 0; i < 3; ++i) u[i] = speed * d[i] / n;
}

double PathTracker3d::jumpSetValue(const Vec& y, int q) const {
  if (q >= path_.segments() - 1) return std::numeric_limits<double>::infinity();
  const auto i = static_cast<std::size_t>(q);
  const Eigen::Vector3d& a = path_.points()[i];
  const Eigen::Vector3d d = path_.points()[i + 1] - a;
  const double len = path_.arcLength()[i + 1] - path_.arcLength()[i];
  if (len <= 0) return -1.0;
  const Eigen::Vector3d p(y[0], y[1], y[2]);
  const double passed = len - (p - a).dot(d) / len;
  const double ahead = projection(p, q) + gains_.lookahead;
  if (ahead <= path_.arcLength()[i + 1]) return passed;
  return std::min(passed, (carrot(p, q) - p).norm() - 0.5 * gains_.lookahead);
}

void PathTracker3d::jumpModes(const Vec& /*y*/, int q, ModeCandidates& out) const {
  out.clear();
  out.add(Vec::Zero(3), q + 1, 0.0);
}

}  // namespace hb
