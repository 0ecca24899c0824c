// DistanceField: the signed clearance of the vehicle from a set in R^n, n = dimension() (2 for
// a planar map, 3 for a 3-D one): the obstacles, or the complement of a region O_q, with the
// nearest point of the set and the gradient. One interface for every dimension, as Vec is
// (core/vec.hpp); queries take a point of size dimension().
//
// distance > 0 in free space, <= 0 when the vehicle touches or overlaps the set (then its
// magnitude is the penetration depth of the centre point); gradient is the unit gradient of
// the signed distance, wherever it exists (at points equidistant from two parts of the set it
// is one side's gradient: the minimum of distances has a kink there). Metres, world frame.
#pragma once

#include "core/vec.hpp"

namespace hb {

struct Clearance {
  double distance = 0.0;
  Vec nearest;        // size dimension(); the query point itself when the set is empty
  Vec gradient;       // size dimension(); zero when the set is empty
  int obstacle = -1;  // index of the nearest part, -1 when the set is empty
};

class DistanceField {
 public:
  virtual ~DistanceField() = default;
  // The dimension n of the points the field answers for.
  virtual int dimension() const = 0;
  // The clearance at x (size dimension(), finite).
  virtual Clearance clearance(const Vec& x) const = 0;
  // The clearance at x where it is below `cutoff`, then exactly clearance(x) (same distance,
  // point, gradient and obstacle); elsewhere a distance >= cutoff, the rest unspecified. A
  // broadphase may skip every part farther than the cutoff; this default queries them all.
  virtual Clearance clearanceBelow(const Vec& x, double /*cutoff*/) const { return clearance(x); }
};

}  // namespace hb
