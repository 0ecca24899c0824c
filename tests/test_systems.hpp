// Small hybrid systems with known solutions, shared by the simulator tests.
#pragma once

#include <cmath>
#include <functional>

#include "core/hybrid_system.hpp"
#include "tests/test_support.hpp"

namespace hb::testing {

// Bouncing ball x = (height m, velocity m/s): C = {h >= 0}, D = {h <= 0, v <= 0},
// G(h, v) = (0, -e v) (as HyEQ's example: the height is reset to the ground).
class BouncingBall final : public HybridSystem {
 public:
  explicit BouncingBall(double restitution, double g = 9.81) : e_(restitution), g_(g) {}
  int dimension() const override { return 2; }
  void flowMap(const Vec& x, int, const Vec&, Vec& xdot) const override {
    xdot.resize(2);
    xdot << x[1], -g_;
  }
  double flowSetValue(const Vec& y, int) const override { return -y[0]; }
  double jumpSetValue(const Vec& y, int) const override { return std::max(y[0], y[1]); }
  void jumpMap(const Vec& x, int, const Vec&, JumpCandidates& out) const override {
    Vec xp(2);
    xp << 0.0, -e_ * x[1];
    out.clear();
    out.add(xp, 0, 0.0);
  }
  double e() const { return e_; }
  double g() const { return g_; }

 private:
  double e_, g_;
};

// Timer tau' = 1 on C = {tau <= T}; at tau >= T it resets to 0: jumps at exactly k T.
class Timer final : public HybridSystem {
 public:
  explicit Timer(double period) : T_(period) {}
  int dimension() const override { return 1; }
  void flowMap(const Vec&, int, const Vec&, Vec& xdot) const override {
    xdot.resize(1);
    xdot[0] = 1.0;
  }
  double flowSetValue(const Vec& y, int) const override { return y[0] - T_; }
  double jumpSetValue(const Vec& y, int) const override { return T_ - y[0]; }
  void jumpMap(const Vec&, int q, const Vec&, JumpCandidates& out) const override {
    out.clear();
    out.add(Vec::Zero(1), q, 0.0);
  }

 private:
  double T_;
};

// x' = A x with A = [[0, -w], [w, 0]] (rotation), never jumps.
class Rotation final : public HybridSystem {
 public:
  explicit Rotation(double w) : w_(w) {}
  int dimension() const override { return 2; }
  void flowMap(const Vec& x, int, const Vec&, Vec& xdot) const override {
    xdot.resize(2);
    xdot << -w_ * x[1], w_ * x[0];
  }
  double flowSetValue(const Vec&, int) const override { return -1.0; }
  Vec exact(const Vec& x0, double t) const {
    Vec x(2);
    x << std::cos(w_ * t) * x0[0] - std::sin(w_ * t) * x0[1],
        std::sin(w_ * t) * x0[0] + std::cos(w_ * t) * x0[1];
    return x;
  }

 private:
  double w_;
};

// A system built from lambdas, for one-off set configurations. x' = f(x, y, q) on n dims.
class LambdaSystem final : public HybridSystem {
 public:
  using Flow = std::function<void(const Vec& x, int q, const Vec& y, Vec& xdot)>;
  using SetFn = std::function<double(const Vec& y, int q)>;
  using JumpFn = std::function<void(const Vec& x, int q, const Vec& y, JumpCandidates&)>;
  LambdaSystem(int n, int modes, Flow f, SetFn c, SetFn d, JumpFn g)
      : n_(n), m_(modes), f_(std::move(f)), c_(std::move(c)), d_(std::move(d)), g_(std::move(g)) {}
  int dimension() const override { return n_; }
  int numModes() const override { return m_; }
  void flowMap(const Vec& x, int q, const Vec& y, Vec& xdot) const override { f_(x, q, y, xdot); }
  double flowSetValue(const Vec& y, int q) const override { return c_(y, q); }
  double jumpSetValue(const Vec& y, int q) const override { return d_(y, q); }
  void jumpMap(const Vec& x, int q, const Vec& y, JumpCandidates& out) const override {
    out.clear();
    g_(x, q, y, out);
  }

 private:
  int n_, m_;
  Flow f_;
  SetFn c_, d_;
  JumpFn g_;
};

}  // namespace hb::testing
