#include "core/closed_loop.hpp"

#include <limits>
#include <stdexcept>

namespace hb {

ClosedLoop::ClosedLoop(std::shared_ptr<const Plant> plant,
                       std::shared_ptr<const Controller> controller)
    : plant_(std::move(plant)), controller_(std::move(controller)) {
  if (!plant_ || !controller_) throw std::invalid_argument("ClosedLoop: null plant or controller");
  if (plant_->stateDim() > kMaxStateDim)
    throw std::invalid_argument("ClosedLoop: state dimension exceeds kMaxStateDim");
}

void ClosedLoop::flowMap(const Vec& x, int q, const Vec& y, Vec& xdot) const {
  Vec u(plant_->inputDim());
  controller_->control(y, q, u);
  plant_->dynamics(x, u, xdot);
}

double ClosedLoop::maxFlowStep(const Vec& x, int q, const Vec& y) const {
  const double clearance = controller_->domainClearance(y, q);
  // Outside the domain (noise put y inside an obstacle) the controllers' escape laws are
  // bounded, and at +inf there is nothing to guard.
  if (!(clearance > 0) || clearance == std::numeric_limits<double>::infinity())
    return std::numeric_limits<double>::infinity();
  Vec xdot(x.size());
  flowMap(x, q, y, xdot);
  const double speed = xdot.norm();
  if (!(speed > 0)) return std::numeric_limits<double>::infinity();
  return kDomainStepFraction * clearance / speed;
}

void ClosedLoop::jumpMap(const Vec& x, int q, const Vec& y, JumpCandidates& out) const {
  ModeCandidates modes;
  controller_->jumpModes(y, q, modes);
  out.clear();
  for (int i = 0; i < modes.size(); ++i) out.add(x, modes[i].q, modes[i].score);
}

}  // namespace hb
