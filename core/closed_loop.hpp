// Plant, Controller and ClosedLoop: the interconnection (6) + H_c of the paper as a HybridSystem.
//
// A Plant is xdot = f(x, u). A Controller measures y = x + e, holds a mode q, outputs
// u = kappa(y, q) while (y, q) is in its flow set C_c, and resets q+ in Q_c(y, q) on its jump set
// D_c. ClosedLoop is the data (F, C, G, D) with F = f(x, kappa(y, q)), G(x, q) = {x} x Q_c(y, q):
// x is continuous across jumps, only the mode changes. A pure state feedback is the special case
// of one mode, C_c everything and D_c empty.
#pragma once

#include <memory>
#include <string>

#include "core/hybrid_system.hpp"

namespace hb {

class Plant {
 public:
  virtual ~Plant() = default;
  virtual int stateDim() const = 0;
  virtual int inputDim() const = 0;
  virtual void dynamics(const Vec& x, const Vec& u, Vec& xdot) const = 0;
};

// xdot = u, the vehicle of Examples 5.1 and 5.2 (u in the units of x per second).
class SingleIntegrator final : public Plant {
 public:
  explicit SingleIntegrator(int n) : n_(n) {}
  int stateDim() const override { return n_; }
  int inputDim() const override { return n_; }
  void dynamics(const Vec& /*x*/, const Vec& u, Vec& xdot) const override { xdot = u; }

 private:
  int n_;
};

// A mode candidate of the controller's jump map with its score (V_q'(y) for Q_c).
using ModeCandidates = JumpCandidates;

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual int numModes() const { return 1; }
  virtual void control(const Vec& y, int q, Vec& u) const = 0;
  // Sign functions of C_c and D_c, as in HybridSystem. Defaults: C_c everything, D_c empty.
  virtual double flowSetValue(const Vec& /*y*/, int /*q*/) const { return -1.0; }
  virtual double jumpSetValue(const Vec& /*y*/, int /*q*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // Q_c(y, q): adds each admissible q+ (with x+ left empty; ClosedLoop fills it).
  virtual void jumpModes(const Vec& /*y*/, int /*q*/, ModeCandidates& out) const { out.clear(); }
  virtual int numDiscontinuities() const { return 0; }
  virtual double discontinuityValue(const Vec& /*y*/, int /*q*/, int /*i*/) const { return 1.0; }
  // The mode a trial starts in when none is given (default 0).
  virtual int initialMode(const Vec& /*y0*/) const { return 0; }
};

class ClosedLoop final : public HybridSystem {
 public:
  ClosedLoop(std::shared_ptr<const Plant> plant, std::shared_ptr<const Controller> controller);

  int dimension() const override { return plant_->stateDim(); }
  int numModes() const override { return controller_->numModes(); }
  void flowMap(const Vec& x, int q, const Vec& y, Vec& xdot) const override;
  double flowSetValue(const Vec& y, int q) const override {
    return controller_->flowSetValue(y, q);
  }
  double jumpSetValue(const Vec& y, int q) const override {
    return controller_->jumpSetValue(y, q);
  }
  void jumpMap(const Vec& x, int q, const Vec& y, JumpCandidates& out) const override;
  int numFlowDiscontinuities() const override { return controller_->numDiscontinuities(); }
  double flowDiscontinuityValue(const Vec& y, int q, int i) const override {
    return controller_->discontinuityValue(y, q, i);
  }

  const Plant& plant() const { return *plant_; }
  const Controller& controller() const { return *controller_; }

 private:
  std::shared_ptr<const Plant> plant_;
  std::shared_ptr<const Controller> controller_;
};

}  // namespace hb
