// Homotopy classes of planar paths among point-like obstacle representatives: two paths with
// the same end b (and nearby starts a, a') are in the same class when the closed loop "path 1,
// then path 2 reversed, then the segment a' -> a" winds zero times around a point inside every
// obstacle. Used to count how often replanning switches the side on which the vehicle passes an
// obstacle. Metres; the winding number is an integer (rounded sum of signed angles / 2 pi).
// Planar only: in R^3 a loop cannot wind around a point.
#pragma once

#include <vector>

#include "core/vec.hpp"
#include "environments/environment_spec.hpp"

namespace hb {

// Winding number of the closed polygon `loop` (the last point joins the first) around p.
int windingNumber(const std::vector<Point2>& loop, const Point2& p);

// The winding numbers of the loop (path1, reversed path2, closing segment) around each point.
std::vector<int> loopWindings(const std::vector<Point2>& path1, const std::vector<Point2>& path2,
                              const std::vector<Point2>& points);

// True when every winding number of loopWindings is zero.
bool sameHomotopyClass(const std::vector<Point2>& path1, const std::vector<Point2>& path2,
                       const std::vector<Point2>& points);

// The homotopy classes of a planar map's paths: a point inside each of its obstacles.
class HomotopyClasses {
 public:
  explicit HomotopyClasses(std::vector<Point2> obstaclePoints)
      : points_(std::move(obstaclePoints)) {}
  // sameHomotopyClass of two planar paths (points of size 2).
  bool same(const std::vector<Vec>& path1, const std::vector<Vec>& path2) const;
  const std::vector<Point2>& obstaclePoints() const { return points_; }

 private:
  std::vector<Point2> points_;
};

}  // namespace hb
