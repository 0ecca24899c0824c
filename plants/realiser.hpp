// Realiser: how a workspace contender - a reference velocity field w = kappa(z, q) in the plane,
// in m/s - drives a plant whose state is more than a position. It names the workspace point z
// the contender evaluates for a measured state y (the body's position, or a look-ahead point in
// front of it), turns w into the plant's input u, and says how far the contender's obstacles
// must be inflated so that z keeping its clearance keeps the body clear.
//
// Contract used by RealisedController and the simulator's step guard: |z(x) - z(x')| <=
// decisionLipschitz() |x - x'| for states x, x' (Euclidean norm over all components, the norm
// the simulator's step bound uses), and z(x + e) = z(x) + e_p for a noise e_p on the position
// components only (so the adversaries of core/noise_model.hpp, aimed at z, act on z exactly).
#pragma once

#include <string>

#include "core/vec.hpp"

namespace hb {

// The eigenvalues (1/s) of the contender's flow z' = w(z) at an attacked saddle: `unstable` > 0
// and `stable` < 0; 0 where they are not computed (the map's V saddles: no side point lead).
struct SaddleRates {
  double unstable = 0.0;
  double stable = 0.0;
};

class Realiser {
 public:
  virtual ~Realiser() = default;
  virtual std::string name() const = 0;
  // z = Z(y): the workspace point (m) the contender sees.
  virtual void decisionPoint(const Vec& y, Vec& z) const = 0;
  // u: the plant input that realises the reference velocity w (m/s) at the measured state y.
  virtual void realise(const Vec& y, const Vec& w, Vec& u) const = 0;
  // The workspace point whose side of the contender's planar stable manifold through a saddle is
  // the side of the realised loop's own stable manifold there, in the plant's full state x: the
  // Theorem 2.6 adversary classifies it. `rates` are the saddle's eigenvalues; `w` (m/s) the
  // contender's reference at Z(x) for the exact state, computed only where sideReadsReference()
  // (empty otherwise). A realiser under
  // which z follows w without lag (z' = w(z) while the bounds allow: the identity, the look-ahead
  // point) returns z = Z(x); one whose velocity lags w by a first-order loop (the double
  // integrator's velocity loop; the heading loop, across the flow) leads z by its velocity times
  // a lead time, exact to first order at the saddle.
  virtual void sidePoint(const Vec& x, const SaddleRates& /*rates*/, const Vec& /*w*/,
                         Vec& z) const {
    decisionPoint(x, z);
  }
  // True where sidePoint reads the contender's reference w.
  virtual bool sideReadsReference() const { return false; }
  // Obstacles grow by this much (m) for the contender: 0, or the look-ahead distance l.
  virtual double inflation() const { return 0.0; }
  virtual double decisionLipschitz() const { return 1.0; }
  // The plant state whose decision point is z0 (m), facing `heading` (rad) where the plant has
  // one, at rest.
  virtual Vec startState(const Vec& z0, double heading) const = 0;
  // True when z = y and u = w: the closed loop can use the contender as it is.
  virtual bool isIdentity() const { return false; }
};

}  // namespace hb
