// HybridArc: a solution sampled on its hybrid time domain {(t, j)}.
//
// Samples are (t, j, x, q, y, e) with y = x + e the measurement. At a jump the arc holds two
// samples with the same t, one with j and one with j + 1; at a change of the noise two samples
// with the same (t, j) and different e. jumpTimes()[k] is t_{k+1}, the time of the (k+1)-th jump;
// the flow lengths are the lengths of the intervals [t_j, t_{j+1}] of the domain.
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace hb {

struct ArcSample {
  double t;
  int j;
  Vec x;
  int q;
  Vec y;
  Vec e;
};

class HybridArc {
 public:
  void reserve(std::size_t samples) { samples_.reserve(samples); }
  void add(double t, int j, const Vec& x, int q, const Vec& e) {
    samples_.push_back(ArcSample{t, j, x, q, x + e, e});
  }
  void addJump(double t) { jumpTimes_.push_back(t); }

  const std::vector<ArcSample>& samples() const { return samples_; }
  const std::vector<double>& jumpTimes() const { return jumpTimes_; }
  // Lengths t_{j+1} - t_j of the flow intervals, the last one ending at finalTime.
  std::vector<double> flowLengths(double finalTime) const;
  bool empty() const { return samples_.empty(); }

 private:
  std::vector<ArcSample> samples_;
  std::vector<double> jumpTimes_;
};

}  // namespace hb
