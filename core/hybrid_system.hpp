// HybridSystem: the data (F, C, G, D) of a hybrid system under measurement noise, eq. (5) of
// Sanfelice et al. with m(e) = e.
//
// The state is (x, q): x in R^n (n = dimension()) and a logic mode q in {0, ..., numModes()-1}
// (written 1-based in result files, as in the paper). Whoever decides flows and jumps sees only
// the measurement y = x + e. The sets are given by sign functions, as in Drake's witness
// functions rather than HyEQ's 0/1 indicators, so that the simulator can locate their boundaries
// by root finding and can print how far a point is from them:
//   (y, q) in C  <=>  flowSetValue(y, q) <= 0,     (y, q) in D  <=>  jumpSetValue(y, q) <= 0.
// The jump map G may be set-valued: it lists candidates (x+, q+) with a score; the simulator's
// JumpPolicy picks one (least score, or seeded random).
#pragma once

#include <array>
#include <cassert>
#include <limits>

#include "core/vec.hpp"

namespace hb {

inline constexpr int kMaxJumpCandidates = 16;

struct JumpCandidate {
  Vec x;         // x+ (the post-jump continuous state)
  int q = 0;     // q+
  double score;  // the policy "least score" picks the smallest (e.g. V_q+(y) for Q_c)
};

// Fixed-capacity list of jump candidates: G(x, q) without heap allocation.
class JumpCandidates {
 public:
  void clear() { size_ = 0; }
  void add(const Vec& x, int q, double score) {
    assert(size_ < kMaxJumpCandidates);
    items_[size_++] = JumpCandidate{x, q, score};
  }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const JumpCandidate& operator[](int i) const { return items_[i]; }

 private:
  std::array<JumpCandidate, kMaxJumpCandidates> items_{};
  int size_ = 0;
};

class HybridSystem {
 public:
  virtual ~HybridSystem() = default;

  virtual int dimension() const = 0;
  virtual int numModes() const { return 1; }

  // F: xdot = F(x, q, y). x is the true state, y = x + e what the controller measures.
  virtual void flowMap(const Vec& x, int q, const Vec& y, Vec& xdot) const = 0;

  // h_C(y, q) <= 0 exactly on the flow set C.
  virtual double flowSetValue(const Vec& y, int q) const = 0;

  // h_D(y, q) <= 0 exactly on the jump set D. Default: D is empty.
  virtual double jumpSetValue(const Vec& /*y*/, int /*q*/) const {
    return std::numeric_limits<double>::infinity();
  }

  // G(x, q) evaluated with measurement y; called only where (y, q) is in D.
  virtual void jumpMap(const Vec& /*x*/, int /*q*/, const Vec& /*y*/, JumpCandidates& out) const {
    out.clear();
  }

  // Surfaces in y across which F is discontinuous (a switching feedback's decision boundary).
  // The integrator restarts there instead of stepping across the discontinuity. Their number is
  // fixed; the i-th surface is {y : flowDiscontinuityValue(y, q, i) = 0}.
  virtual int numFlowDiscontinuities() const { return 0; }
  virtual double flowDiscontinuityValue(const Vec& /*y*/, int /*q*/, int /*i*/) const { return 1; }

  // The longest flow step (s) the simulator may take from (x, q) with measurement y: where F
  // grows without bound near the edge of its domain (a barrier controller's u ~ B'(d) as the
  // clearance d -> 0), a fixed step could carry x across a barrier surface or out of the map in
  // one unresolved step; the limit keeps every step's travel a fraction of the clearance, so
  // such crossings are either impossible or located as events. Default: no limit.
  virtual double maxFlowStep(const Vec& /*x*/, int /*q*/, const Vec& /*y*/) const {
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace hb
