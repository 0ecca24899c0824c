#include "planners/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hb {

TrackedPath::TrackedPath(std::vector<Vec> points) : p_(std::move(points)) {
  if (p_.empty()) throw std::invalid_argument("TrackedPath: no points");
  if (p_.size() == 1) p_.push_back(p_.front());
  for (const Vec& q : p_) flat_.insert(flat_.end(), q.data(), q.data() + q.size());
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

namespace {

// The tracker's kernel on a path of fixed dimension N, reading the path's contiguous
// coordinates: the same operations as the dynamic-size code, without its temporaries.
template <int N>
class Kernel {
 public:
  using P = Eigen::Matrix<double, N, 1>;
  Kernel(const TrackedPath& path, const TrackerGains& gains) : path_(path), gains_(gains) {}

  Eigen::Map<const P> point(std::size_t i) const {
    return Eigen::Map<const P>(path_.coordinates() + N * i);
  }
  const std::vector<double>& s() const { return path_.arcLength(); }

  P at(double t, int from) const {
    const double* s = path_.arcLength().data();  // read once: the search loop stays in registers
    const int last = static_cast<int>(path_.arcLength().size()) - 1;
    if (t >= s[last]) return point(static_cast<std::size_t>(last));
    int lo = std::max(from, 0);
    if (t <= s[lo]) return point(static_cast<std::size_t>(lo));
    // Bisection to the largest lo with s[lo] <= t (s[last] > t), as TrackedPath::at. A branch,
    // not a conditional move: with a branch the CPU runs ahead on its guess and loads the next
    // probe early, which on a long path (the arc lengths out of L1) beats waiting for each compare
    // (measured: BM_Tracker_Control/10000, 47 ns with the conditional moves GCC chose, 36 with
    // the branch). The empty asm keeps the compiler from if-converting the branch.
    int hi = last;
    while (hi - lo > 1) {
      const int mid = lo + (hi - lo) / 2;
      if (s[mid] <= t) {
        lo = mid;
        asm volatile("");
      } else {
        hi = mid;
      }
    }
    const double len = s[lo + 1] - s[lo];
    const auto i = static_cast<std::size_t>(lo);
    if (len <= 0) return point(i);
    return point(i) + (point(i + 1) - point(i)) * ((t - s[lo]) / len);
  }

  double projection(const P& y, int k) const {
    const auto i = static_cast<std::size_t>(k);
    const P d = point(i + 1) - point(i);
    const double len = s()[i + 1] - s()[i];
    const double t = len > 0 ? std::clamp((y - point(i)).dot(d) / len, 0.0, len) : 0.0;
    return s()[i] + t;
  }

  P carrot(const P& y, int k) const { return at(projection(y, k) + gains_.lookahead, k); }

  void control(const Vec& y, int k, Vec& u) const {
    const P p = y.template head<N>();
    const P d = carrot(p, k) - p;
    const double n = d.norm();
    u.setZero(N);
    if (n <= 1e-12) return;
    const double speed = std::min(gains_.maxSpeed, gains_.gain * n);
    for (int i = 0; i < N; ++i) u[i] = speed * d[i] / n;
  }

  // For a segment q < segments() - 1 of positive length.
  double jumpSetValue(const Vec& y, int q) const {
    const auto i = static_cast<std::size_t>(q);
    const P d = point(i + 1) - point(i);
    const double len = s()[i + 1] - s()[i];
    const P p = y.template head<N>();
    const double passed = len - (p - point(i)).dot(d) / len;
    // Corner cutting: the carrot is beyond segment q and y has come within L/2 of it.
    const double ahead = projection(p, q) + gains_.lookahead;
    if (ahead <= s()[i + 1]) return passed;
    const double cut = (carrot(p, q) - p).norm() - 0.5 * gains_.lookahead;
    return std::min(passed, cut);
  }

 private:
  const TrackedPath& path_;
  const TrackerGains& gains_;
};

}  // namespace

PathTracker::PathTracker(TrackerGains gains, TrackedPath path)
    : gains_(gains), path_(std::move(path)) {
  const int n = path_.dimension();
  if (n != 2 && n != 3)
    throw std::invalid_argument("PathTracker: paths of dimension 2 or 3 (got " + std::to_string(n) +
                                ")");
}

double PathTracker::projection(const Vec& y, int q) const {
  if (path_.dimension() == 2) return Kernel<2>(path_, gains_).projection(y.head<2>(), segment(q));
  return Kernel<3>(path_, gains_).projection(y.head<3>(), segment(q));
}

Vec PathTracker::carrot(const Vec& y, int q, long* probes) const {
  return path_.at(projection(y, q) + gains_.lookahead, segment(q), probes);
}

void PathTracker::control(const Vec& y, int q, Vec& u) const {
  if (path_.dimension() == 2) return Kernel<2>(path_, gains_).control(y, segment(q), u);
  Kernel<3>(path_, gains_).control(y, segment(q), u);
}

double PathTracker::jumpSetValue(const Vec& y, int q) const {
  if (q >= path_.segments() - 1) return std::numeric_limits<double>::infinity();
  const auto i = static_cast<std::size_t>(q);
  if (path_.arcLength()[i + 1] - path_.arcLength()[i] <= 0)
    return -1.0;  // a degenerate segment is passed at once
  if (path_.dimension() == 2) return Kernel<2>(path_, gains_).jumpSetValue(y, q);
  return Kernel<3>(path_, gains_).jumpSetValue(y, q);
}

void PathTracker::jumpModes(const Vec& /*y*/, int q, ModeCandidates& out) const {
  out.clear();
  out.add(Vec::Zero(path_.dimension()), q + 1, 0.0);
}

}  // namespace hb
