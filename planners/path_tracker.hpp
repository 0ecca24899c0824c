// PathTracker: the controller that drives a planned path in closed loop from the measured
// position y = x + e (single integrator in R^n, n = the path's dimension: 2 on a planar map, 3 on
// a 3-D one; metres, m/s), as a hybrid controller in the suite's sense.
//
// Mode q = the index of the path segment being followed (P_q -> P_{q+1}). Flow set C_c: the
// whole space. Jump set D_c^q, for every segment but the last: y's projection onto the line of
// segment q has passed the segment's end (h_1 = L_q - <y - P_q, P_{q+1} - P_q> / L_q <= 0), or
// the carrot (below) lies beyond segment q and y has come within lookahead / 2 of it (h_2 =
// |c - y| - lookahead / 2 <= 0: the vehicle cut a sharp corner, where h_1 alone would leave it
// resting on the carrot); h_D = min(h_1, h_2). Q_c(y, q) = {q + 1}. Jumps are monotone (q never
// decreases), so the mode cannot chatter, and for this family a "jump" is a segment advance,
// not a decision between targets or obstacle sides. The only rest point is the path's end.
//
// Control (pure pursuit of a carrot): let s* be the arc length of y's projection onto segment q
// (clamped to the segment), c the point of the path at arc length s* + lookahead (the path's end,
// i.e. the goal, once that passes the end). Then u = min(maxSpeed, gain |c - y|) (c - y)/|c - y|,
// and u = 0 at c = y. The carrot is found by binary search in the cumulative arc length from
// segment q on: O(log n) per evaluation, never a scan of the path. A measurement longer than the
// path's dimension (a plant state) is read by its first n coordinates. The per-step kernel is
// one template on n (2 and 3) over the path's contiguous coordinates.
//
// The path can be replaced between flow intervals (replanning); a tracker belongs to one trial.
#pragma once

#include <memory>
#include <vector>

#include "core/closed_loop.hpp"
#include "core/vec.hpp"
#include "planners/planner_spec.hpp"

namespace hb {

// A polyline in R^n with its cumulative arc length s[i] (s[0] = 0), at least two points (one
// point is repeated; none throws std::invalid_argument).
class TrackedPath {
 public:
  TrackedPath() = default;
  explicit TrackedPath(std::vector<Vec> points);
  const std::vector<Vec>& points() const { return p_; }
  int dimension() const { return p_.empty() ? 0 : static_cast<int>(p_.front().size()); }
  const std::vector<double>& arcLength() const { return s_; }
  int segments() const { return static_cast<int>(p_.size()) - 1; }
  double length() const { return s_.back(); }
  // The point at arc length t in [0, length()], searching segments from `from` on; `probes`
  // counts the binary-search comparisons (for tests).
  Vec at(double t, int from, long* probes = nullptr) const;
  // The points' coordinates in one array, point i at [i n, (i + 1) n): what the tracker's
  // per-step kernel (fixed-size in n = 2, 3) reads.
  const double* coordinates() const { return flat_.data(); }

 private:
  std::vector<Vec> p_;
  std::vector<double> flat_;
  std::vector<double> s_;
};

class PathTracker final : public Controller {
 public:
  // The mode bound: paths have fewer segments than this.
  static constexpr int kMaxSegments = 1 << 24;

  PathTracker(TrackerGains gains, TrackedPath path);

  std::string name() const override { return "path-tracker"; }
  int numModes() const override { return kMaxSegments; }
  void control(const Vec& y, int q, Vec& u) const override;
  double jumpSetValue(const Vec& y, int q) const override;
  void jumpModes(const Vec& y, int q, ModeCandidates& out) const override;

  // The carrot for (y, q) (y of the path's dimension), with the number of binary-search probes.
  Vec carrot(const Vec& y, int q, long* probes = nullptr) const;
  // Arc length of y's projection onto segment q (clamped to it).
  double projection(const Vec& y, int q) const;

  void setPath(TrackedPath path) { path_ = std::move(path); }
  const TrackedPath& path() const { return path_; }
  const TrackerGains& gains() const { return gains_; }

 private:
  int segment(int q) const { return std::min(q, path_.segments() - 1); }
  TrackerGains gains_;
  TrackedPath path_;
};

}  // namespace hb
