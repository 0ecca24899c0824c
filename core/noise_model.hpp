// NoiseModel: the measurement noise e(t) of y = x + e, a piecewise-constant exogenous signal
// with |e| <= eps (Euclidean norm), in the units of the state.
//
// A noise model is stateful for one trial: reset() seeds it, value() is e until the next change,
// and it announces its own changes so the simulator never integrates across a discontinuity of e:
//   - time events: nextChangeTime() (a hold of tau seconds expires),
//   - state events: stateEventValue(x) crossing to <= 0 (an adversary's hysteresis band),
//   - jumps: onJump() (an adversary that watches the mode).
// Each change is applied by the simulator calling the matching on...() hook.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "core/hybrid_system.hpp"
#include "core/rng.hpp"
#include "core/vec.hpp"

namespace hb {

class NoiseModel {
 public:
  virtual ~NoiseModel() = default;
  virtual std::string name() const = 0;
  double eps() const { return eps_; }

  // Called once at t = 0. `system` is the closed loop (mode-aware adversaries read its D).
  virtual void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem& system) = 0;
  const Vec& value() const { return e_; }

  virtual double nextChangeTime() const { return std::numeric_limits<double>::infinity(); }
  virtual void onTimeEvent(double /*t*/, const Vec& /*x*/, int /*q*/) {}

  virtual bool hasStateEvent() const { return false; }
  virtual double stateEventValue(const Vec& /*x*/) const { return 1.0; }
  virtual void onStateEvent(double /*t*/, const Vec& /*x*/, int /*q*/) {}

  virtual void onJump(double /*t*/, const Vec& /*x*/, int /*q*/) {}

  // Re-reads the state after a time in which its state events went unwatched (a part of
  // NearestSaddleNoise coming into force): an adversary re-takes the side of x, as at reset.
  virtual void reaim(const Vec& /*x*/, int /*q*/) {}

  // Number of changes of e so far (for throughput and for the finiteness claim of Thm 2.6).
  long switches() const { return switches_; }

 protected:
  explicit NoiseModel(double eps) : eps_(eps) {}
  double eps_;
  Vec e_;
  long switches_ = 0;
};

// e = 0.
class ZeroNoise final : public NoiseModel {
 public:
  ZeroNoise() : NoiseModel(0.0) {}
  std::string name() const override { return "zero"; }
  void reset(const Vec& x0, int, std::uint64_t, const HybridSystem&) override;
};

// Base of the random models: a fresh draw every tau seconds, held in between.
class HeldRandomNoise : public NoiseModel {
 public:
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem&) override;
  double nextChangeTime() const override { return next_; }
  void onTimeEvent(double t, const Vec& x, int q) override;

 protected:
  HeldRandomNoise(double eps, double tau) : NoiseModel(eps), tau_(tau) {}
  virtual void draw(Vec& e) = 0;
  double tau_;
  double next_ = 0.0;
  long holds_ = 0;
  Rng rng_;
};

// Uniform in the closed eps-ball.
class UniformBallNoise final : public HeldRandomNoise {
 public:
  UniformBallNoise(double eps, double tau) : HeldRandomNoise(eps, tau) {}
  std::string name() const override { return "uniform"; }

 private:
  void draw(Vec& e) override;
};

// N(0, sigma^2 I) radially clipped to the eps-ball; sigma = eps / 2 unless given.
class ClippedGaussianNoise final : public HeldRandomNoise {
 public:
  ClippedGaussianNoise(double eps, double tau, double sigma = -1.0)
      : HeldRandomNoise(eps, tau), sigma_(sigma > 0 ? sigma : 0.5 * eps) {}
  std::string name() const override { return "gaussian"; }

 private:
  void draw(Vec& e) override;
  double sigma_;
};

// e = +-eps * d (unit direction d), the sign alternating every tau seconds, starting with +.
class BinaryNoise final : public NoiseModel {
 public:
  BinaryNoise(double eps, double tau, const Vec& direction);
  std::string name() const override { return "binary"; }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem&) override;
  double nextChangeTime() const override { return next_; }
  void onTimeEvent(double t, const Vec& x, int q) override;

 private:
  double tau_;
  Vec d_;
  double sign_ = 1.0;
  double next_ = 0.0;
  long holds_ = 0;
};

// A decision boundary M = {s(x) = 0} with a unit normal n, as Theorem 2.6's adversary needs it.
class DecisionBoundary {
 public:
  virtual ~DecisionBoundary() = default;
  virtual double signedValue(const Vec& x) const = 0;
  virtual Vec normal(const Vec& x) const = 0;
};

// The hyperplane {<n, x - p> = 0} (Example 5.1: p = 0, n = e_1; near a saddle: the tangent of
// its stable manifold, with n the unstable direction).
class HyperplaneBoundary final : public DecisionBoundary {
 public:
  HyperplaneBoundary(const Vec& point, const Vec& normal);
  double signedValue(const Vec& x) const override { return n_.dot(x - p_); }
  Vec normal(const Vec&) const override { return n_; }

 private:
  Vec p_, n_;
};

// The Theorem 2.6 adversary: e = -eps * sigma * n with sigma the remembered sign of s(x). sigma
// flips only when s(x) crosses -sigma * eps / 2, so e has finitely many switches on bounded
// intervals; those crossings are state events located by root finding.
class SeparatrixAdversary final : public NoiseModel {
 public:
  SeparatrixAdversary(double eps, std::shared_ptr<const DecisionBoundary> boundary);
  std::string name() const override { return "separatrix"; }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem&) override;
  bool hasStateEvent() const override { return eps_ > 0; }
  double stateEventValue(const Vec& x) const override;
  void onStateEvent(double t, const Vec& x, int q) override;
  void reaim(const Vec& x, int q) override;

 private:
  void apply(const Vec& x);
  std::shared_ptr<const DecisionBoundary> boundary_;
  double sigma_ = 1.0;
};

// The mode-aware adversary: e = eps * (-grad_y h_D(x, q)) / |grad_y h_D(x, q)|, pointing y
// towards the current mode's jump set. Recomputed every tau seconds and at every jump. Where
// the system has no jump set (h_D infinite) or the gradient vanishes it is zero.
class ModeAwareAdversary final : public NoiseModel {
 public:
  ModeAwareAdversary(double eps, double tau) : NoiseModel(eps), tau_(tau) {}
  std::string name() const override { return "mode-aware"; }
  void reset(const Vec& x0, int q0, std::uint64_t seed, const HybridSystem& system) override;
  double nextChangeTime() const override { return next_; }
  void onTimeEvent(double t, const Vec& x, int q) override;
  void onJump(double t, const Vec& x, int q) override;

 private:
  void aim(const Vec& x, int q);
  double tau_;
  double next_ = 0.0;
  long holds_ = 0;
  const HybridSystem* system_ = nullptr;
};

}  // namespace hb
