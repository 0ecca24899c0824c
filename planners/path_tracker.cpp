#include "planners/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hb {

TrackedPath::TrackedPath(std::vector<Vec> points) : p_(std::move(points)) {
  if (p_.empty()) throw std::invalid_argument("TrackedPath: no points");
  if (p_.size() == 1) p_.push_back(p_.front());
  s_.resize(p_.size());
  s_[0] = 0.0;
  for (std::size_t i = 1; i < p_.size(); ++i) s_[i] = s_[i - 1] + (p_[i] - p_[i - 1]).norm();
}

Vec TrackedPath::at(double t, int from, long* probes) const {
  if (t >= s_.back()) return p_.back();
  // Largest i >= from with s[i] <= t: binary search on [from, n - 1).
  int lo = std::max(from, 0), hi = static_cast<int>(s_.size()) - 1;
  if (t <= s_[static_cast<std::size_t>(lo)]) return p_[static_cast<std::size_t>(lo)];
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (probes) ++*probes;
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

PathTracker::PathTracker(TrackerGains gains, TrackedPath path)
    : gains_(gains), path_(std::move(path)) {}

double PathTracker::projection(const Vec& y, int q) const {
  const auto i = static_cast<std::size_t>(segment(q));
  const Vec& a = path_.points()[i];
  const Vec d = path_.points()[i + 1] - a;
  const double len = path_.arcLength()[i + 1] - path_.arcLength()[i];
  const double t = len > 0 ? std::clamp((y - a).dot(d) / len, 0.0, len) : 0.0;
  return path_.arcLength()[i] + t;
}

Vec PathTracker::carrot(const Vec& y, int q, long* probes) const {
  return path_.at(projection(y, q) + gains_.lookahead, segment(q), probes);
}

void PathTracker::control(const Vec& y, int q, Vec& u) const {
  const Vec p = y.head(path_.dimension());
  const Vec d = carrot(p, q) - p;
  const double n = d.norm();
  u.setZero(p.size());
  if (n <= 1e-12) return;
  const double speed = std::min(gains_.maxSpeed, gains_.gain * n);
  for (int i = 0; i < p.size(); ++i) u[i] = speed * d[i] / n;
}

double PathTracker::jumpSetValue(const Vec& y, int q) const {
  if (q >= path_.segments() - 1) return std::numeric_limits<double>::infinity();
  const auto i = static_cast<std::size_t>(q);
  const Vec& a = path_.points()[i];
  const Vec d = path_.points()[i + 1] - a;
  const double len = path_.arcLength()[i + 1] - path_.arcLength()[i];
  if (len <= 0) return -1.0;  // a degenerate segment is passed at once
  const Vec p = y.head(path_.dimension());
  const double passed = len - (p - a).dot(d) / len;
  // Corner cutting: the carrot is beyond segment q and y has come within L/2 of it.
  const double ahead = projection(p, q) + gains_.lookahead;
  if (ahead <= path_.arcLength()[i + 1]) return passed;
  const double cut = (carrot(p, q) - p).norm() - 0.5 * gains_.lookahead;
  return std::min(passed, cut);
}

void PathTracker::jumpModes(const Vec& /*y*/, int q, ModeCandidates& out) const {
  out.clear();
  out.add(Vec::Zero(path_.dimension()), q + 1, 0.0);
}

}  // namespace hb
