// PathTracker3d: pure pursuit of a planned 3-D path from the measured position y (single
// integrator in R^3, metres, m/s): planners/path_tracker.hpp generalised to R^3, with the same
// modes, jump sets, carrot and gains (TrackerGains). Mode q = the segment followed; D_c^q: y's
// projection has passed the segment's end, or the carrot lies beyond segment q and y is within
// lookahead / 2 of it; Q_c(y, q) = {q + 1}. u = min(maxSpeed, gain |c - y|) (c - y)/|c - y|, c
// the path point at arc length s* + lookahead, s* the projection of y onto segment q. The 2-D
// tracker is left as it is (2-D results byte-identical).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/closed_loop.hpp"
#include "planners/planner_spec.hpp"

namespace hb {

class TrackedPath3d {
 public:
  TrackedPath3d() = default;
  explicit TrackedPath3d(std::vector<Eigen::Vector3d> points);  // throws for no points
  const std::vector<Eigen::Vector3d>& points() const { return p_; }
  const std::vector<double>& arcLength() const { return s_; }
  int segments() const { return static_cast<int>(p_.size()) - 1; }
  double length() const { return s_.back(); }
  // The point at arc length t, searching segments from `from` on (binary search).
  Eigen::Vector3d at(double t, int from) const;

 private:
  std::vector<Eigen::Vector3d> p_;
  std::vector<double> s_;
};

class PathTracker3d final : public Controller {
 public:
  static constexpr int kMaxSegments = 1 << 24;
  PathTracker3d(TrackerGains gains, TrackedPath3d path);

  std::string name() const override { return "path-tracker"; }
  int numModes() const override { return kMaxSegments; }
  void control(const Vec& y, int q, Vec& u) const override;
  double jumpSetValue(const Vec& y, int q) const override;
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override;

  Eigen::Vector3d carrot(const Eigen::Vector3d& y, int q) const;
  double projection(const Eigen::Vector3d& y, int q) const;
  void setPath(TrackedPath3d path) { path_ = std::move(path); }
  const TrackedPath3d& path() const { return path_; }
  const TrackerGains& gains() const { return gains_; }

 private:
  int segment(int q) const { return std::min(q, path_.segments() - 1); }
  TrackerGains gains_;
  TrackedPath3d path_;
};

}  // namespace hb
