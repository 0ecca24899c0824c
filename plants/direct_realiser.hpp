// DirectRealiser: the single integrator's realiser, z = y and u = w - the contender drives the
// plant x' = sat(u) itself, as in the paper. Problems skip the wrapper (isIdentity) so that
// single-integrator results are those of the contender alone, byte for byte.
#pragma once

#include "plants/realiser.hpp"

namespace hb {

class DirectRealiser final : public Realiser {
 public:
  std::string name() const override { return "direct"; }
  void decisionPoint(const Vec& y, Vec& z) const override { z = y; }  // plane or space
  void realise(const Vec& /*y*/, const Vec& w, Vec& u) const override { u = w; }
  Vec startState(const Vec& z0, double /*heading*/) const override { return z0; }
  bool isIdentity() const override { return true; }
};

}  // namespace hb
